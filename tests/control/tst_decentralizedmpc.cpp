// DecentralizedMpcController (docs/controller.md, "Decentralized MPC") in closed loop on the
// formation model itself (exact zero-order hold of p' = v, v' = a - g e_z, psi' = r; the engine
// flights are in tests/session): with full perception it flies as the centralized MPC does; its
// commands are the same bits for pool sizes 1 and 2; the sensing radius decides whom a drone
// avoids; share messages are counted; rejected drones are flagged invalid.

#include "control/CgmresSolver.h"
#include "control/DecentralizedMpcController.h"
#include "control/FormationProblem.h"

#include <QTest>

#include <cstring>
#include <vector>

using namespace swarm;
using namespace swarm::control;

namespace {

constexpr double kDt = 0.01;
constexpr double kGravity = 9.81;

std::unique_ptr<DecentralizedMpcController> makeController(int drones, const DecentralizedMpcSettings &settings,
                                                           const CgmresSettings &solver = {},
                                                           const FormationProblemSettings &problem = {})
{
    auto created = DecentralizedMpcController::create(drones, problem, solver, settings);
    if (!created)
        qFatal("DecentralizedMpcController::create failed: %s", qPrintable(created.error().toString()));
    return std::move(created).value();
}

/// The drones' true states, integrated exactly over one tick under the commanded force.
struct Swarm
{
    explicit Swarm(const std::vector<Eigen::Vector3d> &start, const std::vector<Eigen::Vector3d> &goals)
    {
        for (std::size_t i = 0; i < start.size(); ++i) {
            ControlledDrone d;
            d.position = start[i];
            d.referencePosition = goals[i];
            drones.push_back(d);
        }
        commands.resize(start.size());
    }
    void advance(double mass)
    {
        for (std::size_t i = 0; i < drones.size(); ++i) {
            ControlledDrone &d = drones[i];
            const Eigen::Vector3d a = commands[i].force / mass - Eigen::Vector3d(0.0, 0.0, kGravity);
            d.position += d.velocity * kDt + 0.5 * a * kDt * kDt;
            d.velocity += a * kDt;
            d.yaw += commands[i].yawRate * kDt;
        }
    }
    double minDistance() const
    {
        double best = 1e9;
        for (std::size_t i = 0; i < drones.size(); ++i)
            for (std::size_t j = i + 1; j < drones.size(); ++j)
                best = std::min(best, (drones[i].position - drones[j].position).norm());
        return best;
    }
    std::vector<ControlledDrone> drones;
    std::vector<ControlCommand> commands;
};

std::vector<Eigen::Vector3d> line(int n, double spacing)
{
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < n; ++i)
        out.emplace_back(spacing * i, 0.0, 1.0);
    return out;
}

/// The 1 m diamond around (0.75, 0, 1), each line drone to its nearest vertex.
std::vector<Eigen::Vector3d> diamond()
{
    return {{0.25, 0.0, 1.0}, {0.75, -0.5, 1.0}, {0.75, 0.5, 1.0}, {1.25, 0.0, 1.0}};
}

/// Six drones on two rows 0.35 m apart, each row flying to the other's places: every drone meets
/// another inside R_r on the way (collision terms active).
void crossingRows(std::vector<Eigen::Vector3d> &start, std::vector<Eigen::Vector3d> &goals)
{
    for (int i = 0; i < 3; ++i) {
        start.emplace_back(0.5 * i, 0.0, 1.0);
        start.emplace_back(0.5 * i + 0.1, 0.35, 1.0);
    }
    for (int i = 0; i < 6; ++i)
        goals.push_back(start[static_cast<std::size_t>(i ^ 1)]);
}

bool sameBits(const ControlCommand &a, const ControlCommand &b)
{
    return std::memcmp(a.force.data(), b.force.data(), sizeof(double) * 3) == 0
           && std::memcmp(&a.yawRate, &b.yawRate, sizeof(double)) == 0 && a.valid == b.valid;
}

} // namespace

class TestDecentralizedMpc : public QObject
{
    Q_OBJECT

private slots:
    void fullPerceptionFliesAsTheCentralizedMpc()
    {
        // Line -> diamond (4 drones), 3 s. Without an active collision term the centralized OCP
        // separates into the drones' own; the two controllers differ only in what GMRES solves
        // (one 320-unknown system with kmax 5 against four 80-unknown ones) and the neighbours'
        // one-tick-old shares. Documented tolerance (docs/controller.md): 5 mm.
        const std::vector<Eigen::Vector3d> start = line(4, 0.5), goals = diamond();
        const FormationProblemSettings problemSettings;
        const CgmresSettings solverSettings;
        DecentralizedMpcSettings settings;
        settings.sensingRadius = 1e4;
        settings.workers = 1;
        auto decentralized = makeController(4, settings);
        Swarm local(start, goals);

        FormationProblem problem = FormationProblem::create(4, problemSettings).value();
        CgmresSolver solver = CgmresSolver::create(problem, solverSettings).value();
        Swarm central(start, goals);
        Eigen::VectorXd x(problem.nx());

        double worst = 0.0;
        for (int k = 0; k < 300; ++k) {
            const double t = kDt * k;
            const ControllerTick tick = decentralized->step(t, kDt, local.drones, local.commands);
            QCOMPARE(tick.invalidDrones, 0);
            for (int i = 0; i < 4; ++i) {
                const ControlledDrone &d = central.drones[static_cast<std::size_t>(i)];
                FormationProblem::packState(i, d.position, d.velocity, d.yaw, x);
                problem.setReference(i, d.referencePosition, d.referenceVelocity, 0.0, t);
            }
            problem.updateNeighbours(x);
            if (k == 0)
                QVERIFY(solver.initializeZeroHorizon(t, x, problem.hoverInput()).accepted());
            QVERIFY(solver.update(t, x).accepted());
            for (int i = 0; i < 4; ++i) {
                central.commands[static_cast<std::size_t>(i)].force = problem.force(solver.input(), i);
                central.commands[static_cast<std::size_t>(i)].yawRate = problem.yawRate(solver.input(), i);
            }
            local.advance(problemSettings.mass);
            central.advance(problemSettings.mass);
            for (int i = 0; i < 4; ++i)
                worst = std::max(worst, (local.drones[static_cast<std::size_t>(i)].position
                                         - central.drones[static_cast<std::size_t>(i)].position).norm());
        }
        qInfo("largest distance between the two flights' drones: %.3g mm", worst * 1e3);
        QVERIFY2(worst < 0.005, qPrintable(QString::number(worst)));
        for (int i = 0; i < 4; ++i)
            QVERIFY((local.drones[static_cast<std::size_t>(i)].position - goals[static_cast<std::size_t>(i)]).norm() < 0.05);
    }

    void sameBitsForPoolSizesOneAndTwo()
    {
        std::vector<Eigen::Vector3d> start, goals;
        crossingRows(start, goals);
        DecentralizedMpcSettings settings;
        settings.shareLoss = 0.3;
        settings.shareDelay = 1;
        settings.shareLossSeed = 11;
        settings.workers = 1;
        auto one = makeController(6, settings);
        settings.workers = 2;
        auto two = makeController(6, settings);
        QCOMPARE(one->poolSize(), 1);
        QCOMPARE(two->poolSize(), 2);
        Swarm a(start, goals), b(start, goals);
        int lost = 0;
        double minDistance = 1e9;
        for (int k = 0; k < 300; ++k) {
            const ControllerTick ta = one->step(kDt * k, kDt, a.drones, a.commands);
            const ControllerTick tb = two->step(kDt * k, kDt, b.drones, b.commands);
            QCOMPARE(ta.shareMessages, tb.shareMessages);
            QCOMPARE(ta.sharesLost, tb.sharesLost);
            lost += ta.sharesLost;
            for (std::size_t i = 0; i < 6; ++i)
                QVERIFY2(sameBits(a.commands[i], b.commands[i]), qPrintable(QStringLiteral("tick %1 drone %2").arg(k).arg(i)));
            a.advance(0.029);
            b.advance(0.029);
            minDistance = std::min(minDistance, a.minDistance());
        }
        QVERIFY(lost > 100);
        qInfo("crossing rows, loss 0.3, delay 1: min distance %.3f m", minDistance);
    }

    void sensingRadiusDecidesWhomADroneAvoids_data()
    {
        QTest::addColumn<double>("sensingRadius");
        QTest::addColumn<bool>("avoids");
        QTest::newRow("senses the other drone") << 3.0 << true;
        QTest::newRow("nearly blind (radius 5 cm)") << 0.05 << false;
    }

    void sensingRadiusDecidesWhomADroneAvoids()
    {
        // Drone 0 flies 2 m along x; drone 1 hovers on its slot in the way (2 cm off the line, so
        // the collision gradient is not exactly along it).
        DecentralizedMpcSettings settings;
        QFETCH(double, sensingRadius);
        QFETCH(bool, avoids);
        settings.sensingRadius = sensingRadius;
        settings.workers = 1;
        auto controller = makeController(2, settings);
        Swarm swarm({{0.0, 0.0, 1.0}, {1.0, 0.02, 1.0}}, {{2.0, 0.0, 1.0}, {1.0, 0.02, 1.0}});
        double minDistance = 1e9;
        for (int k = 0; k < 300; ++k) {
            controller->step(kDt * k, kDt, swarm.drones, swarm.commands);
            swarm.advance(0.029);
            minDistance = std::min(minDistance, swarm.minDistance());
        }
        qInfo("sensing radius %.2f m: min distance %.3f m", sensingRadius, minDistance);
        if (avoids)
            QVERIFY(minDistance > 0.2);
        else
            QVERIFY(minDistance < 0.1);
    }

    void countsShareMessages()
    {
        // Four drones on a line 0.5 m apart. Sensing 0.7 m: each senses its line neighbours (6
        // ordered pairs); the first tick has nothing to deliver yet.
        DecentralizedMpcSettings settings;
        settings.sensingRadius = 0.7;
        settings.workers = 1;
        auto controller = makeController(4, settings);
        Swarm swarm(line(4, 0.5), line(4, 0.5));
        QCOMPARE(controller->step(0.0, kDt, swarm.drones, swarm.commands).shareMessages, 0);
        const ControllerTick tick = controller->step(kDt, kDt, swarm.drones, swarm.commands);
        QCOMPARE(tick.shareMessages, 6);
        QCOMPARE(tick.sharesLost, 0);

        settings.shareLoss = 1.0;
        auto deaf = makeController(4, settings);
        deaf->step(0.0, kDt, swarm.drones, swarm.commands);
        const ControllerTick lost = deaf->step(kDt, kDt, swarm.drones, swarm.commands);
        QCOMPARE(lost.shareMessages, 0);
        QCOMPARE(lost.sharesLost, 6);
    }

    void rejectedDronesAreInvalid()
    {
        // A residual bound only the zero-length horizon meets (||F|| = 0 at T = 0): every step on
        // a grown horizon is rejected, the drone is flagged invalid and re-initialised from its
        // measured state on the next tick (horizon restarted at T = 0, accepted again).
        CgmresSettings solver;
        solver.maxResidual = 1e-300;
        solver.trustedResidual = 1e-300;
        DecentralizedMpcSettings settings;
        settings.workers = 1;
        auto controller = makeController(3, settings, solver);
        Swarm swarm(line(3, 0.5), diamond());
        int rejected = 0;
        for (int k = 0; k < 10; ++k) {
            const ControllerTick tick = controller->step(kDt * k, kDt, swarm.drones, swarm.commands);
            const QString what = QStringLiteral("tick %1: %2").arg(k).arg(tick.report.describe());
            if (tick.report.accepted()) {
                QVERIFY2(tick.invalidDrones == 0 && tick.report.horizon == 0.0, qPrintable(what));
            } else {
                ++rejected;
                QVERIFY2(tick.invalidDrones == 3, qPrintable(what));
                for (const ControlCommand &c : swarm.commands)
                    QVERIFY(!c.valid);
            }
        }
        QCOMPARE(rejected, 5); // ticks 1, 3, 5, 7, 9
    }

    void refusesBadSettings()
    {
        DecentralizedMpcSettings settings;
        settings.sensingRadius = -1.0;
        auto refused = DecentralizedMpcController::create(4, {}, {}, settings);
        QVERIFY(!refused);
        QCOMPARE(refused.error().where, QStringLiteral("DecentralizedMpcSettings.sensingRadius"));
        CgmresSettings solver;
        solver.kmax = 0;
        auto badSolver = DecentralizedMpcController::create(4, {}, solver, {});
        QVERIFY(!badSolver);
        QVERIFY(badSolver.error().where.contains(QLatin1String("kmax")));
    }
};

QTEST_GUILESS_MAIN(TestDecentralizedMpc)
#include "tst_decentralizedmpc.moc"

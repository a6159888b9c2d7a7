// FormationProblem (thesis §4.4): hand-written gradients against central differences, pair culling
// against all pairs, settings validation, and the C/GMRES optimum against Ipopt's on the same
// discretised OCP.

#include "control/CgmresSolver.h"
#include "control/DerivativeChecker.h"
#include "control/FormationProblem.h"
#include "control/SingleShootingResidual.h"
#ifdef SWARM_WITH_IPOPT
#include "control/IpoptFormationSolver.h"
#endif

#include <QTest>

#include <functional>
#include <random>

using namespace swarm;
using namespace swarm::control;

namespace {

constexpr int kNx = FormationProblem::kStatesPerDrone;
constexpr int kNu = FormationProblem::kInputsPerDrone;

Eigen::VectorXd randomVector(std::mt19937 &rng, Eigen::Index size, double scale)
{
    std::normal_distribution<double> normal(0.0, scale);
    Eigen::VectorXd v(size);
    for (Eigen::Index i = 0; i < size; ++i)
        v(i) = normal(rng);
    return v;
}

FormationProblem makeProblem(int drones, const FormationProblemSettings &settings)
{
    Result<FormationProblem> created = FormationProblem::create(drones, settings);
    if (!created)
        qFatal("FormationProblem::create failed: %s", qPrintable(created.error().toString()));
    return std::move(created).value();
}

/// References on a 1 m grid at z = 1 with yaw 0.3 and, for the speed variant, 0.4 m/s along x.
void setGridReferences(FormationProblem &problem, double t0)
{
    const int n = problem.droneCount();
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    for (int i = 0; i < n; ++i)
        problem.setReference(i, Eigen::Vector3d(i % side, i / side, 1.0), Eigen::Vector3d(0.4, -0.1, 0.0),
                             0.3, t0);
}

/// Drones on a line 0.6 m apart at z = 0.5 (docs/controller.md, 4. Measured), at rest.
Eigen::VectorXd lineState(int drones, double spacing)
{
    Eigen::VectorXd x = Eigen::VectorXd::Zero(kNx * drones);
    for (int i = 0; i < drones; ++i)
        FormationProblem::packState(i, Eigen::Vector3d(spacing * i, -0.5, 0.5), Eigen::Vector3d::Zero(), 0.0, x);
    return x;
}

int activePairs(const FormationProblem &problem, const Eigen::VectorXd &x)
{
    const double r2 = std::pow(problem.settings().collisionRadius, 2);
    int active = 0;
    for (int i = 0; i < problem.droneCount(); ++i)
        for (int j = i + 1; j < problem.droneCount(); ++j)
            active += (x.segment<3>(kNx * i) - x.segment<3>(kNx * j)).squaredNorm() < r2 ? 1 : 0;
    return active;
}

int activeTilts(const FormationProblem &problem, const Eigen::VectorXd &u)
{
    const double bound = problem.settings().gravity * problem.settings().maxTilt;
    int active = 0;
    for (int i = 0; i < problem.droneCount(); ++i)
        active += u.segment<2>(kNu * i).squaredNorm() > bound * bound ? 1 : 0;
    return active;
}

} // namespace

class TestFormationProblem : public QObject
{
    Q_OBJECT

private slots:
    void gradientsMatchDifferences_data();
    void gradientsMatchDifferences();
    void referenceVariants();
    void interfaceConversions();
    void cullingMatchesAllPairs_data();
    void cullingMatchesAllPairs();
    void validationNamesTheField_data();
    void validationNamesTheField();
    void cgmresMatchesIpopt_data();
    void cgmresMatchesIpopt();
};

void TestFormationProblem::gradientsMatchDifferences_data()
{
    QTest::addColumn<int>("drones");
    QTest::addColumn<bool>("speedReference");
    QTest::addColumn<bool>("packed");    // drones 0.05 m apart: every collision pair active
    QTest::addColumn<double>("inputSpread"); // large: tilt penalties active

    for (const bool speed : {false, true}) {
        const char *variant = speed ? "speed reference" : "no speed reference";
        QTest::addRow("3 drones packed, tilt active, %s", variant) << 3 << speed << true << 6.0;
        QTest::addRow("5 drones packed, tilt inactive, %s", variant) << 5 << speed << true << 0.5;
        QTest::addRow("4 drones spread out, tilt active, %s", variant) << 4 << speed << false << 6.0;
        QTest::addRow("1 drone, %s", variant) << 1 << speed << false << 3.0;
    }
}

void TestFormationProblem::gradientsMatchDifferences()
{
    QFETCH(int, drones);
    QFETCH(bool, speedReference);
    QFETCH(bool, packed);
    QFETCH(double, inputSpread);
    FormationProblemSettings settings;
    settings.speedReference = speedReference;
    settings.collisionWeight = 1e3;
    settings.tiltWeight = 0.05;
    FormationProblem problem = makeProblem(drones, settings);
    setGridReferences(problem, 0.2);
    const DerivativeChecker checker(problem);
    std::mt19937 rng(7 + static_cast<unsigned>(drones));
    double worst = 0.0;
    int pairsSeen = 0, tiltsSeen = 0;
    for (int point = 0; point < 8; ++point) {
        const double t = 0.2 + 0.31 * point;
        Eigen::VectorXd x = lineState(drones, packed ? 0.05 : 1.0) + randomVector(rng, problem.nx(), packed ? 0.015 : 0.5);
        problem.updateNeighbours(x);
        const Eigen::VectorXd u = problem.hoverInput() + randomVector(rng, problem.nu(), inputSpread);
        const Eigen::VectorXd lambda = randomVector(rng, problem.nx(), 2.0);
        const DerivativeCheckReport report = checker.check(t, x, u, lambda);
        QVERIFY2(report.passed(1e-6), qPrintable(report.describe()));
        worst = std::max(worst, report.worstRelativeError());
        pairsSeen += activePairs(problem, x);
        tiltsSeen += activeTilts(problem, u);
    }
    if (packed)
        QCOMPARE(pairsSeen, 8 * drones * (drones - 1) / 2);
    if (inputSpread > 3.0)
        QVERIFY2(tiltsSeen >= 4, "the tilt penalty was not exercised");
    if (inputSpread < 1.0)
        QCOMPARE(tiltsSeen, 0);
    qInfo("worst relative gradient error over 8 points: %.3g (active pairs %d, tilts %d)", worst, pairsSeen, tiltsSeen);
}

void TestFormationProblem::referenceVariants()
{
    for (const bool speed : {false, true}) {
        FormationProblemSettings settings;
        settings.speedReference = speed;
        FormationProblem problem = makeProblem(2, settings);
        problem.setReference(1, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.5, 0, -0.2), 0.1, 2.0);
        const Eigen::Vector3d expectedVelocity = speed ? Eigen::Vector3d(0.5, 0, -0.2) : Eigen::Vector3d::Zero();
        QCOMPARE(problem.referenceVelocity(1), expectedVelocity);
        QCOMPARE(problem.referencePosition(1, 2.0), Eigen::Vector3d(1, 2, 3));
        QVERIFY((problem.referencePosition(1, 3.0) - (Eigen::Vector3d(1, 2, 3) + expectedVelocity)).norm() < 1e-15);
        // At the extrapolated reference, at rest on the reference velocity and hovering, the
        // stage cost is zero and so is H_x with lambda = 0.
        Eigen::VectorXd x = Eigen::VectorXd::Zero(problem.nx());
        FormationProblem::packState(0, Eigen::Vector3d(5, 5, 5), Eigen::Vector3d::Zero(), 0.0, x);
        FormationProblem::packState(1, problem.referencePosition(1, 2.7), expectedVelocity, 0.1, x);
        problem.updateNeighbours(x);
        QVERIFY(std::abs(problem.stageCost(2.7, x, problem.hoverInput()) - settings.positionWeight * 75.0) < 1e-9);
    }
    // Yaw references are unwrapped next to the measured yaw: no 2 pi error.
    FormationProblem problem = makeProblem(1, FormationProblemSettings{});
    problem.setReference(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 3.1, 0.0);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(kNx);
    x(6) = -3.1;
    problem.updateNeighbours(x);
    const double cost = problem.terminalCost(0.0, x);
    QVERIFY2(std::abs(cost - std::pow(2.0 * M_PI - 6.2, 2)) < 1e-12, qPrintable(QString::number(cost)));
}

void TestFormationProblem::interfaceConversions()
{
    FormationProblemSettings settings;
    FormationProblem problem = makeProblem(3, settings);
    const Eigen::VectorXd hover = problem.hoverInput();
    for (int i = 0; i < 3; ++i) {
        QVERIFY((problem.force(hover, i) - Eigen::Vector3d(0, 0, settings.mass * settings.gravity)).norm() < 1e-15);
        QCOMPARE(problem.yawRate(hover, i), 0.0);
    }
    Eigen::VectorXd u = hover;
    u.segment<4>(4) << 1.0, -2.0, 11.0, 0.25;
    QVERIFY((problem.force(u, 1) - settings.mass * Eigen::Vector3d(1.0, -2.0, 11.0)).norm() < 1e-15);
    QCOMPARE(problem.yawRate(u, 1), 0.25);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(problem.nx());
    FormationProblem::packState(2, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6), 0.7, x);
    QCOMPARE(x.segment<7>(14), (Eigen::VectorXd(7) << 1, 2, 3, 4, 5, 6, 0.7).finished());
    // Hover in the z-up frame: the dynamics at hover input are zero acceleration.
    Eigen::VectorXd dx(problem.nx());
    problem.dynamics(0.0, x, hover, dx);
    QCOMPARE(dx.segment<3>(14 + 3), Eigen::Vector3d::Zero());
}

void TestFormationProblem::cullingMatchesAllPairs_data()
{
    QTest::addColumn<int>("drones");
    QTest::addColumn<bool>("speedReference");
    QTest::addColumn<double>("spacing"); // grid spacing of the clusters' centres [m]

    QTest::newRow("16 drones, 4 clusters 5 m apart") << 16 << false << 5.0;
    QTest::newRow("16 drones, 4 clusters 5 m apart, speed reference") << 16 << true << 5.0;
    QTest::newRow("36 drones, 9 clusters 3 m apart") << 36 << false << 3.0;
}

void TestFormationProblem::cullingMatchesAllPairs()
{
    QFETCH(int, drones);
    QFETCH(bool, speedReference);
    QFETCH(double, spacing);
    FormationProblemSettings settings;
    settings.speedReference = speedReference;
    settings.maxSpeed = 0.5;
    // Clusters of 4 drones 0.2 m apart (pairs active inside), cluster centres on a grid.
    Eigen::VectorXd x = Eigen::VectorXd::Zero(kNx * drones);
    const int clusters = drones / 4;
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(clusters))));
    for (int i = 0; i < drones; ++i) {
        const int c = i / 4, k = i % 4;
        FormationProblem::packState(i, Eigen::Vector3d(spacing * (c % side) + 0.2 * (k % 2), spacing * (c / side) + 0.2 * (k / 2), 1.0),
                                    Eigen::Vector3d(0.1, -0.05, 0.0), 0.0, x);
    }
    FormationProblem culled = makeProblem(drones, settings);
    settings.neighbourCulling = false;
    FormationProblem all = makeProblem(drones, settings);
    for (FormationProblem *p : {&culled, &all}) {
        for (int i = 0; i < drones; ++i)
            p->setReference(i, x.segment<3>(kNx * i) + Eigen::Vector3d(0.3, 0.0, 0.2), Eigen::Vector3d(0.2, 0, 0), 0.0, 0.0);
        p->updateNeighbours(x);
    }
    QCOMPARE(all.neighbourPairCount(), all.totalPairCount());
    QVERIFY2(culled.neighbourPairCount() < culled.totalPairCount() / 2,
             qPrintable(QStringLiteral("%1 of %2 pairs kept").arg(culled.neighbourPairCount()).arg(culled.totalPairCount())));
    QVERIFY(culled.neighbourPairCount() >= 6 * clusters); // every in-cluster pair is kept

    // Hover-ish inputs with a small push: predicted speeds stay below maxSpeed over T = 1 s.
    std::mt19937 rng(3);
    const int steps = 20;
    Eigen::VectorXd U(steps * culled.nu());
    for (int i = 0; i < steps; ++i)
        U.segment(i * culled.nu(), culled.nu()) = culled.hoverInput() + randomVector(rng, culled.nu(), 0.2);
    SingleShootingResidual residualCulled(culled, steps), residualAll(all, steps);
    Eigen::MatrixXd statesCulled(culled.nx(), steps + 1), statesAll(all.nx(), steps + 1);
    Eigen::VectorXd Fc(U.size()), Fa(U.size());
    residualCulled.evaluate(0.0, 1.0, x, U, Fc, statesCulled);
    residualAll.evaluate(0.0, 1.0, x, U, Fa, statesAll);
    double maxSpeed = 0.0;
    for (int k = 0; k <= steps; ++k)
        for (int i = 0; i < drones; ++i)
            maxSpeed = std::max(maxSpeed, statesAll.col(k).segment<3>(kNx * i + 3).norm());
    QVERIFY2(maxSpeed < settings.maxSpeed, qPrintable(QString::number(maxSpeed)));
    QVERIFY(activePairs(all, x) >= 6 * clusters);
    QCOMPARE((Fc - Fa).lpNorm<Eigen::Infinity>(), 0.0); // the skipped terms are exactly zero
    QVERIFY(Fa.norm() > 0.0);
    QCOMPARE(culled.stageCost(0.0, x, U.head(culled.nu())), all.stageCost(0.0, x, U.head(all.nu())));
}

void TestFormationProblem::validationNamesTheField_data()
{
    QTest::addColumn<QString>("field");
    QTest::addColumn<std::function<void(FormationProblemSettings &)>>("spoil");

    using S = FormationProblemSettings;
    QTest::newRow("mass") << QStringLiteral("mass") << std::function<void(S &)>([](S &s) { s.mass = 0.0; });
    QTest::newRow("gravity") << QStringLiteral("gravity") << std::function<void(S &)>([](S &s) { s.gravity = -9.81; });
    QTest::newRow("positionWeight") << QStringLiteral("positionWeight") << std::function<void(S &)>([](S &s) { s.positionWeight = -1.0; });
    QTest::newRow("terminalYawWeight") << QStringLiteral("terminalYawWeight") << std::function<void(S &)>([](S &s) { s.terminalYawWeight = NAN; });
    QTest::newRow("accelerationWeight") << QStringLiteral("accelerationWeight") << std::function<void(S &)>([](S &s) { s.accelerationWeight = 0.0; });
    QTest::newRow("yawRateWeight") << QStringLiteral("yawRateWeight") << std::function<void(S &)>([](S &s) { s.yawRateWeight = 0.0; });
    QTest::newRow("collisionRadius") << QStringLiteral("collisionRadius") << std::function<void(S &)>([](S &s) { s.collisionRadius = 0.0; });
    QTest::newRow("collisionWeight") << QStringLiteral("collisionWeight") << std::function<void(S &)>([](S &s) { s.collisionWeight = -1.0; });
    QTest::newRow("maxTilt") << QStringLiteral("maxTilt") << std::function<void(S &)>([](S &s) { s.maxTilt = 2.0; });
    QTest::newRow("tiltWeight") << QStringLiteral("tiltWeight") << std::function<void(S &)>([](S &s) { s.tiltWeight = INFINITY; });
    QTest::newRow("maxSpeed") << QStringLiteral("maxSpeed") << std::function<void(S &)>([](S &s) { s.maxSpeed = -0.1; });
    QTest::newRow("cullingHorizon") << QStringLiteral("cullingHorizon") << std::function<void(S &)>([](S &s) { s.cullingHorizon = 0.0; });
    QTest::newRow("neighbourSlack") << QStringLiteral("neighbourSlack") << std::function<void(S &)>([](S &s) { s.neighbourSlack = -1.0; });
}

void TestFormationProblem::validationNamesTheField()
{
    QFETCH(QString, field);
    QFETCH(std::function<void(FormationProblemSettings &)>, spoil);
    FormationProblemSettings settings;
    QVERIFY(settings.validate().ok());
    spoil(settings);
    const Status status = settings.validate();
    QVERIFY(!status.ok());
    QCOMPARE(status.error().where, QStringLiteral("FormationProblemSettings.") + field);
    const Result<FormationProblem> created = FormationProblem::create(4, settings);
    QVERIFY(!created.ok());
    QCOMPARE(created.error().where, status.error().where);
    QCOMPARE(FormationProblem::create(0, FormationProblemSettings{}).error().where, QStringLiteral("FormationProblem.drones"));
}

void TestFormationProblem::cgmresMatchesIpopt_data()
{
    QTest::addColumn<bool>("speedReference");
    QTest::newRow("no speed reference") << false;
    QTest::newRow("speed reference") << true;
}

void TestFormationProblem::cgmresMatchesIpopt()
{
#ifndef SWARM_WITH_IPOPT
    QSKIP("built without SWARM_WITH_IPOPT");
#else
    QFETCH(bool, speedReference);
    FormationProblemSettings settings;
    settings.speedReference = speedReference;
    FormationProblem problem = makeProblem(4, settings);
    setGridReferences(problem, 0.0);
    // Two drones 0.25 m apart (collision penalty active) and moving: a non-trivial optimum.
    Eigen::VectorXd x = lineState(4, 0.6);
    FormationProblem::packState(1, Eigen::Vector3d(0.25, -0.5, 0.5), Eigen::Vector3d(0.3, 0.2, 0.0), 0.1, x);
    problem.updateNeighbours(x);
    QVERIFY(activePairs(problem, x) >= 1);

    CgmresSettings cs;
    cs.horizonGrowthRate = 0.0; // fixed T = Tf: the same OCP for both solvers
    cs.initMaxIterations = 100;
    cs.initTolerance = 1e-10;
    cs.newtonKmax = 80;
    Result<CgmresSolver> created = CgmresSolver::create(problem, cs);
    QVERIFY(created.ok());
    CgmresSolver cgmres = std::move(created).value();
    cgmres.setConstantInput(problem.hoverInput());
    const CgmresReport report = cgmres.initializeNewton(0.0, x);
    QVERIFY2(report.accepted(), qPrintable(report.describe()));

    IpoptFormationSettings is;
    is.horizonSteps = cs.horizonSteps;
    is.tolerance = 1e-12;
    Result<IpoptFormationSolver> ipoptCreated = IpoptFormationSolver::create(problem, is);
    QVERIFY(ipoptCreated.ok());
    IpoptFormationSolver ipopt = std::move(ipoptCreated).value();
    Eigen::VectorXd U = Eigen::VectorXd::Zero(cgmres.dimension());
    for (int i = 0; i < cs.horizonSteps; ++i)
        U.segment(i * problem.nu(), problem.nu()) = problem.hoverInput();
    const IpoptSolveReport ipoptReport = ipopt.solve(0.0, cs.finalHorizon, x, U);
    QVERIFY2(ipoptReport.converged, qPrintable(QStringLiteral("Ipopt status %1").arg(ipoptReport.ipoptStatus)));

    const double difference = (cgmres.solution() - U).norm() / U.norm();
    const double costCgmres = ipopt.objective(0.0, cs.finalHorizon, x, cgmres.solution());
    qInfo("C/GMRES ||F|| %.3g after %d Newton steps; Ipopt %d iterations, ||dJ/dU|| %.3g; "
          "relative input difference %.3g; J %.12g vs %.12g",
          report.optimalityResidual, report.newtonIterations, ipoptReport.iterations,
          ipoptReport.gradientNorm, difference, costCgmres, ipoptReport.objective);
    QVERIFY2(difference < 1e-4, qPrintable(QString::number(difference)));
    QVERIFY(costCgmres <= ipoptReport.objective * (1.0 + 1e-8));
#endif
}

QTEST_GUILESS_MAIN(TestFormationProblem)
#include "tst_formationproblem.moc"

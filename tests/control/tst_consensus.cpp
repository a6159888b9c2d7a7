// ConsensusController (thesis §4.3): the discrete form's stochastic matrix, convergence of the
// offsets from the targets on point masses in both forms (fixed and moving references), the
// coupling's sign, and the inputs it refuses.

#include "control/ConsensusController.h"

#include "PointMassSwarm.h"

#include <QTest>

#include <cmath>

using namespace swarm;
using namespace swarm::control;

Q_DECLARE_METATYPE(swarm::control::ConsensusForm)

namespace {

const AccelerationCommand kVehicle{0.029, 9.81, 0.35};

std::unique_ptr<ConsensusController> makeController(const Eigen::MatrixXd &adjacency, const Eigen::VectorXd &reference,
                                                    const ConsensusSettings &settings = {})
{
    auto created = ConsensusController::create(adjacency, reference, settings, kVehicle);
    if (!created)
        qFatal("ConsensusController::create failed: %s", qPrintable(created.error().toString()));
    return std::move(created).value();
}

/// Directed chain over n drones, drone i following drone i - 1 (weight 1), plus drone n - 1
/// following drone 1 with weight 0.5: a graph with unequal rows.
Eigen::MatrixXd chainWithShortcut(int n)
{
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (int i = 1; i < n; ++i)
        a(i, i - 1) = 1.0;
    a(n - 1, 1) = 0.5;
    return a;
}

/// Only drone 0 sees the mission.
Eigen::VectorXd leaderOnly(int n, double weight = 2.0)
{
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    b(0) = weight;
    return b;
}

/// Five targets of a wedge around `centre`.
std::vector<Eigen::Vector3d> wedge(const Eigen::Vector3d &centre)
{
    return {centre, centre + Eigen::Vector3d(-0.6, 0.6, 0.0), centre + Eigen::Vector3d(-0.6, -0.6, 0.0),
            centre + Eigen::Vector3d(-1.2, 1.2, 0.0), centre + Eigen::Vector3d(-1.2, -1.2, 0.0)};
}

} // namespace

class TestConsensus : public QObject
{
    Q_OBJECT

private slots:
    void discreteMatrixIsStochastic_data()
    {
        QTest::addColumn<double>("dt");
        QTest::newRow("one tick at 100 Hz") << 0.01;
        QTest::newRow("a late tick") << 0.04;
        QTest::newRow("a very long step") << 5.0;
    }

    void discreteMatrixIsStochastic()
    {
        // Thesis §4.3: l_ij = w_ij > 0 for the edges and i = j, 0 elsewhere, every row summing to 1.
        QFETCH(double, dt);
        ConsensusSettings s;
        s.form = ConsensusForm::Discrete;
        const Eigen::MatrixXd a = chainWithShortcut(5);
        auto controller = makeController(a, leaderOnly(5), s);
        const Eigen::MatrixXd l = controller->stochasticMatrix(dt);
        QCOMPARE(l.rows(), 5);
        QCOMPARE(l.cols(), 6);
        for (int i = 0; i < 5; ++i) {
            QVERIFY2(std::abs(l.row(i).sum() - 1.0) < 1e-14, qPrintable(QString::number(l.row(i).sum())));
            QVERIFY(l(i, i) > 0.0);
            for (int j = 0; j < 5; ++j)
                QCOMPARE(l(i, j) > 0.0, i == j || a(i, j) > 0.0);
        }
        QVERIFY(l(0, 5) > 0.0); // the leader's link to the reference node
        QCOMPARE(l.col(5).tail(4).norm(), 0.0);
    }

    void offsetsConverge_data()
    {
        QTest::addColumn<ConsensusForm>("form");
        QTest::addColumn<double>("speed");
        QTest::newRow("continuous, fixed reference") << ConsensusForm::Continuous << 0.0;
        QTest::newRow("continuous, moving reference") << ConsensusForm::Continuous << 0.2;
        QTest::newRow("discrete, fixed reference") << ConsensusForm::Discrete << 0.0;
        QTest::newRow("discrete, moving reference") << ConsensusForm::Discrete << 0.2;
    }

    void offsetsConverge()
    {
        // Five point masses scattered about a wedge, the leader alone seeing the mission, the others
        // following along the chain: every offset p_i - p_ref,i converges to 0, also while the
        // reference moves (the reference input moves the formation).
        QFETCH(ConsensusForm, form);
        QFETCH(double, speed);
        ConsensusSettings s;
        s.form = form;
        auto controller = makeController(chainWithShortcut(5), leaderOnly(5), s);
        const Eigen::Vector3d velocity(speed, 0.5 * speed, 0.0);
        std::vector<Eigen::Vector3d> start = wedge({0.0, 0.0, 1.0});
        const Eigen::Vector3d scatter[] = {
            {0.4, -0.3, 0.2}, {-0.5, 0.2, -0.1}, {0.3, 0.5, 0.3}, {-0.2, -0.6, 0.0}, {0.6, 0.1, -0.2}};
        for (std::size_t i = 0; i < start.size(); ++i)
            start[i] += scatter[i];
        test::PointMassSwarm swarm(std::move(start));
        std::vector<ControlledDrone> drones(5);
        std::vector<ControlCommand> out(5);
        std::vector<Eigen::Vector3d> targets;
        for (int tick = 0; tick <= 1500; ++tick) {
            const double t = 0.01 * tick;
            targets = wedge(Eigen::Vector3d(0.0, 0.0, 1.0) + velocity * t);
            swarm.observe(drones, targets, velocity);
            controller->step(t, 0.01, drones, out);
            swarm.advance(out, 0.01);
        }
        QVERIFY2(swarm.worstError(targets) < 0.01, qPrintable(QString::number(swarm.worstError(targets))));
    }

    void aFollowerMovesWithItsLeader_data()
    {
        QTest::addColumn<ConsensusForm>("form");
        QTest::newRow("continuous") << ConsensusForm::Continuous;
        QTest::newRow("discrete") << ConsensusForm::Discrete;
    }

    void aFollowerMovesWithItsLeader()
    {
        // Drone 1 sits on its slot and sees no reference; its leader is 0.3 m off its own slot
        // along +x. Consensus on the offsets pulls the follower the same way, before the leader
        // has moved: what it does comes from the graph alone.
        QFETCH(ConsensusForm, form);
        ConsensusSettings s;
        s.form = form;
        Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2, 2);
        a(1, 0) = 1.0;
        auto controller = makeController(a, leaderOnly(2), s);
        const std::vector<Eigen::Vector3d> targets{{0.0, 0.0, 1.0}, {-0.6, 0.0, 1.0}};
        test::PointMassSwarm swarm({targets[0] + Eigen::Vector3d(0.3, 0.0, 0.0), targets[1]});
        std::vector<ControlledDrone> drones(2);
        std::vector<ControlCommand> out(2);
        for (int tick = 0; tick < 20; ++tick) {
            swarm.observe(drones, targets);
            controller->step(0.01 * tick, 0.01, drones, out);
            swarm.advance(out, 0.01);
        }
        QVERIFY2(swarm.position[1].x() - targets[1].x() > 0.002, qPrintable(QString::number(swarm.position[1].x())));
        QVERIFY(swarm.position[0].x() < targets[0].x() + 0.3); // the leader heads back to its slot
    }

    void refusesBadGraphs_data()
    {
        QTest::addColumn<Eigen::MatrixXd>("adjacency");
        QTest::addColumn<Eigen::VectorXd>("reference");
        QTest::addColumn<QString>("where");
        QTest::addColumn<QString>("mentions");
        const Eigen::MatrixXd chain = chainWithShortcut(4);
        QTest::newRow("not square") << Eigen::MatrixXd(Eigen::MatrixXd::Zero(3, 4)) << leaderOnly(3)
                                    << "ConsensusController.adjacency"
                                    << "square";
        Eigen::MatrixXd negative = chain;
        negative(2, 0) = -1.0;
        QTest::newRow("negative weight") << negative << leaderOnly(4) << "ConsensusController.adjacency"
                                         << ">= 0";
        Eigen::MatrixXd loop = chain;
        loop(1, 1) = 1.0;
        QTest::newRow("self-loop") << loop << leaderOnly(4) << "ConsensusController.adjacency"
                                   << "diagonal";
        QTest::newRow("weights per drone") << chain << leaderOnly(3) << "ConsensusController.referenceWeights"
                                           << "4 weights";
        Eigen::VectorXd nan = leaderOnly(4);
        nan(2) = std::nan("");
        QTest::newRow("NaN reference weight") << chain << nan << "ConsensusController.referenceWeights"
                                              << "finite";
        QTest::newRow("no reference at all")
            << chain << Eigen::VectorXd(Eigen::VectorXd::Zero(4)) << "ConsensusController.referenceWeights"
            << "drones 0, 1, 2, 3 follow";
        Eigen::MatrixXd cut = chain;
        cut(2, 1) = 0.0; // drone 2 follows nobody; drone 3 follows 2 and 1
        QTest::newRow("a drone cut off") << cut << leaderOnly(4) << "ConsensusController.referenceWeights"
                                         << "drones 2 follow";
    }

    void refusesBadGraphs()
    {
        QFETCH(Eigen::MatrixXd, adjacency);
        QFETCH(Eigen::VectorXd, reference);
        QFETCH(QString, where);
        QFETCH(QString, mentions);
        auto created = ConsensusController::create(adjacency, reference, ConsensusSettings{}, kVehicle);
        QVERIFY(!created);
        QCOMPARE(created.error().where, where);
        QVERIFY2(created.error().what.contains(mentions), qPrintable(created.error().what));
    }

    void refusesBadSettings_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<double>("value");
        QTest::newRow("zero position gain") << "positionGain" << 0.0;
        QTest::newRow("negative velocity gain") << "velocityGain" << -1.0;
        QTest::newRow("zero reference weight") << "referenceWeight" << 0.0;
        QTest::newRow("NaN rate") << "discreteRate" << std::nan("");
        QTest::newRow("negative yaw gain") << "yawGain" << -2.0;
    }

    void refusesBadSettings()
    {
        QFETCH(QString, field);
        QFETCH(double, value);
        ConsensusSettings s;
        double *const fields[] = {&s.positionGain, &s.velocityGain, &s.referenceWeight, &s.discreteRate, &s.yawGain};
        const char *const names[] = {"positionGain", "velocityGain", "referenceWeight", "discreteRate", "yawGain"};
        for (std::size_t k = 0; k < std::size(names); ++k)
            if (field == QLatin1String(names[k]))
                *fields[k] = value;
        auto created = ConsensusController::create(chainWithShortcut(4), leaderOnly(4), s, kVehicle);
        QVERIFY(!created);
        QCOMPARE(created.error().where, QStringLiteral("ConsensusSettings.") + field);
    }

    void formNames()
    {
        for (const QString &name : consensusFormNames())
            QCOMPARE(consensusFormName(consensusFormFromName(name).value()), name);
        QVERIFY(!consensusFormFromName(QStringLiteral("Discrete")));
    }
};

QTEST_GUILESS_MAIN(TestConsensus)
#include "tst_consensus.moc"

// DroneFormationProblem (the decentralized MPC's per-drone OCP, docs/controller.md "Decentralized
// MPC"): hand-written gradients against central differences with collision terms active against
// moving shared trajectories, agreement with the centralized FormationProblem's gradient of the
// same drone, and validation.

#include "control/DerivativeChecker.h"
#include "control/DroneFormationProblem.h"
#include "control/FormationProblem.h"

#include <QTest>

#include <random>

using namespace swarm;
using namespace swarm::control;

namespace {

Eigen::VectorXd randomVector(std::mt19937 &rng, Eigen::Index size, double scale)
{
    std::normal_distribution<double> normal(0.0, scale);
    Eigen::VectorXd v(size);
    for (Eigen::Index i = 0; i < size; ++i)
        v(i) = normal(rng);
    return v;
}

DroneFormationProblem makeProblem(int neighbours, const FormationProblemSettings &settings)
{
    Result<DroneFormationProblem> created = DroneFormationProblem::create(neighbours, settings);
    if (!created)
        qFatal("DroneFormationProblem::create failed: %s", qPrintable(created.error().toString()));
    return std::move(created).value();
}

/// A 21-point share starting at `stamp`, 50 ms apart, from `start` along `velocity`, bending
/// upwards (so the interpolation is not one straight line).
PredictedTrajectory curvedShare(double stamp, const Eigen::Vector3d &start, const Eigen::Vector3d &velocity)
{
    PredictedTrajectory share(21);
    share.beginGrid(stamp, 0.05, 21);
    for (int k = 0; k < 21; ++k) {
        const double s = 0.05 * k;
        const Eigen::Vector3d p = start + velocity * s + Eigen::Vector3d(0.0, 0.0, 0.3 * s * s);
        share.setPoint(k, p.data());
    }
    const Eigen::Vector3d end = velocity + Eigen::Vector3d(0.0, 0.0, 0.6);
    share.setEndVelocity(end.data());
    return share;
}

} // namespace

class TestDroneFormationProblem : public QObject
{
    Q_OBJECT

private slots:
    void gradientsMatchCentralDifferences_data()
    {
        QTest::addColumn<bool>("speedReference");
        QTest::addColumn<double>("spread");
        QTest::newRow("position reference, neighbours close") << false << 0.03;
        QTest::newRow("speed reference, neighbours close") << true << 0.03;
        QTest::newRow("speed reference, spread out") << true << 1.0;
    }

    void gradientsMatchCentralDifferences()
    {
        QFETCH(bool, speedReference);
        QFETCH(double, spread);
        FormationProblemSettings settings;
        settings.speedReference = speedReference;
        DroneFormationProblem problem = makeProblem(3, settings);
        problem.setReference({0.4, -0.2, 1.0}, {0.3, 0.1, 0.0}, 0.2, 0.1, 0.0);
        // Three neighbours around (0, 0, 1): two sharing a horizon (read inside its grid and, for
        // t past 1.1 s, beyond its end), one only perceived (constant velocity).
        const PredictedTrajectory a = curvedShare(0.1, {0.1, 0.0, 0.95}, {-0.1, 0.05, 0.0});
        const PredictedTrajectory b = curvedShare(0.05, {-0.05, 0.1, 1.0}, {0.0, -0.1, 0.02});
        PredictedTrajectory c(1);
        c.setConstantVelocity(0.1, {0.0, -0.12, 1.05}, {0.05, 0.0, -0.05});
        problem.addNeighbour(a);
        problem.addNeighbour(b);
        problem.addNeighbour(c);

        const DerivativeChecker checker(problem);
        std::mt19937 rng(7);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(7);
        DroneFormationProblem::packState({0.0, 0.0, 1.0}, Eigen::Vector3d::Zero(), 0.1, x);
        int activePoints = 0;
        for (int point = 0; point < 12; ++point) {
            const double t = 0.1 + 0.11 * point;
            const Eigen::VectorXd xp = x + randomVector(rng, 7, spread);
            const Eigen::VectorXd u = problem.hoverInput() + randomVector(rng, 4, 3.0);
            const Eigen::VectorXd lambda = randomVector(rng, 7, 2.0);
            const DerivativeCheckReport report = checker.check(t, xp, u, lambda);
            QVERIFY2(report.passed(1e-6), qPrintable(report.describe()));
            bool active = false;
            for (const PredictedTrajectory *n : {&a, &b, static_cast<const PredictedTrajectory *>(&c)})
                active = active || (xp.head<3>() - n->position(t)).norm() < settings.collisionRadius;
            activePoints += active ? 1 : 0;
        }
        if (spread < 0.1)
            QVERIFY2(activePoints >= 10, "the collision terms must be active at most test points");
    }

    void collisionGradientIsTheCentralizedOnesForThatDrone()
    {
        // Two drones 0.2 m apart (inside R_r = 0.3): drone 0's state gradient in the decentralized
        // problem, with drone 1 given by a constant share at its position, equals the centralized
        // problem's gradient in drone 0's state.
        FormationProblemSettings settings;
        Result<FormationProblem> createdCentral = FormationProblem::create(2, settings);
        QVERIFY(createdCentral.ok());
        FormationProblem central = std::move(createdCentral).value();
        const Eigen::Vector3d p0(0.0, 0.0, 1.0), p1(0.15, 0.1, 1.05), v0(0.1, 0.0, 0.0), v1(-0.2, 0.0, 0.1);
        central.setReference(0, {1.0, 0.0, 1.0}, Eigen::Vector3d::Zero(), 0.0, 0.0);
        central.setReference(1, {-1.0, 0.0, 1.0}, Eigen::Vector3d::Zero(), 0.0, 0.0);
        Eigen::VectorXd X = Eigen::VectorXd::Zero(14);
        FormationProblem::packState(0, p0, v0, 0.0, X);
        FormationProblem::packState(1, p1, v1, 0.0, X);
        central.updateNeighbours(X);
        Eigen::VectorXd U = central.hoverInput(), Lambda = Eigen::VectorXd::Constant(14, 0.3);
        Eigen::VectorXd hxCentral(14), huCentral(8);
        central.hamiltonianGradients(0.0, X, U, Lambda, hxCentral, huCentral);

        DroneFormationProblem drone = makeProblem(1, settings);
        drone.setReference({1.0, 0.0, 1.0}, Eigen::Vector3d::Zero(), 0.0, 0.0, 0.0);
        PredictedTrajectory other(1);
        other.setConstantVelocity(0.0, p1, v1);
        drone.addNeighbour(other);
        Eigen::VectorXd x = X.head(7), u = U.head(4), lambda = Lambda.head(7), hx(7), hu(4);
        drone.hamiltonianGradients(0.0, x, u, lambda, hx, hu);
        QVERIFY((hx - hxCentral.head(7)).norm() <= 1e-12 * hx.norm());
        QVERIFY((hu - huCentral.head(4)).norm() <= 1e-12 * (1.0 + hu.norm()));
        QVERIFY(std::abs(hx(0) - 2.0 * settings.positionWeight * (p0.x() - 1.0)) > 1.0); // collision term active
    }

    void validation()
    {
        FormationProblemSettings bad;
        bad.accelerationWeight = 0.0;
        Result<DroneFormationProblem> refused = DroneFormationProblem::create(2, bad);
        QVERIFY(!refused.ok());
        QVERIFY2(refused.error().where.contains(QLatin1String("accelerationWeight")), qPrintable(refused.error().toString()));
        Result<DroneFormationProblem> tooMany = DroneFormationProblem::create(-1, FormationProblemSettings{});
        QVERIFY(!tooMany.ok());
        QVERIFY(tooMany.error().where.contains(QLatin1String("maxNeighbours")));
    }
};

QTEST_GUILESS_MAIN(TestDroneFormationProblem)
#include "tst_droneformationproblem.moc"

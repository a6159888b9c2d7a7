// The formation reference point: trajectory primitives (velocity = derivative of position,
// start and end where documented) and FormationMotion's queue of segments.

#include "engine/FormationMotion.h"
#include "formation/Trajectory.h"

#include <QTest>

#include <numbers>

using namespace swarm;
using formation::Trajectory;
using formation::TrajectoryKind;

Q_DECLARE_METATYPE(formation::Trajectory)

class TestFormationMotion : public QObject
{
    Q_OBJECT

private slots:
    void velocityIsTheDerivative_data();
    void velocityIsTheDerivative();
    void primitivesStartAndEndWhereDocumented();
    void waypointsChainAndHold();
    void holdStopsWhereTheReferenceIs();
};

namespace {
const formation::MissionReference kOrigin = formation::MissionReference::hover(Eigen::Vector3d(0.5, -0.5, 1.0));
}

void TestFormationMotion::velocityIsTheDerivative_data()
{
    QTest::addColumn<Trajectory>("trajectory");
    Trajectory line;
    line.kind = TrajectoryKind::Line;
    line.end = Eigen::Vector3d(2.0, 1.0, 1.5);
    Trajectory circle;
    circle.kind = TrajectoryKind::Circle;
    circle.radius = 0.8;
    circle.turns = -1.5;
    Trajectory eight;
    eight.kind = TrajectoryKind::FigureEight;
    eight.loops = 2.0;
    QTest::newRow("line") << line;
    QTest::newRow("circle, clockwise") << circle;
    QTest::newRow("figure-eight") << eight;
}

void TestFormationMotion::velocityIsTheDerivative()
{
    QFETCH(Trajectory, trajectory);
    const double duration = 12.0, h = 1e-5;
    for (double t = 0.3; t < duration; t += 0.7) {
        const auto r = formation::trajectoryReference(trajectory, kOrigin, duration, t);
        const auto a = formation::trajectoryReference(trajectory, kOrigin, duration, t - h);
        const auto b = formation::trajectoryReference(trajectory, kOrigin, duration, t + h);
        const Eigen::Vector3d numeric = (b.position - a.position) / (2 * h);
        QVERIFY2((numeric - r.velocity).norm() < 1e-6, qPrintable(QStringLiteral("t = %1").arg(t)));
    }
}

void TestFormationMotion::primitivesStartAndEndWhereDocumented()
{
    Trajectory line;
    line.kind = TrajectoryKind::Line;
    line.end = Eigen::Vector3d(2.0, 1.0, 1.5);
    QVERIFY((formation::trajectoryReference(line, kOrigin, 5.0, 0.0).position - kOrigin.position).norm() < 1e-12);
    const auto end = formation::trajectoryReference(line, kOrigin, 5.0, 5.0);
    QVERIFY((end.position - line.end).norm() < 1e-12);
    QVERIFY(end.velocity.norm() < 1e-12); // minimum jerk: at rest at both ends
    QVERIFY((formation::trajectoryReference(line, kOrigin, 5.0, 9.0).position - line.end).norm() < 1e-12);

    Trajectory eight; // starts at its centre, at the origin's altitude, and comes back after a loop
    eight.kind = TrajectoryKind::FigureEight;
    eight.centre = Eigen::Vector2d(0.5, -0.5);
    QVERIFY((formation::trajectoryReference(eight, kOrigin, 20.0, 0.0).position - kOrigin.position).norm() < 1e-12);
    const auto quarter = formation::trajectoryReference(eight, kOrigin, 20.0, 5.0);
    QCOMPARE(quarter.position.x(), 0.5 + 1.0); // w/2 at a quarter loop
    QCOMPARE(quarter.position.z(), 1.0);

    // A circle starts where the formation is (no step in the reference) and is on its curve once
    // the 2 s lead-in is over.
    Trajectory circle;
    circle.kind = TrajectoryKind::Circle;
    circle.centre = Eigen::Vector2d(0.0, 0.0);
    circle.radius = 0.8;
    QVERIFY((formation::trajectoryReference(circle, kOrigin, 10.0, 0.0).position - kOrigin.position).norm() < 1e-12);
    for (double t = 2.0; t <= 10.0; t += 0.5)
        QVERIFY(std::abs(formation::trajectoryReference(circle, kOrigin, 10.0, t).position.head<2>().norm() - 0.8) < 1e-12);
    double largestStep = 0.0; // 10 ms apart, as the engine samples it
    for (double t = 0.0; t < 10.0; t += 0.01) {
        const auto a = formation::trajectoryReference(circle, kOrigin, 10.0, t).position;
        const auto b = formation::trajectoryReference(circle, kOrigin, 10.0, t + 0.01).position;
        largestStep = std::max(largestStep, (b - a).norm());
    }
    QVERIFY2(largestStep < 0.01, qPrintable(QString::number(largestStep))); // under 1 m/s
}

void TestFormationMotion::waypointsChainAndHold()
{
    engine::FormationMotion motion;
    motion.holdAt(kOrigin);
    const std::vector<Eigen::Vector3d> waypoints{{1.5, -0.5, 1.0}, {1.5, 0.5, 1.0}};
    motion.throughWaypoints(waypoints, 0.5, 10.0); // legs of 1 m at 0.5 m/s: 2 s each
    Eigen::Vector3d previous = kOrigin.position, atFirst = Eigen::Vector3d::Zero();
    double maxStep = 0.0;
    for (int k = 0; k <= 500; ++k) {
        const double t = 10.0 + 0.01 * k;
        const Eigen::Vector3d p = motion.at(t).position;
        maxStep = std::max(maxStep, (p - previous).norm());
        previous = p;
        if (k == 200)
            atFirst = p;
    }
    QVERIFY2(maxStep < 0.02, qPrintable(QString::number(maxStep))); // continuous: < 1.9 m/s * 10 ms
    QVERIFY((atFirst - waypoints[0]).norm() < 1e-9);
    QVERIFY((previous - waypoints[1]).norm() < 1e-9);
    QVERIFY(!motion.moving());
    QVERIFY(motion.at(16.0).velocity.norm() < 1e-12);
}

void TestFormationMotion::holdStopsWhereTheReferenceIs()
{
    engine::FormationMotion motion;
    motion.holdAt(kOrigin);
    motion.atVelocity(Eigen::Vector3d(0.2, 0.0, 0.0), 10.0, 0.0);
    const Eigen::Vector3d mid = motion.at(5.0).position;
    motion.hold(5.0);
    QVERIFY(!motion.moving());
    QVERIFY((motion.at(8.0).position - mid).norm() < 1e-12);
    QVERIFY(mid.x() > kOrigin.position.x() + 0.5);
}

QTEST_GUILESS_MAIN(TestFormationMotion)
#include "tst_formationmotion.moc"

#include "FormationFlight.h"

#include "formation/Shape.h"
#include "formation/Trajectory.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace swarm;
using namespace swarm::testsupport;

namespace {

std::vector<Eigen::Vector3d> lineAlongX(int n, double spacing)
{
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < n; ++i)
        out.emplace_back(spacing * i, 0.0, 0.0);
    return out;
}

formation::Shape shapeAt(formation::Shape shape, const Eigen::Vector3d &referencePoint)
{
    shape.centre = referencePoint.head<2>();
    shape.altitude = referencePoint.z();
    return shape;
}

/// Four drones on a line 0.5 m apart, flying into a 1 m diamond around (0.75, 0, 1).
FormationFlight lineIntoTheDiamond(double seconds)
{
    FormationFlight flight;
    flight.start = lineAlongX(4, 0.5);
    flight.shape = shapeAt(formation::Shape::builtIn(formation::ShapeKind::Diamond, 1.0), {0.75, 0.0, 1.0});
    flight.seconds = seconds;
    return flight;
}

/// The formation's reference point on a circle: from where it is, (0.75, 0, 1), about a centre
/// `radius` to its -x side, at `speed` for `seconds`, with the speed reference of thesis §6.9.
void circle(FormationFlight &flight, double radius, double speed, double seconds, double after)
{
    flight.moveAt = after;
    flight.move.kind = engine::MoveFormationCommand::Kind::Trajectory;
    flight.move.trajectory.kind = formation::TrajectoryKind::Circle;
    flight.move.trajectory.centre = Eigen::Vector2d(0.75 - radius, 0.0);
    flight.move.trajectory.radius = radius;
    flight.move.trajectory.turns = speed * seconds / (2.0 * std::numbers::pi * radius);
    flight.move.duration = seconds;
    flight.adjustEngine = [](engine::EngineSettings &s) { s.controller.problem.speedReference = true; };
}

void report(const char *name, const FlightFigures &f)
{
    qInfo("%s: time to formation %.2f s, mean deviation %.1f mm, max %.1f mm, min distance %.3f m, "
          "rejected %llu, untrusted %llu of %llu ticks",
          name, f.timeToFormation, f.meanDeviationAfter * 1000, f.maxDeviationAfter * 1000, f.minPairDistance,
          static_cast<unsigned long long>(f.rejected), static_cast<unsigned long long>(f.untrusted),
          static_cast<unsigned long long>(f.formationTicks));
}

const double kCollisionRadius = engine::FormationLoop::Settings{}.problem.collisionRadius;

} // namespace

/// Closed-loop formation flights through the engine (SwarmEngine's tick: connect, take off, go to
/// formation) on the simulator with the real firmware model, mocap noise and latency, radio
/// latency and loss (defaults of docs/simulation.md), judged on the simulator's true states: the
/// figures of docs/controller.md §6 and the README.
class TestFormationFlight : public QObject
{
    Q_OBJECT

private slots:
    void lineIntoDiamond()
    {
        const FlightFigures f = fly(lineIntoTheDiamond(12.0));
        report("line -> diamond", f);
        QVERIFY2(f.failure.isEmpty(), qPrintable(f.failure));
        QVERIFY(f.timeToFormation <= 6.0);
        QVERIFY(f.meanDeviationAfter < 0.02);
        QVERIFY(f.minPairDistance >= 0.9 * kCollisionRadius);
        QCOMPARE(f.rejected, 0u);
    }

    void squareIntoDiamondBreaksTheTie()
    {
        // Every corner of the square is equally far from two vertices of the diamond: two optimal
        // assignments (all turn left or all turn right) that a symmetric MPC could fight over
        // (docs/controller.md, 5. Formation taxonomy). The assignment's tie rule picks one and the
        // drones rotate together without meeting.
        const double half = 0.5;
        const Eigen::Vector3d centre(1.0, 1.0, 1.0);
        const double r = half * std::sqrt(2.0);
        FormationFlight flight;
        for (const Eigen::Vector2d &corner : {Eigen::Vector2d(-half, -half), Eigen::Vector2d(half, -half),
                                              Eigen::Vector2d(half, half), Eigen::Vector2d(-half, half)})
            flight.start.emplace_back(centre.x() + corner.x(), centre.y() + corner.y(), 0.0);
        flight.shape = shapeAt(formation::Shape::custom({{r, 0, 0}, {0, r, 0}, {-r, 0, 0}, {0, -r, 0}}), centre);
        const FlightFigures f = fly(flight);
        report("square -> diamond (tie)", f);
        QVERIFY2(f.failure.isEmpty(), qPrintable(f.failure));
        QVERIFY(f.timeToFormation <= 6.0);
        QVERIFY(f.meanDeviationAfter < 0.02);
        QVERIFY(f.minPairDistance >= 0.9 * kCollisionRadius);
        QCOMPARE(f.rejected, 0u);
    }

    void sixteenDronesIntoGrid()
    {
        FormationFlight flight;
        // Two rows of eight 0.5 m apart, centred on the origin to fit the default geofence (x +-3 m).
        for (int i = 0; i < 16; ++i)
            flight.start.emplace_back(0.5 * (i % 8) - 1.75, 0.8 * (i / 8), 0.0);
        flight.shape = shapeAt(formation::Shape::builtIn(formation::ShapeKind::Grid, 0.8), {0.0, 0.4, 1.2});
        const FlightFigures f = fly(flight);
        report("16 drones -> grid", f);
        QVERIFY2(f.failure.isEmpty(), qPrintable(f.failure));
        QVERIFY(f.timeToFormation <= 8.0);
        QVERIFY(f.meanDeviationAfter < 0.02);
        QVERIFY(f.minPairDistance >= 0.9 * kCollisionRadius);
        QCOMPARE(f.rejected, 0u);
        // trustedResidual is per drone (control::formationSolverSettings): 16 drones are held to
        // the bound 4 drones are, not to one four times tighter (321 of 1200 untrusted before).
        QVERIFY2(f.untrusted * 100 <= f.formationTicks,
                 qPrintable(QStringLiteral("%1 of %2 steps untrusted").arg(f.untrusted).arg(f.formationTicks)));
    }

    void followsAMovingReference()
    {
        // After 4 s in place, the reference point circles at 0.25 m/s (radius 1 m).
        FormationFlight flight = lineIntoTheDiamond(16.0);
        circle(flight, 1.0, 0.25, 12.0, 4.0);
        flight.window = 12.0;
        const FlightFigures f = fly(flight);
        report("moving reference", f);
        QVERIFY2(f.failure.isEmpty(), qPrintable(f.failure));
        QVERIFY(f.timeToFormation <= 6.0);
        QVERIFY(f.meanDeviationAfter < 0.02);
        QVERIFY(f.minPairDistance >= 0.9 * kCollisionRadius);
    }

    void tenMinutesWithoutARejectedStep()
    {
        // A diamond circling slowly (0.05 m/s, radius 0.5 m) for ten minutes (thesis §6.10 timing
        // runs are that long). The default 250 mAh cell hovers about 7 minutes
        // (vehicle::VehicleParameters): these drones carry 500 mAh, the figures are the controller's.
        FormationFlight flight = lineIntoTheDiamond(600.0);
        circle(flight, 0.5, 0.05, 600.0, 0.0);
        flight.window = 595.0;
        flight.adjustDrone = [](sim::DroneSetup &d) { d.vehicle.batteryCapacity = 0.5; };
        const FlightFigures f = fly(flight);
        report("ten minutes", f);
        QVERIFY2(f.failure.isEmpty(), qPrintable(f.failure));
        QCOMPARE(f.rejected, 0u);
        QVERIFY(std::isfinite(f.meanDeviationAfter));
        QVERIFY(f.meanDeviationAfter < 0.02);
        QVERIFY(f.maxDeviationAfter < 0.06);
    }

    void forcedDivergenceIsDetectedAndFallsBack()
    {
        // A residual bound no step can meet: every step is rejected and reported, and the per-drone
        // fallback flies the swarm into its slots instead of flying on a bad solution. (1e-12 is
        // not such a bound: now and then a step lands below it, 3e-13 seen.) The supervisor's
        // controller-failure rule would land the swarm after 50 rejections (tst_safetysupervisor
        // tests it); here it is off so the fallback flies all 8 s.
        FormationFlight flight = lineIntoTheDiamond(8.0);
        flight.adjustEngine = [](engine::EngineSettings &s) {
            s.controller.solver.maxResidual = 1e-300;
            s.controller.solver.trustedResidual = 1e-300;
            s.safety.controllerFailureEnabled = false;
        };
        const FlightFigures f = fly(flight);
        report("forced divergence", f);
        QVERIFY2(f.failure.isEmpty(), qPrintable(f.failure));
        // Every one of the 800 control ticks (8 s at 100 Hz) of the formation is a rejected step.
        QCOMPARE(f.formationTicks, 800u);
        QCOMPARE(f.rejected, f.formationTicks);
        QVERIFY(f.timeToFormation <= 6.0);
        QVERIFY(f.minPairDistance >= 0.9 * kCollisionRadius);
    }
};

QTEST_GUILESS_MAIN(TestFormationFlight)
#include "tst_formationflight.moc"

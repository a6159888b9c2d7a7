// PotentialFieldController (thesis §4.3, figure 8b): the dead-zone law's shape read off the
// commanded force, saturation at alpha_max, damping, the repulsion and its neighbour grid against
// all pairs, bad settings, and a closed loop on point masses.

#include "control/NeighbourGrid.h"
#include "control/PotentialFieldController.h"

#include "PointMassSwarm.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>

using namespace swarm;
using namespace swarm::control;

namespace {

const AccelerationCommand kVehicle{0.029, 9.81, 0.35};
constexpr double kCollisionRadius = 0.3;

std::unique_ptr<PotentialFieldController> makeController(int drones, const PotentialFieldSettings &settings)
{
    auto created = PotentialFieldController::create(drones, settings, kVehicle, kCollisionRadius);
    if (!created)
        qFatal("PotentialFieldController::create failed: %s", qPrintable(created.error().toString()));
    return std::move(created).value();
}

/// The settings whose commanded acceleration is the thesis' speed s(r) itself: k_v = 1 and no cap.
PotentialFieldSettings unitVelocityGain()
{
    PotentialFieldSettings s;
    s.velocityGain = 1.0;
    s.maxApproachSpeed = 100.0;
    return s;
}

/// One drone at rest at the origin with its slot at `slot`: the commanded acceleration without gravity.
Eigen::Vector3d accelerationTowards(PotentialFieldController &controller, const Eigen::Vector3d &slot,
                                    const Eigen::Vector3d &velocity = Eigen::Vector3d::Zero())
{
    ControlledDrone drone;
    drone.velocity = velocity;
    drone.referencePosition = slot;
    ControlCommand command;
    controller.step(0.0, 0.01, std::span(&drone, 1), std::span(&command, 1));
    return command.force / kVehicle.mass - Eigen::Vector3d(0.0, 0.0, kVehicle.gravity);
}

/// s(r) as thesis §4.3 writes it, for the expected values.
double thesisSpeed(const PotentialFieldSettings &s, double r)
{
    if (r <= s.deadZone)
        return 0.0;
    if (r <= s.linearZone)
        return s.attractionGain * (r - s.deadZone);
    return s.quadraticGain * (r - s.linearZone) * (r - s.linearZone) + s.attractionGain * (r - s.deadZone);
}

} // namespace

class TestPotentialField : public QObject
{
    Q_OBJECT

private slots:
    void deadZoneShape_data()
    {
        QTest::addColumn<double>("distance");
        const PotentialFieldSettings s;
        QTest::newRow("on the slot") << 0.0;
        QTest::newRow("inside d1") << 0.5 * s.deadZone;
        QTest::newRow("at d1") << s.deadZone;
        QTest::newRow("linear zone") << 0.5 * (s.deadZone + s.linearZone);
        QTest::newRow("at d2") << s.linearZone;
        QTest::newRow("quadratic zone") << s.linearZone + 0.4;
        QTest::newRow("far") << 1.5;
    }

    void deadZoneShape()
    {
        // Along a slanted direction, so the law acts on the 3-D error's norm along its direction.
        QFETCH(double, distance);
        const PotentialFieldSettings s = unitVelocityGain();
        auto controller = makeController(1, s);
        const Eigen::Vector3d direction = Eigen::Vector3d(0.6, -0.3, 0.2).normalized();
        const Eigen::Vector3d a = accelerationTowards(*controller, distance * direction);
        const Eigen::Vector3d expected = thesisSpeed(s, distance) * direction;
        QVERIFY2((a - expected).norm() < 1e-12,
                 qPrintable(QStringLiteral("a = %1, expected %2").arg(a.norm()).arg(expected.norm())));
    }

    void continuousAtTheZoneEdges_data()
    {
        QTest::addColumn<double>("edge");
        const PotentialFieldSettings s;
        QTest::newRow("d1") << s.deadZone;
        QTest::newRow("d2") << s.linearZone;
    }

    void continuousAtTheZoneEdges()
    {
        QFETCH(double, edge);
        auto controller = makeController(1, unitVelocityGain());
        const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
        const double h = 1e-7;
        const double below = accelerationTowards(*controller, (edge - h) * x).x();
        const double above = accelerationTowards(*controller, (edge + h) * x).x();
        // Both sides within a slope's worth (alpha h plus the quadratic term): no jump.
        QVERIFY2(std::abs(above - below) < 4.0 * h, qPrintable(QString::number(above - below)));
    }

    void approachSpeedIsCapped()
    {
        PotentialFieldSettings s = unitVelocityGain();
        s.maxApproachSpeed = 0.8;
        auto controller = makeController(1, s);
        QCOMPARE(accelerationTowards(*controller, Eigen::Vector3d(0.0, 0.0, 1.2)).z(), 0.8);
    }

    void dampsTheVelocityOnTheSlot()
    {
        const PotentialFieldSettings s;
        auto controller = makeController(1, s);
        const Eigen::Vector3d v(0.1, -0.2, 0.05);
        QVERIFY((accelerationTowards(*controller, Eigen::Vector3d::Zero(), v) + s.velocityGain * v).norm() < 1e-12);
    }

    void saturatesAtMaxTilt()
    {
        // A slot 10 m away: the law asks far more than alpha_max allows; the horizontal part is
        // cut to g tan(alpha_max), keeping its direction, so the thrust vector tilts by alpha_max.
        auto controller = makeController(1, PotentialFieldSettings{});
        const Eigen::Vector3d slot(8.0, -6.0, 0.0);
        const Eigen::Vector3d a = accelerationTowards(*controller, slot);
        QCOMPARE(a.head<2>().norm(), kVehicle.gravity * std::tan(kVehicle.maxTilt));
        QVERIFY((a.head<2>().normalized() - slot.head<2>().normalized()).norm() < 1e-12);
        const Eigen::Vector3d force = kVehicle.mass * (a + Eigen::Vector3d(0, 0, kVehicle.gravity));
        QVERIFY(std::abs(std::atan2(force.head<2>().norm(), force.z()) - kVehicle.maxTilt) < 1e-12);
        // Vertically the thrust stays within 0.5..1.5 m g (here while moving away from the slot,
        // so the damping adds to the attraction: k_v (1 + 1.5) m/s = 10 m/s^2 asked).
        const Eigen::Vector3d up(0, 0, 10.0), falling(0, 0, -1.5);
        QCOMPARE(accelerationTowards(*controller, up, falling).z(), 0.5 * kVehicle.gravity);
        QCOMPARE(accelerationTowards(*controller, -up, -falling).z(), -0.5 * kVehicle.gravity);
    }

    void repulsionInsideItsRangeOnly_data()
    {
        QTest::addColumn<double>("distance");
        QTest::addColumn<double>("expectedSpeed");
        const PotentialFieldSettings s;
        const double range = kCollisionRadius + s.repulsionMargin;
        QTest::newRow("beyond the range") << range + 0.01 << 0.0;
        QTest::newRow("at the range") << range << 0.0;
        QTest::newRow("half way in") << range - 0.5 * s.repulsionMargin << 0.5 * s.repulsionGain;
        QTest::newRow("at R_r") << kCollisionRadius << s.repulsionGain;
        QTest::newRow("inside R_r") << kCollisionRadius - 0.1 << s.repulsionGain * (1.0 + 0.1 / s.repulsionMargin);
    }

    void repulsionInsideItsRangeOnly()
    {
        // Two drones at rest, each on its own slot (no attraction): each is pushed straight away
        // from the other with the repulsion speed times k_v, equal and opposite.
        QFETCH(double, distance);
        QFETCH(double, expectedSpeed);
        PotentialFieldSettings s;
        s.velocityGain = 1.0; // below the saturation at every distance of the table
        auto controller = makeController(2, s);
        const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, 0.5).normalized();
        std::vector<ControlledDrone> drones(2);
        drones[0].position = drones[0].referencePosition = Eigen::Vector3d(0.3, 0.1, 1.0);
        drones[1].position = drones[1].referencePosition = drones[0].position + distance * axis;
        std::vector<ControlCommand> out(2);
        controller->step(0.0, 0.01, drones, out);
        const Eigen::Vector3d hover(0.0, 0.0, kVehicle.mass * kVehicle.gravity);
        const Eigen::Vector3d expected = kVehicle.mass * s.velocityGain * expectedSpeed * axis;
        QVERIFY2((out[1].force - hover - expected).norm() < 1e-12,
                 qPrintable(QString::number((out[1].force - hover).norm())));
        QVERIFY((out[0].force - hover + expected).norm() < 1e-12);
    }

    void gridFindsExactlyThePairsWithinTheRadius()
    {
        // 60 points in a box across the origin (negative cells too), against every pair.
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
        std::vector<Eigen::Vector3d> points(60);
        for (Eigen::Vector3d &p : points)
            p = Eigen::Vector3d(coordinate(rng), coordinate(rng), 0.3 * coordinate(rng));
        const double radius = 0.45;
        NeighbourGrid grid(80);
        grid.build(points, radius);
        std::set<std::pair<int, int>> found;
        int visits = 0;
        grid.forEachPair([&](int i, int j, double distance) {
            ++visits;
            found.insert({i, j});
            QVERIFY(i < j);
            QVERIFY(std::abs(distance - (points[i] - points[j]).norm()) < 1e-15);
        });
        std::set<std::pair<int, int>> expected;
        for (int i = 0; i < 60; ++i)
            for (int j = i + 1; j < 60; ++j)
                if ((points[i] - points[j]).norm() < radius)
                    expected.insert({i, j});
        QVERIFY(expected.size() > 20); // the case has pairs to find
        QCOMPARE(found, expected);
        QCOMPARE(visits, static_cast<int>(expected.size())); // each pair once
    }

    void rejectsBadSettings_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<double>("value");
        QTest::newRow("negative dead zone") << "deadZone" << -0.01;
        QTest::newRow("d2 not above d1") << "linearZone" << 0.01;
        QTest::newRow("zero attraction") << "attractionGain" << 0.0;
        QTest::newRow("negative beta") << "quadraticGain" << -1.0;
        QTest::newRow("NaN cap") << "maxApproachSpeed" << std::nan("");
        QTest::newRow("zero damping") << "velocityGain" << 0.0;
        QTest::newRow("zero margin") << "repulsionMargin" << 0.0;
        QTest::newRow("negative repulsion") << "repulsionGain" << -0.5;
        QTest::newRow("infinite yaw gain") << "yawGain" << HUGE_VAL;
    }

    void rejectsBadSettings()
    {
        QFETCH(QString, field);
        QFETCH(double, value);
        PotentialFieldSettings s;
        double *const fields[] = {&s.deadZone,        &s.linearZone,       &s.attractionGain,
                                  &s.quadraticGain,   &s.maxApproachSpeed, &s.velocityGain,
                                  &s.repulsionMargin, &s.repulsionGain,    &s.yawGain};
        const char *const names[] = {"deadZone",        "linearZone",       "attractionGain",
                                     "quadraticGain",   "maxApproachSpeed", "velocityGain",
                                     "repulsionMargin", "repulsionGain",    "yawGain"};
        for (std::size_t k = 0; k < std::size(names); ++k)
            if (field == QLatin1String(names[k]))
                *fields[k] = value;
        QVERIFY(PotentialFieldSettings{}.validate());
        auto created = PotentialFieldController::create(4, s, kVehicle, kCollisionRadius);
        QVERIFY(!created);
        QCOMPARE(created.error().where, QStringLiteral("PotentialFieldSettings.") + field);
    }

    void pointMassesReachTheDiamondApart()
    {
        // Four point masses on a line 0.5 m apart fly to a 1 m diamond: within 5 cm of every slot
        // after 6 s, and never closer than 0.9 R_r on the way.
        const std::vector<Eigen::Vector3d> targets{
            {0.25, 0.0, 1.0}, {0.75, 0.5, 1.0}, {0.75, -0.5, 1.0}, {1.25, 0.0, 1.0}};
        test::PointMassSwarm swarm({{0.0, 0.0, 1.0}, {0.5, 0.0, 1.0}, {1.0, 0.0, 1.0}, {1.5, 0.0, 1.0}});
        auto controller = makeController(4, PotentialFieldSettings{});
        std::vector<ControlledDrone> drones(4);
        std::vector<ControlCommand> out(4);
        double closest = 10.0;
        for (int tick = 0; tick < 600; ++tick) {
            swarm.observe(drones, targets);
            controller->step(0.01 * tick, 0.01, drones, out);
            swarm.advance(out, 0.01);
            for (int i = 0; i < 4; ++i)
                for (int j = i + 1; j < 4; ++j)
                    closest = std::min(closest, (swarm.position[i] - swarm.position[j]).norm());
        }
        QVERIFY2(swarm.worstError(targets) < 0.05, qPrintable(QString::number(swarm.worstError(targets))));
        QVERIFY2(closest >= 0.9 * kCollisionRadius, qPrintable(QString::number(closest)));
    }
};

QTEST_GUILESS_MAIN(TestPotentialField)
#include "tst_potentialfield.moc"

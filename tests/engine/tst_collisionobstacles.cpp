// The collision safety filter keeps the formation clear of airborne drones that are not in it
// (docs/controller.md, "Collision safety", Obstacles): through the engine on the simulated world,
// three drones in formation, one held out of it (it hovers on its own pilot), then the formation
// of the other two moved so that a member's slot runs straight through where it hovers. Judged on
// the simulator's true positions at every tick.

#include "EngineRig.h"

#include <QTest>

#include <limits>

using namespace swarm;
using engine::FlightState;
using swarm::testing::Rig;

namespace {

/// After every tick: the closest true approach of two airborne drones.
class TrueSeparation final : public engine::EngineObserver
{
public:
    explicit TrueSeparation(const sim::SimulatedWorld &world) : m_world(world) {}

    void tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample> drones) override
    {
        for (std::size_t i = 0; i < drones.size(); ++i) {
            for (std::size_t j = i + 1; j < drones.size(); ++j) {
                if (!engine::isAirborne(drones[i].state) || !engine::isAirborne(drones[j].state))
                    continue;
                const double d =
                    (m_world.drone(i).state().body.position - m_world.drone(j).state().body.position).norm();
                if (d < minDistance) {
                    minDistance = d;
                    at = timing.t;
                }
            }
        }
    }
    void eventRaised(const engine::EngineEvent &) override {}
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}

    double minDistance = std::numeric_limits<double>::infinity(); ///< m
    double at = 0.0;                                              ///< s, run time

private:
    const sim::SimulatedWorld &m_world;
};

} // namespace

class TestCollisionObstacles : public QObject
{
    Q_OBJECT

private slots:
    void theFormationFliesAroundAHoveringNonMember();
};

void TestCollisionObstacles::theFormationFliesAroundAHoveringNonMember()
{
    double collisionRadius = 0.0;
    Rig rig(sim::droneGrid({3, 3, 0.5, 3}), [&](engine::EngineSettings &s) {
        QVERIFY(s.controller.safetyFilter.enabled); // the default
        collisionRadius = s.controller.problem.collisionRadius;
    });
    TrueSeparation truth(rig.world);
    rig.engine->addObserver(&truth);

    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 2.0));
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    QVERIFY(rig.reach(FlightState::Hovering, 6.0));
    rig.engine->commands().push(engine::GoToFormationCommand{});
    QVERIFY(rig.reach(FlightState::InFormation, 0.1));
    rig.runUntil([] { return false; }, 3.0);

    // One drone leaves the formation and hovers where it is; the other two keep their slots.
    const std::size_t held = 2;
    rig.engine->commands().push(engine::HoldCommand{{static_cast<int>(held)}});
    QVERIFY(rig.runUntil([&] { return rig.engine->state(held) == FlightState::Hovering; }, 0.1));
    rig.runUntil([] { return false; }, 1.0);

    // The formation moves at 0.5 m/s along the line from the member nearest the hovering drone to
    // it, twice that distance: that member's slot runs straight through the hovering drone.
    const auto at = [&](std::size_t i) { return rig.world.drone(i).state().body.position; };
    const std::size_t mover = (at(0) - at(held)).norm() < (at(1) - at(held)).norm() ? 0 : 1;
    Eigen::Vector3d toHeld = at(held) - at(mover);
    toHeld.z() = 0.0;
    engine::MoveFormationCommand move;
    move.kind = engine::MoveFormationCommand::Kind::Velocity;
    move.velocity = 0.5 * toHeld.normalized();
    move.duration = 2.0 * toHeld.norm() / 0.5;
    rig.engine->commands().push(move);
    const double moveStart = rig.runner->time();
    rig.runUntil([] { return false; }, move.duration + 3.0);
    const QString figures =
        QStringLiteral("min true distance %1 m at t = %2 s (the move started at %3 s, %4 m from the hovering drone), "
                       "0.9 R_r = %5 m")
            .arg(truth.minDistance, 0, 'f', 3)
            .arg(truth.at, 0, 'f', 2)
            .arg(moveStart, 0, 'f', 2)
            .arg(toHeld.norm(), 0, 'f', 3)
            .arg(0.9 * collisionRadius, 0, 'f', 3);
    qInfo("%s", qPrintable(figures));
    QVERIFY2(truth.minDistance >= 0.9 * collisionRadius, qPrintable(figures));
    QCOMPARE(rig.log.count(QStringLiteral("safety.min_distance")), 0);

    QCOMPARE(rig.engine->state(held), FlightState::Hovering); // it stayed out of the formation throughout

    rig.engine->commands().push(engine::LandCommand{});
    QVERIFY(rig.reach(FlightState::Landed, 12.0));
}

QTEST_GUILESS_MAIN(TestCollisionObstacles)
#include "tst_collisionobstacles.moc"

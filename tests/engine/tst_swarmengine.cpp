// The engine's flight state machine and commands, driven through the simulated world's radio
// and mocap (the real boundaries): connect, take off, formation, moves, change of formation,
// land; emergency stop from every flight state (judged on the uplink packets and the simulated
// motors); refused commands say why.

#include "EngineRig.h"

#include "formation/Shape.h"
#include "radio/CrtpMessages.h"

#include <QTest>

using namespace swarm;
using engine::FlightState;
using swarm::testing::Rig;


class TestSwarmEngine : public QObject
{
    Q_OBJECT

private slots:
    void connectsTakesOffFliesAndLands();
    void emergencyStopFromEveryState_data();
    void emergencyStopFromEveryState();
    void refusedCommandsSayWhy();
    void changeFormationInFlight();
    void changeControllerOnTheGroundAndInFlight();
    void invalidSettingsAreRefused();
    void overdueLandingIsReported();
};

void TestSwarmEngine::connectsTakesOffFliesAndLands()
{
    Rig rig;
    QVERIFY(rig.all(FlightState::Idle));
    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 2.0));
    QVERIFY(rig.runner->time() < 1.0); // TOC, block and first sample over the radio
    rig.runUntil([] { return false; }, 0.3); // a few log samples (100 ms period)
    for (std::size_t i = 0; i < 4; ++i) { // battery over the log subsystem: the drone's pm.vbat
        const double reported = rig.engine->telemetry(i).batteryVoltage, actual = rig.world.drone(i).batteryVoltage();
        QVERIFY2(std::abs(reported - actual) < 0.05, qPrintable(QStringLiteral("%1 V reported, %2 V").arg(reported).arg(actual)));
        QVERIFY(rig.engine->telemetry(i).linkQuality > 90.0);
    }

    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    QVERIFY(rig.reach(FlightState::Hovering, 6.0));
    for (std::size_t i = 0; i < 4; ++i)
        QVERIFY(std::abs(rig.world.drone(i).state().body.position.z() - 1.0) < 0.06);

    rig.engine->commands().push(engine::GoToFormationCommand{});
    QVERIFY(rig.reach(FlightState::InFormation, 0.1));
    rig.runUntil([] { return false; }, 4.0);
    double worst = 0.0;
    for (std::size_t i = 0; i < 4; ++i)
        worst = std::max(worst,
                         (rig.world.drone(i).state().body.position - rig.engine->sample(i).referencePosition).norm());
    QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));

    // Waypoints: the reference point goes there and stops.
    engine::MoveFormationCommand move;
    move.waypoints = {Eigen::Vector3d(0.75, 0.5, 1.2)};
    move.speed = 0.3;
    rig.engine->commands().push(move);
    rig.runUntil([] { return false; }, 6.0);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < 4; ++i)
        centroid += rig.world.drone(i).state().body.position / 4.0;
    QVERIFY2((centroid - Eigen::Vector3d(0.75, 0.5, 1.2)).norm() < 0.05, qPrintable(QStringLiteral("%1 %2 %3").arg(centroid.x()).arg(centroid.y()).arg(centroid.z())));

    rig.engine->commands().push(engine::LandCommand{});
    QVERIFY(rig.reach(FlightState::Landed, 12.0));
    for (std::size_t i = 0; i < 4; ++i) {
        QVERIFY(rig.world.drone(i).state().body.position.z() < 0.02);
        QVERIFY(rig.world.drone(i).motorDuty().isZero(0.0));
    }
    QVERIFY(rig.engine->allDown());
    QCOMPARE(rig.log.count(QStringLiteral("state.landed")), 4);
    QVERIFY(rig.log.telemetry > 0);
    // Every acknowledgement is recorded, so nearly every packet sent has its 'down' answer (the
    // simulated link loses about 1 %; the rest of the difference is the packets still in flight).
    QVERIFY2(rig.log.down > 0.95 * rig.log.up_, qPrintable(QStringLiteral("%1 down for %2 up").arg(rig.log.down).arg(rig.log.up_)));
    QVERIFY(rig.log.down <= rig.log.up_);
    QCOMPARE(rig.log.ticks, static_cast<int>(rig.engine->timing().tick) + 1);
}

void TestSwarmEngine::emergencyStopFromEveryState_data()
{
    QTest::addColumn<int>("state");
    QTest::addColumn<bool>("byFlag"); // the atomic flag instead of the queued command
    for (FlightState s : {FlightState::Idle, FlightState::Connecting, FlightState::Ready, FlightState::TakingOff,
             FlightState::Hovering, FlightState::InFormation, FlightState::Landing, FlightState::Landed}) {
        QTest::addRow("%s, command", engine::toString(s)) << static_cast<int>(s) << false;
        QTest::addRow("%s, flag", engine::toString(s)) << static_cast<int>(s) << true;
    }
}

namespace {

/// A packet that can make a Crazyflie's motors turn: a setpoint with thrust or a position to
/// fly to, a high-level flight command, an arming request.
bool commandsFlight(const crtp::UplinkMessage &m)
{
    if (const auto *rpyt = std::get_if<crtp::RpytSetpoint>(&m))
        return rpyt->thrust != 0;
    if (const auto *arming = std::get_if<crtp::ArmingRequest>(&m))
        return arming->arm;
    return std::holds_alternative<crtp::HoverSetpoint>(m) || std::holds_alternative<crtp::PositionSetpoint>(m)
        || std::holds_alternative<crtp::FullStateSetpoint>(m) || std::holds_alternative<crtp::HighLevelTakeoffLand>(m)
        || std::holds_alternative<crtp::HighLevelGoTo>(m) || std::holds_alternative<crtp::HighLevelStartTrajectory>(m);
}

bool stops(const crtp::UplinkMessage &m)
{
    return std::holds_alternative<crtp::StopSetpoint>(m) || std::holds_alternative<crtp::EmergencyStop>(m);
}

} // namespace

// Judged on the wire and on the motors: the first packet each drone gets after the request is a
// stop, none after it commands flight, and one control period after the stop went out every
// motor of every drone has a duty of exactly 0, and stays so; airborne drones end on the floor.
void TestSwarmEngine::emergencyStopFromEveryState()
{
    QFETCH(int, state);
    QFETCH(bool, byFlag);
    const auto target = static_cast<FlightState>(state);
    Rig rig;
    rig.runUntil([] { return false; }, 0.05);
    // Walk the state machine forward until every drone is in the state of the row.
    const std::vector<std::pair<FlightState, std::function<void()>>> steps{
        {FlightState::Connecting, [&] { rig.engine->commands().push(engine::ConnectCommand{}); }},
        {FlightState::Ready, [] {}},
        {FlightState::TakingOff, [&] { rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0}); }},
        {FlightState::Hovering, [] {}},
        {FlightState::InFormation, [&] { rig.engine->commands().push(engine::GoToFormationCommand{}); }},
        {FlightState::Landing, [&] { rig.engine->commands().push(engine::LandCommand{}); }},
        {FlightState::Landed, [] {}},
    };
    for (const auto &[s, command] : steps) {
        if (rig.all(target))
            break;
        command();
        QVERIFY2(rig.reach(s, 12.0), engine::toString(s));
    }
    const std::size_t n = rig.setups.size();
    const auto lifted = [&] {
        for (std::size_t i = 0; i < n; ++i) {
            if (rig.world.drone(i).state().body.position.z() < 0.05)
                return false;
        }
        return true;
    };
    if (target == FlightState::TakingOff) // off the floor, the motors driving the climb
        QVERIFY(rig.runUntil(lifted, 2.0));
    QVERIFY(rig.all(target));
    QCOMPARE(lifted(), engine::isAirborne(target)); // the row flies what its name says

    const double requested = rig.world.time();
    rig.uplink.recording = true;
    if (byFlag)
        rig.engine->requestEmergencyStop();
    else
        rig.engine->commands().push(engine::EmergencyStopCommand{});
    const double period = rig.engine->settings().controlPeriod;
    std::vector<double> stopSent(n, -1.0);
    QString failure;
    std::size_t judged = 0; // uplink packets already looked at
    rig.runUntil(
        [&] {
            for (; judged < rig.uplink.sent.size(); ++judged) {
                const testing::UplinkTap::Sent &p = rig.uplink.sent[judged];
                if (p.drone < 0)
                    continue;
                auto message = crtp::decodeUplink(p.packet);
                if (!message) {
                    failure = QStringLiteral("undecodable uplink to drone %1: %2")
                                  .arg(p.drone)
                                  .arg(message.error().toString());
                    return true;
                }
                double &sent = stopSent[static_cast<std::size_t>(p.drone)];
                if (sent < 0.0 && !stops(message.value())) {
                    failure = QStringLiteral("drone %1's first packet after the stop (%2 s) is not a stop (port %3)")
                                  .arg(p.drone)
                                  .arg(p.t)
                                  .arg(static_cast<int>(p.packet.port()));
                    return true;
                }
                if (sent < 0.0)
                    sent = p.t;
                if (commandsFlight(message.value())) {
                    failure = QStringLiteral("drone %1 was sent a flight command at %2 s, after its stop")
                                  .arg(p.drone)
                                  .arg(p.t);
                    return true;
                }
            }
            const double now = rig.world.time();
            for (std::size_t i = 0; i < n; ++i) {
                if (stopSent[i] < 0.0) {
                    if (now > requested + 2.0 * period + 1e-9) {
                        failure = QStringLiteral("no stop sent to drone %1 by %2 s (requested at %3 s)")
                                      .arg(i)
                                      .arg(now)
                                      .arg(requested);
                        return true;
                    }
                    continue;
                }
                const Eigen::Vector4d &duty = rig.world.drone(i).motorDuty();
                if (now >= stopSent[i] + period - 1e-9 && !duty.isZero(0.0)) {
                    failure =
                        QStringLiteral("drone %1's motor duty (%2, %3, %4, %5) at %6 s, %7 s after its stop went out")
                            .arg(i)
                            .arg(duty[0])
                            .arg(duty[1])
                            .arg(duty[2])
                            .arg(duty[3])
                            .arg(now)
                            .arg(now - stopSent[i]);
                    return true;
                }
            }
            return false;
        },
        1.5);
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
    for (std::size_t i = 0; i < n; ++i) {
        QVERIFY2(stopSent[i] >= 0.0, qPrintable(QStringLiteral("no stop sent to drone %1").arg(i)));
        // Motors off since at most 1 m up: on the floor after the 0.45 s fall.
        QVERIFY2(rig.world.drone(i).state().body.position.z() < 0.02,
                 qPrintable(
                     QStringLiteral("drone %1 at z = %2 m").arg(i).arg(rig.world.drone(i).state().body.position.z())));
    }
}

void TestSwarmEngine::refusedCommandsSayWhy()
{
    Rig rig;
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0}); // not connected yet
    rig.runUntil([] { return false; }, 0.02);
    const engine::EngineEvent *refused = rig.log.last(QStringLiteral("command.refused"));
    QVERIFY(refused);
    QVERIFY2(refused->message.contains(QStringLiteral("take_off: drone is idle, expected ready or landed")), qPrintable(refused->message));
    QVERIFY(rig.all(FlightState::Idle));

    rig.engine->commands().push(engine::GoToFormationCommand{});
    rig.runUntil([] { return false; }, 0.02);
    QVERIFY(rig.log.last(QStringLiteral("command.refused"))->message.contains(QStringLiteral("no drone is hovering")));

    rig.engine->commands().push(engine::MoveFormationCommand{});
    rig.runUntil([] { return false; }, 0.02);
    QVERIFY(rig.log.last(QStringLiteral("command.refused"))->message.contains(QStringLiteral("no formation is flying")));

    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 2.0));
    rig.engine->commands().push(engine::TakeOffCommand{{}, 5.0}); // above the geofence
    rig.runUntil([] { return false; }, 0.02);
    QVERIFY(rig.log.last(QStringLiteral("command.refused"))->message.contains(QStringLiteral("height 5 m outside")));
    QVERIFY(rig.all(FlightState::Ready));
}

void TestSwarmEngine::changeFormationInFlight()
{
    Rig rig;
    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 2.0));
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    QVERIFY(rig.reach(FlightState::Hovering, 6.0));
    rig.engine->commands().push(engine::GoToFormationCommand{});
    rig.runUntil([] { return false; }, 4.0);

    formation::FormationSpec line = rig.engine->settings().formation;
    line.shape = formation::Shape::builtIn(formation::ShapeKind::Line, 0.6);
    line.shape.centre = Eigen::Vector2d(0.75, 0.0);
    rig.engine->commands().push(engine::ChangeFormationCommand{line});
    double closest = 10.0;
    rig.runUntil([&] {
        for (std::size_t i = 0; i < 4; ++i) {
            for (std::size_t j = i + 1; j < 4; ++j)
                closest = std::min(closest, (rig.world.drone(i).state().body.position - rig.world.drone(j).state().body.position).norm());
        }
        return false;
    }, 5.0);
    const std::vector<Eigen::Vector3d> lineSlots = line.shape.slotPositions(4).value();
    for (std::size_t i = 0; i < 4; ++i) {
        double nearest = 10.0;
        for (const Eigen::Vector3d &s : lineSlots)
            nearest = std::min(nearest, (rig.world.drone(i).state().body.position - s).norm());
        QVERIFY2(nearest < 0.05, qPrintable(QString::number(nearest)));
    }
    QVERIFY2(closest > 0.9 * rig.engine->settings().controller.problem.collisionRadius, qPrintable(QString::number(closest)));
    QCOMPARE(rig.log.count(QStringLiteral("command.refused")), 0);
}

void TestSwarmEngine::changeControllerOnTheGroundAndInFlight()
{
    Rig rig;
    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 2.0));
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    QVERIFY(rig.reach(FlightState::Hovering, 6.0));

    // Hovering: kept for the next go-to-formation, which then flies a shorter horizon.
    engine::FormationLoop::Settings shorter = rig.engine->settings().controller;
    shorter.solver.horizonSteps = 10;
    shorter.problem.collisionRadius = 0.35;
    rig.engine->commands().push(engine::SetControllerCommand{shorter});
    rig.runUntil([] { return false; }, 0.1);
    const engine::EngineEvent *queued = rig.log.last(QStringLiteral("command.set_controller"));
    QVERIFY(queued);
    QVERIFY2(queued->message.contains(QStringLiteral("N 10")) && queued->message.contains(QStringLiteral("next go-to-formation")),
        qPrintable(queued->message));
    QVERIFY(rig.all(FlightState::Hovering));
    rig.engine->commands().push(engine::GoToFormationCommand{});
    rig.runUntil([] { return false; }, 4.0);
    QCOMPARE(rig.engine->formation().settings().solver.horizonSteps, 10);
    QCOMPARE(rig.log.solverStatus, QStringLiteral("ok"));
    const double mpcError = rig.worstSlotError(rig.engine->settings().formation);
    QVERIFY2(mpcError < 0.05, qPrintable(QString::number(mpcError)));

    // In formation: live, the drones stay in their slots while the controller changes under them.
    engine::FormationLoop::Settings pid = shorter;
    pid.kind = control::ControllerKind::HoverPid;
    rig.engine->commands().push(engine::SetControllerCommand{pid});
    double worst = 0.0;
    rig.runUntil([&] {
        worst = std::max(worst, rig.worstSlotError(rig.engine->settings().formation));
        return false;
    }, 3.0);
    const engine::EngineEvent *live = rig.log.last(QStringLiteral("command.set_controller"));
    QVERIFY2(live->message.contains(QStringLiteral("PID")) && live->message.contains(QStringLiteral("live")), qPrintable(live->message));
    QCOMPARE(rig.log.solverStatus, QStringLiteral("pid"));
    QVERIFY(rig.all(FlightState::InFormation));
    QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));

    // A controller the formation cannot be built with is refused, and the one flying stays.
    engine::FormationLoop::Settings broken = shorter;
    broken.solver.horizonSteps = 0;
    rig.engine->commands().push(engine::SetControllerCommand{broken});
    rig.runUntil([] { return false; }, 0.5);
    const engine::EngineEvent *refused = rig.log.last(QStringLiteral("command.refused"));
    QVERIFY(refused);
    QVERIFY2(refused->message.startsWith(QStringLiteral("set_controller: ")), qPrintable(refused->message));
    QCOMPARE(rig.engine->formation().settings().kind, control::ControllerKind::HoverPid);
    QCOMPARE(rig.log.solverStatus, QStringLiteral("pid"));
    QVERIFY(rig.all(FlightState::InFormation));
}

void TestSwarmEngine::invalidSettingsAreRefused()
{
    sim::SimulatedWorld world(sim::droneGrid({2, 2, 0.5, 4}), sim::SimulationSettings{});
    engine::EngineSettings s;
    s.drones = {{QStringLiteral("a"), 1, {}, vehicle::kDefaultFirmwareVersion}, {QStringLiteral("b"), 1, {}, vehicle::kDefaultFirmwareVersion}};
    auto dup = engine::SwarmEngine::create(s, world.radio(), world.mocap());
    QVERIFY(!dup);
    QCOMPARE(dup.error().where, QStringLiteral("engine.drones[1].rigidBodyId"));
    s.drones[1].rigidBodyId = 2;
    s.controlPeriod = 0.5;
    auto slow = engine::SwarmEngine::create(s, world.radio(), world.mocap());
    QVERIFY(!slow);
    QCOMPARE(slow.error().where, QStringLiteral("engine.controlPeriod"));
    s.controlPeriod = 0.01;
    s.drones.pop_back();
    auto mismatch = engine::SwarmEngine::create(s, world.radio(), world.mocap());
    QVERIFY(!mismatch);
    QVERIFY(mismatch.error().what.contains(QStringLiteral("serves 2 drones")));
}

// The landing watchdog on a real landing from 1 m (2.5 s at 0.4 m/s, then touchdown): with the
// default 5 s margin it stays quiet; with none the same landing is overdue and reported once.
void TestSwarmEngine::overdueLandingIsReported()
{
    for (const double margin : {5.0, 0.0}) {
        Rig rig(sim::droneGrid({4, 4, 0.5, 4}), [margin](engine::EngineSettings &s) { s.landingMargin = margin; });
        rig.engine->commands().push(engine::ConnectCommand{});
        QVERIFY(rig.reach(FlightState::Ready, 2.0));
        rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
        QVERIFY(rig.reach(FlightState::Hovering, 6.0));
        rig.engine->commands().push(engine::LandCommand{});
        QVERIFY(rig.reach(FlightState::Landed, 12.0));
        QCOMPARE(rig.log.count(QStringLiteral("safety.landing_overdue")), margin > 0.0 ? 0 : 4);
        if (margin == 0.0)
            QVERIFY2(rig.log.last(QStringLiteral("safety.landing_overdue"))->message.contains(QStringLiteral("expected on the floor within 2.")),
                qPrintable(rig.log.last(QStringLiteral("safety.landing_overdue"))->message));
    }
}

QTEST_GUILESS_MAIN(TestSwarmEngine)
#include "tst_swarmengine.moc"

// The drones' firmware supervisor seen from the engine, judged on the simulated Crazyflies'
// motor commands, true positions and true supervisor state: an emergency stop locks them until a
// restart over the radio; the operator's Stop does not lock; a Brushless-type drone spins no
// motor until armed, and one lying tipped over cannot be armed; a locked drone stays on the
// ground while the others fly; a drone the firmware locks in flight leaves the formation; a dead
// motor at take-off is stopped by the take-off watchdog; drones on an overloaded dongle stay on
// the ground while the others fly.

#include "EngineRig.h"

#include "vehicle/VehicleParameters.h"

#include <QTest>

using namespace swarm;
using engine::FlightState;
using swarm::testing::Rig;

namespace {

/// When the engine first sent a given kind of packet to each drone, and the largest motor command
/// of any simulated drone so far.
class WireWatch : public engine::EngineObserver
{
public:
    WireWatch(sim::SimulatedWorld &world, std::size_t drones) : m_world(world), firstStop(drones, -1.0), firstArm(drones, -1.0) {}

    void tickCompleted(const engine::TickTiming &, std::span<const engine::DroneSample>) override
    {
        for (std::size_t i = 0; i < m_world.droneCount(); ++i) {
            for (std::uint16_t m : m_world.drone(i).firmware().motorCommands()) {
                motorMax = std::max<int>(motorMax, m);
                if (firstArm[i] < 0.0)
                    motorMaxBeforeArming = std::max<int>(motorMaxBeforeArming, m);
            }
        }
    }
    void eventRaised(const engine::EngineEvent &) override {}
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double t, int drone, bool up, const crtp::Packet &packet) override
    {
        if (!up)
            return;
        const Result<crtp::UplinkMessage> m = crtp::decodeUplink(packet);
        if (!m)
            return;
        const auto i = static_cast<std::size_t>(drone);
        const bool stop = std::holds_alternative<crtp::EmergencyStop>(m.value()) || std::holds_alternative<crtp::StopSetpoint>(m.value());
        if (stop && firstStop[i] < 0.0)
            firstStop[i] = t;
        if (std::holds_alternative<crtp::ArmingRequest>(m.value()) && firstArm[i] < 0.0)
            firstArm[i] = t;
    }

    sim::SimulatedWorld &m_world;
    std::vector<double> firstStop, firstArm;
    int motorMax = 0;
    int motorMaxBeforeArming = 0;
};

bool allMotorsOff(const sim::SimulatedWorld &world)
{
    for (std::size_t i = 0; i < world.droneCount(); ++i) {
        for (std::uint16_t m : world.drone(i).firmware().motorCommands()) {
            if (m != 0)
                return false;
        }
    }
    return true;
}

double lowest(const sim::SimulatedWorld &world)
{
    double z = 100.0;
    for (std::size_t i = 0; i < world.droneCount(); ++i)
        z = std::min(z, world.drone(i).state().body.position.z());
    return z;
}

double highest(const sim::SimulatedWorld &world)
{
    double z = -100.0;
    for (std::size_t i = 0; i < world.droneCount(); ++i)
        z = std::max(z, world.drone(i).state().body.position.z());
    return z;
}

/// Connects and takes off every drone; true once all hover.
bool upAndHovering(Rig &rig)
{
    rig.engine->commands().push(engine::ConnectCommand{});
    if (!rig.reach(FlightState::Ready, 5.0))
        return false;
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    return rig.reach(FlightState::Hovering, 8.0);
}

/// The motors are off within 20 ms of the first stop packet, on every drone.
void motorsOffWithin20ms(Rig &rig, const WireWatch &wire)
{
    QVERIFY(rig.runUntil([&] { return *std::min_element(wire.firstStop.begin(), wire.firstStop.end()) >= 0.0; }, 0.1));
    const double sentLast = *std::max_element(wire.firstStop.begin(), wire.firstStop.end());
    rig.runUntil([] { return false; }, sentLast + 0.02 - rig.runner->time());
    QVERIFY2(allMotorsOff(rig.world), "a motor still runs 20 ms after the stop packet");
}

/// Two Crazyflie 2.1 Brushless (their firmware needs an explicit arm); empty if the preset is missing.
std::vector<sim::DroneSetup> brushlessPair()
{
    const auto brushless = vehicle::VehicleParameters::fromJsonFile(
        qEnvironmentVariable("SWARM_RESOURCE_DIR") + QStringLiteral("/vehicles/crazyflie-2.1-brushless.json"));
    if (!brushless)
        return {};
    std::vector<sim::DroneSetup> setups = sim::droneGrid({2, 2, 0.5, 2});
    for (sim::DroneSetup &s : setups)
        s.vehicle = brushless.value();
    return setups;
}

} // namespace

class TestFirmwareSupervisor : public QObject
{
    Q_OBJECT

private slots:
    void emergencyStopLocksUntilRestart();
    void lockedDroneStaysDownOthersFly();
    void restartAndDisconnectWaitForTheGround();
    void stopDoesNotLock();
    void brushlessSpinsOnlyWhenArmed();
    void tippedOverCannotArm();
    void failedMotorAtTakeOffIsStopped();
    void lockedInFlightLeavesTheFormation();
    void overloadedDongleStaysOnTheGround();
};

void TestFirmwareSupervisor::emergencyStopLocksUntilRestart()
{
    Rig rig;
    WireWatch wire(rig.world, rig.setups.size());
    rig.engine->addObserver(&wire);
    QVERIFY(upAndHovering(rig));

    rig.engine->commands().push(engine::EmergencyStopCommand{});
    motorsOffWithin20ms(rig, wire);
    rig.runUntil([] { return false; }, 2.0);
    QVERIFY(lowest(rig.world) >= 0.0 && highest(rig.world) < 0.02);
    for (std::size_t i = 0; i < rig.setups.size(); ++i) {
        QVERIFY(rig.world.drone(i).firmware().supervisor().locked()); // the firmware's truth ...
        QCOMPARE(rig.engine->supervisor(i).summaryText(), QStringLiteral("locked: restart the drone")); // ... as the table shows it
    }

    // Connect alone does not unlock it: the take-off is refused with the reason, nothing spins.
    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 5.0));
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    rig.runUntil([] { return false; }, 2.0);
    QVERIFY(highest(rig.world) < 0.02);
    QVERIFY(allMotorsOff(rig.world));
    const engine::EngineEvent *refused = rig.log.last(QStringLiteral("command.refused"));
    QVERIFY(refused);
    QVERIFY2(refused->message.contains(QStringLiteral("supervisor: locked: restart the drone")), qPrintable(refused->message));

    // A restart over the radio reboots the firmware; the engine connects it again and it flies.
    rig.engine->commands().push(engine::RestartCommand{});
    QVERIFY(rig.runUntil([&] { return rig.all(FlightState::Ready); }, 8.0));
    for (std::size_t i = 0; i < rig.setups.size(); ++i) {
        QCOMPARE(rig.world.drone(i).boots(), 2);
        QVERIFY(!rig.world.drone(i).firmware().supervisor().locked());
    }
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    QVERIFY(rig.reach(FlightState::Hovering, 8.0));
    QVERIFY2(lowest(rig.world) > 0.9, qPrintable(QString::number(lowest(rig.world))));
}

void TestFirmwareSupervisor::lockedDroneStaysDownOthersFly()
{
    Rig rig;
    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 5.0));
    // An emergency stop of drone 2 on the ground locks its firmware; connected again, it is Ready
    // but its pre-flight fails while the other three take off.
    rig.engine->commands().push(engine::EmergencyStopCommand{{2}});
    rig.runUntil([] { return false; }, 0.5);
    QVERIFY(rig.world.drone(2).firmware().supervisor().locked());
    rig.engine->commands().push(engine::ConnectCommand{{2}});
    QVERIFY(rig.reach(FlightState::Ready, 5.0));
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    rig.runUntil([] { return false; }, 4.0);
    const engine::EngineEvent *refused = rig.log.last(QStringLiteral("command.refused"));
    QVERIFY(refused);
    QCOMPARE(refused->drone, 2);
    QVERIFY2(refused->message.contains(QStringLiteral("supervisor: locked: restart the drone")), qPrintable(refused->message));
    QVERIFY(rig.world.drone(2).state().body.position.z() < 0.02);
    for (std::uint16_t m : rig.world.drone(2).firmware().motorCommands())
        QCOMPARE(m, std::uint16_t{0});
    for (std::size_t i : {0u, 1u, 3u})
        QVERIFY2(rig.world.drone(i).state().body.position.z() > 0.9, qPrintable(QString::number(i)));
}

void TestFirmwareSupervisor::restartAndDisconnectWaitForTheGround()
{
    Rig rig;
    QVERIFY(upAndHovering(rig));
    // A reboot or a closed link in flight would drop the swarm: both are refused for every drone
    // in the air, with the reason, and the drones fly on, firmware not rebooted.
    rig.engine->commands().push(engine::RestartCommand{});
    rig.engine->commands().push(engine::DisconnectCommand{});
    rig.runUntil([] { return false; }, 2.0);
    int refusals = 0;
    for (const engine::EngineEvent &e : rig.log.events) {
        if (e.kind == QStringLiteral("command.refused") && e.message.contains(QStringLiteral("land or stop it first")))
            ++refusals;
    }
    QCOMPARE(refusals, 2 * static_cast<int>(rig.setups.size()));
    for (std::size_t i = 0; i < rig.setups.size(); ++i) {
        QCOMPARE(rig.world.drone(i).boots(), 1);
        QVERIFY2(rig.world.drone(i).state().body.position.z() > 0.9, qPrintable(QString::number(i)));
    }
    QVERIFY(!allMotorsOff(rig.world));
}

void TestFirmwareSupervisor::stopDoesNotLock()
{
    Rig rig;
    WireWatch wire(rig.world, rig.setups.size());
    rig.engine->addObserver(&wire);
    QVERIFY(upAndHovering(rig));

    rig.engine->commands().push(engine::StopCommand{});
    motorsOffWithin20ms(rig, wire);
    rig.runUntil([] { return false; }, 2.0);
    QVERIFY(highest(rig.world) < 0.02);
    for (std::size_t i = 0; i < rig.setups.size(); ++i)
        QVERIFY(!rig.world.drone(i).firmware().supervisor().locked());

    // Flown again without a restart.
    QVERIFY(upAndHovering(rig));
    QVERIFY(lowest(rig.world) > 0.9);
    for (std::size_t i = 0; i < rig.setups.size(); ++i)
        QCOMPARE(rig.world.drone(i).boots(), 1);
}

void TestFirmwareSupervisor::brushlessSpinsOnlyWhenArmed()
{
    const std::vector<sim::DroneSetup> setups = brushlessPair();
    QVERIFY(!setups.empty());
    Rig rig(setups);
    WireWatch wire(rig.world, setups.size());
    rig.engine->addObserver(&wire);
    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 5.0));
    const engine::PreflightReport report = rig.engine->preflight(0, rig.runner->time());
    QVERIFY2(report.summary().contains(QStringLiteral("can be armed")), qPrintable(report.summary()));

    // Full-thrust setpoints from another client on the same radio: the firmware is not armed,
    // so no motor turns.
    for (int k = 0; k < 20; ++k) {
        crtp::RpytSetpoint full;
        full.thrust = 50000;
        rig.world.radio().send(0, crtp::encode(crtp::UplinkMessage{full}));
        rig.runUntil([] { return false; }, 0.01);
    }
    QCOMPARE(wire.motorMax, 0);

    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    QVERIFY(rig.reach(FlightState::Hovering, 8.0));
    QVERIFY(wire.firstArm[0] >= 0.0 && wire.firstArm[1] >= 0.0);
    QCOMPARE(wire.motorMaxBeforeArming, 0);
    QVERIFY(rig.world.drone(0).firmware().supervisor().armed());
    QVERIFY(lowest(rig.world) > 0.9);
}

void TestFirmwareSupervisor::tippedOverCannotArm()
{
    const std::vector<sim::DroneSetup> setups = brushlessPair();
    QVERIFY(!setups.empty());
    Rig rig(setups);
    WireWatch wire(rig.world, setups.size());
    rig.engine->addObserver(&wire);
    sim::Fault tip;
    tip.kind = sim::Fault::Kind::TipOver;
    tip.target = 1;
    tip.start = 0.0;
    tip.end = 1000.0;
    QVERIFY(rig.world.schedule(tip));
    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 5.0));
    rig.runUntil([] { return false; }, 1.5); // the firmware's tumble check takes 1 s on its side

    // The arm is refused with the supervisor's reason; the upright drone arms.
    rig.engine->commands().push(engine::ArmCommand{{0, 1}, true});
    rig.runUntil([] { return false; }, 0.5);
    const engine::EngineEvent *refused = rig.log.last(QStringLiteral("command.refused"));
    QVERIFY(refused);
    QCOMPARE(refused->drone, 1);
    QVERIFY2(refused->message.contains(QStringLiteral("cannot arm now: tumbled")), qPrintable(refused->message));
    QVERIFY(!rig.world.drone(1).firmware().supervisor().armed());
    QVERIFY(rig.world.drone(0).firmware().supervisor().armed());
    QVERIFY(rig.log.last(QStringLiteral("supervisor.armed")));

    // A take-off lifts the upright one only.
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    rig.runUntil([] { return false; }, 4.0);
    QVERIFY(rig.world.drone(0).state().body.position.z() > 0.9);
    QVERIFY(rig.world.drone(1).state().body.position.z() < 0.02);
    for (std::uint16_t m : rig.world.drone(1).firmware().motorCommands())
        QCOMPARE(m, std::uint16_t{0});
    QVERIFY2(rig.log.last(QStringLiteral("command.refused"))->message.contains(QStringLiteral("supervisor: tumbled")),
        qPrintable(rig.log.last(QStringLiteral("command.refused"))->message));
}

void TestFirmwareSupervisor::failedMotorAtTakeOffIsStopped()
{
    Rig rig;
    sim::Fault motor;
    motor.kind = sim::Fault::Kind::MotorFailure;
    motor.target = 2;
    motor.motor = 0;
    motor.value = 0.0;
    QVERIFY(rig.world.schedule(motor));
    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 5.0));
    const double commanded = rig.runner->time();
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});

    // Its motors are stopped by the take-off watchdog (or, if it flips first, by the failure
    // detector) within 2.5 s of the command; the event says which.
    double stoppedAt = -1.0;
    rig.runUntil([&] {
        bool off = true;
        for (std::uint16_t m : rig.world.drone(2).firmware().motorCommands())
            off = off && m == 0;
        if (off && rig.engine->state(2) != FlightState::TakingOff && stoppedAt < 0.0)
            stoppedAt = rig.runner->time();
        return stoppedAt >= 0.0;
    }, 3.0);
    QVERIFY2(stoppedAt >= 0.0 && stoppedAt - commanded <= 2.5, qPrintable(QString::number(stoppedAt - commanded)));
    const engine::EngineEvent *watchdog = rig.log.last(QStringLiteral("safety.take_off_failed"));
    const engine::EngineEvent *failure = rig.log.last(QStringLiteral("safety.drone_failure"));
    QVERIFY(watchdog || failure);
    QCOMPARE((watchdog ? watchdog : failure)->drone, 2);
    rig.runUntil([] { return false; }, 2.0);
    QVERIFY(rig.world.drone(2).state().body.position.z() < 0.05);
    for (std::size_t i : {0u, 1u, 3u})
        QVERIFY2(rig.world.drone(i).state().body.position.z() > 0.9, qPrintable(QString::number(i)));
}

void TestFirmwareSupervisor::lockedInFlightLeavesTheFormation()
{
    Rig rig;
    QVERIFY(upAndHovering(rig));
    rig.engine->commands().push(engine::GoToFormationCommand{});
    QVERIFY(rig.reach(FlightState::InFormation, 1.0));
    rig.runUntil([] { return false; }, 3.0);

    // Another client on the same radio (cfclient, a second station) stops drone 1: its firmware
    // locks. The engine hears it in supervisor.info and takes the drone out of the formation.
    rig.world.radio().send(1, crtp::encode(crtp::UplinkMessage{crtp::EmergencyStop{}}));
    QVERIFY(rig.runUntil([&] { return rig.log.last(QStringLiteral("supervisor.locked")) != nullptr; }, 1.0));
    const engine::EngineEvent *locked = rig.log.last(QStringLiteral("supervisor.locked"));
    QCOMPARE(locked->drone, 1);
    QVERIFY2(locked->message.contains(QStringLiteral("bit 6")), qPrintable(locked->message));
    rig.runUntil([] { return false; }, 3.0);
    QVERIFY(rig.log.last(QStringLiteral("formation.reassigned")));
    QVERIFY(rig.world.drone(1).state().body.position.z() < 0.02);
    for (std::size_t i : {0u, 2u, 3u})
        QVERIFY2(rig.world.drone(i).state().body.position.z() > 0.8, qPrintable(QString::number(i)));
}

void TestFirmwareSupervisor::overloadedDongleStaysOnTheGround()
{
    // Nine drones share dongle 0 (9 x 1 ms of the 10 ms period, over the 80 % budget); four
    // share dongle 1.
    Rig rig(sim::droneGrid({13, 5, 0.5, 9}));
    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 8.0));
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    rig.runUntil([] { return false; }, 5.0);
    int refused = 0;
    for (const engine::EngineEvent &e : rig.log.events)
        refused += e.kind == QLatin1String("command.refused") && e.message.contains(QStringLiteral("radio budget: 9 drones on dongle 0")) ? 1 : 0;
    QCOMPARE(refused, 9);
    for (std::size_t i = 0; i < 13; ++i) {
        const double z = rig.world.drone(i).state().body.position.z();
        if (i < 9)
            QVERIFY2(z < 0.02, qPrintable(QString::number(i)));
        else
            QVERIFY2(z > 0.9, qPrintable(QString::number(i)));
    }
}

QTEST_GUILESS_MAIN(TestFirmwareSupervisor)
#include "tst_firmwaresupervisor.moc"

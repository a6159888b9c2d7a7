// The firmware supervisor model (Supervisor inside OnboardFirmware), judged on what the simulated
// firmware commands its motors. Facts: crazyflie-firmware src/modules/src/supervisor.c and
// supervisor_state_machine.c per tag (FirmwareTraits).
#include "vehicle/OnboardFirmware.h"

#include <QtTest>

using namespace swarm::vehicle;

namespace {

constexpr double kStep = OnboardFirmware::kPeriod;

/// One firmware on a bench: level, still, a full battery; steps at 500 Hz from t = 0.
struct Bench
{
    explicit Bench(FirmwareVersion version, bool armingRequired = false, double idleThrust = 0.0)
        : parameters(makeParameters(armingRequired, idleThrust)), firmware(parameters, makeConfig(version))
    {
    }

    static VehicleParameters makeParameters(bool armingRequired, double idleThrust)
    {
        VehicleParameters p;
        p.armingRequired = armingRequired;
        p.idleThrust = idleThrust;
        return p;
    }
    static FirmwareConfig makeConfig(FirmwareVersion version)
    {
        FirmwareConfig c;
        c.version = version;
        return c;
    }

    /// Steps until t1 (exclusive); `thrust` >= 0 sends an RPYT setpoint before every step.
    void runUntil(double t1, int thrust = -1)
    {
        while (t < t1 - 1e-9) {
            if (thrust >= 0)
                firmware.commander().submitRpyt({0, 0, 0, static_cast<std::uint16_t>(thrust)}, t);
            firmware.step(estimate, 4.0, t);
            t += kStep;
        }
    }
    bool spinning() const
    {
        for (std::uint16_t m : firmware.motorCommands())
            if (m == 0)
                return false;
        return true;
    }
    bool stopped() const { return firmware.motorCommands() == MotorCommands{0, 0, 0, 0}; }
    std::uint16_t info() const { return firmware.supervisorInfo(); }

    VehicleParameters parameters;
    OnboardFirmware firmware;
    AttitudeEstimate estimate;
    double t = 0.0;
};

namespace bit = supervisor_info;

} // namespace

class TestSupervisor : public QObject
{
    Q_OBJECT

private slots:
    // AUTO_ARMING: NotInitialized -> PreFlChecksNotPassed -> PreFlChecksPassed (armed) ->
    // ReadyToFly, one 25 Hz tick each; the motors may run from the step after.
    void autoArmsAfterBoot()
    {
        Bench bench(FirmwareVersion::Fw2026_04);
        bench.firmware.commander().submitRpyt({0, 0, 0, 0}, 0.0);
        bench.runUntil(0.110, 40000);
        QVERIFY(bench.stopped());
        QCOMPARE(bench.firmware.supervisor().state(), SupervisorState::PreFlChecksPassed);
        QCOMPARE(bench.info() & (bit::kArmed | bit::kAutoArm), bit::kArmed | bit::kAutoArm);
        bench.runUntil(0.130, 40000);
        QCOMPARE(bench.firmware.supervisor().state(), SupervisorState::ReadyToFly);
        QVERIFY(bench.spinning());
        bench.runUntil(0.300, 40000);
        QCOMPARE(bench.firmware.supervisor().state(), SupervisorState::Flying);
        QVERIFY(bench.info() & bit::kFlying);
    }

    // CONFIG_MOTORS_REQUIRE_ARMING (the Crazyflie 2.1 Brushless): no motor turns under thrust
    // setpoints until an arming request; then the armed motors idle at the idle thrust and fly.
    void armingRequiredHoldsTheMotors()
    {
        Bench bench(FirmwareVersion::Fw2026_04, true, 7000);
        bench.firmware.commander().submitRpyt({0, 0, 0, 0}, 0.0);
        bench.runUntil(2.0, 40000);
        QVERIFY(bench.stopped());
        QCOMPARE(bench.info() & (bit::kCanBeArmed | bit::kArmed | bit::kAutoArm | bit::kCanFly), bit::kCanBeArmed);
        QVERIFY(bench.firmware.requestArming(true));
        bench.runUntil(2.1, 0);
        QCOMPARE(bench.firmware.motorCommands(), (MotorCommands{7000, 7000, 7000, 7000})); // idle
        QCOMPARE(bench.info() & (bit::kArmed | bit::kCanFly), bit::kArmed | bit::kCanFly);
        bench.runUntil(2.3, 40000);
        QVERIFY(bench.spinning());
        QVERIFY(bench.firmware.motorCommands()[0] > 30000);
        // Disarming in flight resets the supervisor: motors stopped, thrust ignored.
        QVERIFY(bench.firmware.requestArming(false));
        bench.runUntil(2.4, 40000);
        QVERIFY(bench.stopped());
    }

    void armingRefusedUnlessChecksPassed_data()
    {
        QTest::addColumn<QString>("situation");
        QTest::newRow("locked") << QStringLiteral("locked");
        QTest::newRow("tumbled") << QStringLiteral("tumbled");
        QTest::newRow("before boot") << QStringLiteral("boot");
    }

    void armingRefusedUnlessChecksPassed()
    {
        QFETCH(QString, situation);
        Bench bench(FirmwareVersion::Fw2026_04, true, 0);
        if (situation == QLatin1String("locked"))
            bench.firmware.requestEmergencyStop();
        if (situation == QLatin1String("tumbled"))
            bench.estimate.accZ = -1.0; // upside down at rest
        if (situation != QLatin1String("boot"))
            bench.runUntil(1.0, 0);
        QVERIFY(!bench.firmware.requestArming(true));
        bench.runUntil(bench.t + 0.5, 40000);
        QVERIFY(!bench.firmware.supervisor().armed());
        QVERIFY(bench.stopped());
    }

    // The supervisor sees a setpoint's age only on its ticks (every 40 ms from boot): the
    // level-out and the lock land on the first tick after 500 ms and 2 s, wherever the last
    // setpoint fell between ticks.
    void timeoutsLandOnTheNextTick_data()
    {
        QTest::addColumn<double>("lastSetpoint");
        QTest::addColumn<double>("levelOutTick");
        QTest::addColumn<double>("lockTick");
        // Ticks at steps 20, 40, ...: t = 0.038 + 0.04 k. A last setpoint at 1.000 s is older than
        // 0.5 s first at the tick 1.518, older than 2 s at 3.038.
        QTest::newRow("1.000") << 1.000 << 1.518 << 3.038;
        QTest::newRow("1.016") << 1.016 << 1.518 << 3.038;
        QTest::newRow("1.030") << 1.030 << 1.558 << 3.038;
        QTest::newRow("1.040") << 1.040 << 1.558 << 3.078;
    }

    void timeoutsLandOnTheNextTick()
    {
        QFETCH(double, lastSetpoint);
        QFETCH(double, levelOutTick);
        QFETCH(double, lockTick);
        Bench bench(FirmwareVersion::Fw2026_04);
        bench.firmware.commander().submitRpyt({0, 0, 0, 0}, 0.0);
        bench.runUntil(lastSetpoint, 40000);
        bench.firmware.commander().submitRpyt({8.0, 0, 0, 40000}, lastSetpoint); // banked
        bench.runUntil(levelOutTick - 0.001);
        QCOMPARE(bench.firmware.lastSetpoint().rollDeg, 8.0);
        bench.runUntil(levelOutTick + 0.001);
        QCOMPARE(bench.firmware.supervisor().state(), SupervisorState::WarningLevelOut);
        QCOMPARE(bench.firmware.lastSetpoint().rollDeg, 0.0);
        QCOMPARE(bench.firmware.lastSetpoint().thrust, 40000.0); // thrust kept
        bench.runUntil(lockTick - 0.001);
        QVERIFY(bench.spinning());
        bench.runUntil(lockTick + 0.001);
        QVERIFY(bench.stopped());
        bench.runUntil(lockTick + 0.05);
        QCOMPARE(bench.firmware.supervisor().state(), SupervisorState::Locked);
        QVERIFY(bench.info() & bit::kLocked);
        // Latched: fresh setpoints (and a new zero-thrust unlock) do not bring the motors back.
        bench.runUntil(lockTick + 0.1, 0);
        bench.runUntil(lockTick + 1.0, 40000);
        QVERIFY(bench.stopped());
    }

    // Streaming zero thrust for longer than the 2 s "is flying" hysteresis lands the supervisor
    // (Flying -> Landed): a silent station then does not lock it (firmware#1297 workaround).
    void landedDoesNotLockOnSilence()
    {
        Bench bench(FirmwareVersion::Fw2026_04);
        bench.firmware.commander().submitRpyt({0, 0, 0, 0}, 0.0);
        bench.runUntil(1.0, 40000);
        bench.runUntil(3.5, 0);
        QCOMPARE(bench.firmware.supervisor().state(), SupervisorState::Landed);
        bench.runUntil(20.0); // silence
        QVERIFY(!bench.firmware.supervisor().locked());
        bench.runUntil(20.5, 40000);
        QVERIFY(bench.spinning()); // auto-armed again after the landing timeout's reset
    }

    // Landed waits LANDING_TIMEOUT_MS (3 s), then resets and disarms: a platform that requires
    // arming needs a new arming request before the next take-off.
    void landingDisarmsWhenArmingIsRequired()
    {
        Bench bench(FirmwareVersion::Fw2026_04, true, 7000);
        bench.firmware.commander().submitRpyt({0, 0, 0, 0}, 0.0);
        bench.runUntil(0.5, 0);
        QVERIFY(bench.firmware.requestArming(true));
        bench.runUntil(1.5, 40000);
        QCOMPARE(bench.firmware.supervisor().state(), SupervisorState::Flying);
        bench.runUntil(3.8, 0); // idle thrust only: not flying after 2 s
        QCOMPARE(bench.firmware.supervisor().state(), SupervisorState::Landed);
        QVERIFY(bench.spinning()); // idling
        bench.runUntil(7.0, 0);
        QVERIFY(!bench.firmware.supervisor().armed());
        bench.runUntil(8.0, 40000);
        QVERIFY(bench.stopped());
        QVERIFY(bench.firmware.requestArming(true));
        bench.runUntil(8.5, 40000);
        QVERIFY(bench.spinning());
    }

    // Upside down for more than 100 ms while flying: Crashed (2024.10+) or, in 2023.06, the free
    // fall exception and Locked. The motors stop either way.
    void tumbleStopsTheMotors_data()
    {
        QTest::addColumn<int>("version");
        QTest::addColumn<int>("state");
        QTest::addColumn<int>("bits");
        QTest::newRow("2026.04 crashed") << int(FirmwareVersion::Fw2026_04) << int(SupervisorState::Crashed)
                                         << int(bit::kTumbled | bit::kCrashed);
        // 2023.06 had no locked and no crashed bit: only "tumbled" shows.
        QTest::newRow("2023.06 locked") << int(FirmwareVersion::Fw2023_06) << int(SupervisorState::Locked)
                                        << int(bit::kTumbled);
    }

    void tumbleStopsTheMotors()
    {
        QFETCH(int, version);
        QFETCH(int, state);
        QFETCH(int, bits);
        Bench bench(static_cast<FirmwareVersion>(version));
        bench.firmware.commander().submitRpyt({0, 0, 0, 0}, 0.0);
        bench.runUntil(1.0, 40000);
        QVERIFY(bench.spinning());
        bench.estimate.accZ = -1.0; // upside down with the motors pushing it down
        bench.runUntil(1.5, 40000);
        QVERIFY(bench.stopped());
        QCOMPARE(int(bench.firmware.supervisor().state()), state);
        QCOMPARE(int(bench.info() & (bit::kTumbled | bit::kLocked | bit::kCrashed)), bits);
    }

    // Tilted between 60 deg and upside down: a tumble only after 1 s; free fall restarts the clock.
    void tiltNeedsOneSecond()
    {
        Bench bench(FirmwareVersion::Fw2026_04);
        bench.firmware.commander().submitRpyt({0, 0, 0, 0}, 0.0);
        bench.runUntil(1.0, 40000);
        bench.estimate.accZ = 0.3;
        bench.runUntil(1.9, 40000);
        QVERIFY(bench.spinning());
        bench.estimate = AttitudeEstimate{};
        bench.estimate.accZ = 0.0; // free fall
        bench.runUntil(2.0, 40000);
        bench.estimate.accZ = 0.3;
        bench.runUntil(2.9, 40000);
        QVERIFY(bench.spinning());
        bench.runUntil(3.2, 40000);
        QVERIFY(bench.stopped());
        QCOMPARE(bench.firmware.supervisor().state(), SupervisorState::Crashed);
    }

    // Bits a release did not have stay 0: the pre-supervisor model reports only can fly, flying,
    // tumbled; 2023.06 no locked bit; 2025.09+ the high-level "trajectory finished" bit.
    void infoBitsPerVersion_data()
    {
        QTest::addColumn<int>("version");
        QTest::addColumn<int>("ready");
        QTest::newRow("2017") << int(FirmwareVersion::Fw2017) << int(bit::kCanFly);
        QTest::newRow("2021.06") << int(FirmwareVersion::Fw2021_06) << int(bit::kCanFly);
        QTest::newRow("2023.06") << int(FirmwareVersion::Fw2023_06)
                                 << int(bit::kArmed | bit::kAutoArm | bit::kCanFly);
        QTest::newRow("2026.04") << int(FirmwareVersion::Fw2026_04)
                                 << int(bit::kArmed | bit::kAutoArm | bit::kCanFly | bit::kHighLevelFinished);
    }

    void infoBitsPerVersion()
    {
        QFETCH(int, version);
        QFETCH(int, ready);
        Bench bench(static_cast<FirmwareVersion>(version));
        bench.runUntil(0.5);
        QCOMPARE(int(bench.info()), ready);
    }

    // Before 2023.06 an emergency stop cut the motors on the very next step, not on a tick.
    void preSupervisorStopIsImmediate()
    {
        Bench bench(FirmwareVersion::Fw2021_06);
        bench.firmware.commander().submitRpyt({0, 0, 0, 0}, 0.0);
        bench.runUntil(0.5, 40000);
        QVERIFY(bench.spinning());
        bench.firmware.requestEmergencyStop();
        bench.runUntil(0.503, 40000);
        QVERIFY(bench.stopped());
        QVERIFY(!bench.firmware.requestArming(true)); // nothing to arm before 2023.06
    }
};

QTEST_GUILESS_MAIN(TestSupervisor)
#include "tst_supervisor.moc"

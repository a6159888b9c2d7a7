#include "vehicle/Commander.h"
#include "vehicle/Pid.h"

#include <QtTest>

using namespace swarm::vehicle;

class TestCommander : public QObject
{
    Q_OBJECT

private slots:
    void thrustLockedUntilZeroThrustPacket()
    {
        Commander commander(FirmwareVersion::Fw2026_04);
        commander.submitRpyt({0, 0, 0, 40000}, 0.00);
        QCOMPARE(commander.setpointAt(0.01).thrust, 0.0);
        QVERIFY(commander.thrustLocked());
        commander.submitRpyt({0, 0, 0, 0}, 0.02);
        QVERIFY(!commander.thrustLocked());
        commander.submitRpyt({0, 0, 0, 40000}, 0.03);
        QCOMPARE(commander.setpointAt(0.04).thrust, 40000.0);
    }

    void thrustLimitsAndSigns()
    {
        Commander commander(FirmwareVersion::Fw2026_04);
        commander.submitRpyt({0, 0, 0, 0}, 0.0);
        commander.submitRpyt({5.0, -3.0, 30.0, 999}, 0.01);
        QCOMPARE(commander.setpointAt(0.01).thrust, 0.0); // below MIN_THRUST 1000
        commander.submitRpyt({5.0, -3.0, 30.0, 65000}, 0.02);
        const AttitudeSetpoint sp = commander.setpointAt(0.02);
        QCOMPARE(sp.thrust, 60000.0); // MAX_THRUST
        QCOMPARE(sp.rollDeg, 5.0);
        QCOMPARE(sp.pitchDeg, -3.0);         // passed through into the legacy frame
        QCOMPARE(sp.yawRateDegPerS, -30.0); // "legacy rate input is inverted"
    }

    void supervisorFirmwarePassesTheSetpointOn()
    {
        // From 2023.06 the commander no longer ages setpoints: the supervisor does (tst_supervisor).
        Commander commander(FirmwareVersion::Fw2026_04);
        commander.submitRpyt({0, 0, 0, 0}, 0.0);
        commander.submitRpyt({8.0, 2.0, 10.0, 40000}, 1.0);
        QCOMPARE(commander.setpointAt(10.0).rollDeg, 8.0);
        QCOMPARE(commander.setpointAt(10.0).thrust, 40000.0);
        QCOMPARE(commander.lastSetpointTime(), 1.0);
    }

    void oldFirmwareRearmsLockAndDoesNotLatch()
    {
        Commander commander(FirmwareVersion::Fw2021_06);
        commander.submitRpyt({0, 0, 0, 0}, 0.0);
        commander.submitRpyt({0, 0, 0, 40000}, 0.01);
        QCOMPARE(commander.setpointAt(0.4).thrust, 40000.0);
        QCOMPARE(commander.setpointAt(0.6).thrust, 40000.0); // level out keeps thrust
        QVERIFY(commander.thrustLocked());                   // priority DISABLE re-arms the lock
        QCOMPARE(commander.setpointAt(2.1).thrust, 0.0);     // motors cut at 2 s, not latched
        commander.submitRpyt({0, 0, 0, 40000}, 2.2);
        QCOMPARE(commander.setpointAt(2.2).thrust, 0.0); // locked until a zero-thrust packet
        commander.submitRpyt({0, 0, 0, 0}, 2.3);
        commander.submitRpyt({0, 0, 0, 40000}, 2.31);
        QCOMPARE(commander.setpointAt(2.31).thrust, 40000.0);
    }

    void pidDerivativeOnMeasurementAndIntegralLimit()
    {
        Pid pid(PidGains{2.0, 10.0, 0.5, 0.1});
        pid.update(0.0, 0.0, 0.01);
        // A setpoint step (error jumps, measurement still) gives no derivative kick.
        QCOMPARE(pid.update(1.0, 0.0, 0.01), 2.0 * 1.0 + 10.0 * 0.01);
        for (int i = 0; i < 100; ++i)
            pid.update(1.0, 0.0, 0.01);
        QCOMPARE(pid.integral(), 0.1); // clamped to the integral limit before ki
        // The measurement moving up by 0.02 in 0.01 s gives -kd * 2.
        QVERIFY(std::abs(pid.update(0.0, 0.02, 0.01) - (10.0 * 0.1 - 0.5 * 2.0)) < 1e-12);
        Pid yaw(PidGains{0, 0, 1.0, 360}, true);
        yaw.update(0.0, 179.0, 0.01);
        QVERIFY(std::abs(yaw.update(0.0, -179.0, 0.01) - (-200.0)) < 1e-9); // wrapped: +2 deg
    }
};

QTEST_GUILESS_MAIN(TestCommander)
#include "tst_commander.moc"

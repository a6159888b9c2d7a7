#include "vehicle/Mixer.h"

#include <QtTest>

using namespace swarm::vehicle;

using Motors = std::array<std::int32_t, 4>;
Q_DECLARE_METATYPE(Motors)

class TestMixer : public QObject
{
    Q_OBJECT

private slots:
    void legacyTables_data()
    {
        QTest::addColumn<int>("configuration");
        QTest::addColumn<int>("roll");
        QTest::addColumn<int>("pitch");
        QTest::addColumn<int>("yaw");
        QTest::addColumn<Motors>("expected");
        // power_distribution_quadrotor.c powerDistributionLegacy (x) and thesis table 3 (+),
        // thrust 30000 and unit-like inputs of 1000 (x halves roll and pitch).
        QTest::newRow("x roll") << 1 << 1000 << 0 << 0 << Motors{29500, 29500, 30500, 30500};
        QTest::newRow("x pitch") << 1 << 0 << 1000 << 0 << Motors{30500, 29500, 29500, 30500};
        QTest::newRow("x yaw") << 1 << 0 << 0 << 1000 << Motors{31000, 29000, 31000, 29000};
        QTest::newRow("x odd roll truncates") << 1 << 1001 << 0 << 0 << Motors{29500, 29500, 30500, 30500};
        QTest::newRow("+ roll") << 0 << 1000 << 0 << 0 << Motors{30000, 29000, 30000, 31000};
        QTest::newRow("+ pitch") << 0 << 0 << 1000 << 0 << Motors{31000, 30000, 29000, 30000};
        QTest::newRow("+ yaw") << 0 << 0 << 0 << 1000 << Motors{31000, 29000, 31000, 29000};
    }

    void legacyTables()
    {
        QFETCH(int, configuration);
        QFETCH(int, roll);
        QFETCH(int, pitch);
        QFETCH(int, yaw);
        QFETCH(Motors, expected);
        ControlOutput control;
        control.roll = static_cast<std::int16_t>(roll);
        control.pitch = static_cast<std::int16_t>(pitch);
        control.yaw = static_cast<std::int16_t>(yaw);
        control.thrust = 30000;
        QCOMPARE(mixLegacy(control, static_cast<MotorConfiguration>(configuration)), expected);
    }

    void capKeepsTorqueShiftsAllMotors()
    {
        const MotorCommands capped = capMotorCommands({66535, 64535, 60000, -500}, true);
        QCOMPARE(capped, (MotorCommands{65535, 63535, 59000, 0}));
        const MotorCommands clamped = capMotorCommands({66535, 64535, 60000, -500}, false);
        QCOMPARE(clamped, (MotorCommands{65535, 64535, 60000, 0}));
    }
};

QTEST_GUILESS_MAIN(TestMixer)
#include "tst_mixer.moc"

#include "vehicle/ThrustMap.h"

#include <QtTest>

using namespace swarm::vehicle;

Q_DECLARE_METATYPE(FirmwareVersion)

class TestThrustMap : public QObject
{
    Q_OBJECT

private slots:
    void hoverCommandMatchesReference_data()
    {
        QTest::addColumn<FirmwareVersion>("version");
        QTest::addColumn<double>("mass");
        QTest::addColumn<double>("expected");
        // Hover commands c = m g / 4 / THRUST_MAX x 65535 (crazyflie-firmware 2026.04
        // platform_defaults_cf2.h, motors.c); 2021.06: c = m g / (60 g) x 65536.
        QTest::newRow("2026.04 27 g") << FirmwareVersion::Fw2026_04 << 0.027 << 36163.0;
        QTest::newRow("2026.04 29 g") << FirmwareVersion::Fw2026_04 << 0.029 << 38842.0;
        QTest::newRow("2026.04 34 g") << FirmwareVersion::Fw2026_04 << 0.034 << 45539.0;
        QTest::newRow("2021.06 27 g") << FirmwareVersion::Fw2021_06 << 0.027 << 29491.0;
        QTest::newRow("2023.06 32 g") << FirmwareVersion::Fw2023_06 << 0.032 << 34952.0;
        QTest::newRow("2021.06 34 g") << FirmwareVersion::Fw2021_06 << 0.034 << 37137.0;
        QTest::newRow("2017 raw 27 g") << FirmwareVersion::Fw2017 << 0.027 << 36344.0;
        QTest::newRow("2017 raw 32 g") << FirmwareVersion::Fw2017 << 0.032 << 40922.0;
    }

    void hoverCommandMatchesReference()
    {
        QFETCH(FirmwareVersion, version);
        QFETCH(double, mass);
        QFETCH(double, expected);
        VehicleParameters p;
        p.mass = mass;
        const ThrustMap map(p, version);
        const double command = map.commandForThrust(mass * 9.81 / 4.0);
        QVERIFY2(std::abs(command - expected) <= 0.003 * expected,
            qPrintable(QStringLiteral("command %1, reference %2").arg(command).arg(expected)));
        // Round trip through the firmware meaning.
        QVERIFY(std::abs(map.thrustForCommand(command) - mass * 9.81 / 4.0) < 1e-9);
    }

    void defaultHoverInsideReferenceRange()
    {
        // Hover commands of 36-45 k for 27-34 g vehicles (firmware thrustBase 36000 in
        // position_controller_pid.c; Förster's fit gives 36.3 k at 27 g, 42.7 k at 34 g).
        const VehicleParameters p;
        const double command = ThrustMap(p, kDefaultFirmwareVersion).commandForThrust(p.mass * 9.81 / 4.0);
        QVERIFY(command >= 36000.0 && command <= 45000.0);
    }

    void foersterMaximum()
    {
        const VehicleParameters p;
        const ThrustMap map(p, FirmwareVersion::Fw2017);
        // 0.1597 N per motor at c = 65535 (Förster's fit evaluated at full command).
        QVERIFY(std::abs(map.thrustForCommand(65535) - 0.1597) < 0.0005);
        // Rotor speed map: 3052 rad/s at full command and the map voltage.
        QVERIFY(std::abs(map.steadyRotorSpeed(1.0, p.mapVoltage) - 3052.0) < 1.0);
    }

    void correctedThesisFormulaMatchesBitcrazeTable_data()
    {
        QTest::addColumn<double>("p");
        QTest::addColumn<double>("totalGrams");
        // Bitcraze 2015 (crazyflie-firmware docs/functional-areas/pwm-to-thrust.md): 93.75 % ->
        // 57.9 g measured, 56.9 g from the corrected formula; 50 % -> 24.4 g measured, 24.5 g from
        // the formula.
        QTest::newRow("93.75%") << 239.0 << 56.9;
        QTest::newRow("50%") << 127.5 << 24.5;
    }

    void correctedThesisFormulaMatchesBitcrazeTable()
    {
        QFETCH(double, p);
        QFETCH(double, totalGrams);
        const double grams = 4.0 * ThrustMap::bitcrazeThrust2015(p) / 9.81 * 1000.0;
        QVERIFY2(std::abs(grams - totalGrams) < 0.1, qPrintable(QString::number(grams)));
    }

    void physicalMapInverts()
    {
        const VehicleParameters p;
        const ThrustMap map(p, kDefaultFirmwareVersion);
        for (double thrust : {0.01, 0.05, 0.0711, 0.12}) {
            const double duty = map.dutyForThrust(thrust, 3.9);
            QVERIFY(std::abs(map.rotorThrust(map.steadyRotorSpeed(duty, 3.9)) - thrust) < 1e-12);
        }
        // A weak battery cannot give full thrust: the duty saturates.
        QCOMPARE(map.dutyForThrust(0.159, 3.0), 1.0);
    }

    void batteryCompensationIsQuantisedAndVoltageAware()
    {
        const VehicleParameters p;
        const ThrustMap map(p, kDefaultFirmwareVersion);
        const double full = map.dutyForCommand(40000, 4.1);
        const double empty = map.dutyForCommand(40000, 3.5);
        QVERIFY(empty > full); // a lower voltage needs more duty for the same thrust
        QCOMPARE(std::round(full * 255.0), full * 255.0); // 8-bit timer
        QCOMPARE(map.dutyForCommand(0, 4.0), 0.0);
        // Raw firmware ignores the battery.
        const ThrustMap raw(p, FirmwareVersion::Fw2017);
        QCOMPARE(raw.dutyForCommand(32768, 4.1), raw.dutyForCommand(32768, 3.5));
    }

    void groundCompensatesRawFirmwareForTheBattery()
    {
        // Raw-duty firmware: the command sent at a supply voltage makes, on the physical motor,
        // the thrust the plain command asks for at the map voltage (judged by the physical map,
        // rotorThrust of steadyRotorSpeed, not by the inverse under test).
        const VehicleParameters p;
        const ThrustMap raw(p, FirmwareVersion::Fw2017);
        for (double volts : {3.5, 3.8, 4.1}) {
            const double command = 36000.0;
            const double asked = raw.thrustForCommand(command);
            const double sent = raw.commandAtSupply(command, volts);
            const double made = raw.rotorThrust(raw.steadyRotorSpeed(sent / 65535.0, volts));
            QVERIFY2(std::abs(made - asked) < 1e-9, qPrintable(QStringLiteral("%1 V: %2 N for %3 N").arg(volts).arg(made).arg(asked)));
        }
        QVERIFY(raw.commandAtSupply(36000.0, 4.1) < 36000.0); // a fuller cell needs less
        QCOMPARE(raw.commandAtSupply(36000.0, std::nan("")), 36000.0); // unknown voltage: as is
        QCOMPARE(raw.commandAtSupply(0.0, 4.1), 0.0);
        // Firmware that compensates on board gets the command unchanged.
        const ThrustMap compensated(p, kDefaultFirmwareVersion);
        QCOMPARE(compensated.commandAtSupply(36000.0, 4.1), 36000.0);
    }

    void firmwareVersionsParse()
    {
        QVERIFY(parseFirmwareVersion(QStringLiteral("2025.09"), QStringLiteral("x")).value() == FirmwareVersion::Fw2025_09);
        const auto bad = parseFirmwareVersion(QStringLiteral("2024.1"), QStringLiteral("mission.json: firmware"));
        QVERIFY(!bad.ok());
        QVERIFY(bad.error().toString().contains(QStringLiteral("mission.json: firmware")));
        QVERIFY(bad.error().toString().contains(QStringLiteral("2026.04")));
    }
};

QTEST_GUILESS_MAIN(TestThrustMap)
#include "tst_thrustmap.moc"

#include "vehicle/Battery.h"
#include "vehicle/VehicleParameters.h"

#include <QtTest>

using namespace swarm::vehicle;
using swarm::Result;

class TestVehicleParameters : public QObject
{
    Q_OBJECT

private slots:
    void shippedParameterSetsLoad_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<double>("mass");
        QTest::addColumn<bool>("armingRequired");
        QTest::addColumn<double>("idleThrust");
        QTest::newRow("crazyflie-2.x") << QStringLiteral("crazyflie-2.x.json") << 0.029 << false << 0.0;
        QTest::newRow("crazyflie-2.0-thesis") << QStringLiteral("crazyflie-2.0-thesis.json") << 0.027 << false << 0.0;
        QTest::newRow("crazyflie-2.1-mocap") << QStringLiteral("crazyflie-2.1-mocap.json") << 0.032 << false << 0.0;
        QTest::newRow("crazyflie-2.1-brushless") << QStringLiteral("crazyflie-2.1-brushless.json") << 0.029 << true << 7000.0;
    }

    void shippedParameterSetsLoad()
    {
        QFETCH(QString, file);
        QFETCH(double, mass);
        QFETCH(bool, armingRequired);
        QFETCH(double, idleThrust);
        const QString path = qEnvironmentVariable("SWARM_RESOURCE_DIR") + QStringLiteral("/vehicles/") + file;
        const Result<VehicleParameters> p = VehicleParameters::fromJsonFile(path);
        QVERIFY2(p.ok(), p.ok() ? "" : qPrintable(p.error().toString()));
        QCOMPARE(p->mass, mass);
        QCOMPARE(p->armingRequired, armingRequired);
        QCOMPARE(p->idleThrust, idleThrust);
        QVERIFY(p->inertia(0, 0) > 1e-5);
    }

    void badFilesNameTheField_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        QTest::newRow("not json") << QByteArray("{mass: 1") << QStringLiteral("at byte");
        QTest::newRow("array") << QByteArray("[1, 2]") << QStringLiteral("expected a JSON object");
        QTest::newRow("mass string") << QByteArray(R"({"mass": "heavy"})") << QStringLiteral("cf.json: mass: expected a number");
        QTest::newRow("mass negative") << QByteArray(R"({"mass": -0.03})") << QStringLiteral("cf.json: mass: expected a finite number > 0");
        QTest::newRow("bad configuration") << QByteArray(R"({"configuration": "h"})") << QStringLiteral("configuration: expected \"x\" or \"+\"");
        QTest::newRow("inertia shape") << QByteArray(R"({"inertia": [1, 2]})") << QStringLiteral("inertia: expected a 3x3 array");
        QTest::newRow("inertia indefinite") << QByteArray(R"({"inertia": [[1e-5,0,0],[0,-1e-5,0],[0,0,1e-5]]})") << QStringLiteral("inertia: expected a positive-definite matrix");
        QTest::newRow("unknown field") << QByteArray(R"({"mas": 0.03})") << QStringLiteral("cf.json: mas: unknown field");
        QTest::newRow("armingRequired not a bool") << QByteArray(R"({"armingRequired": 1})") << QStringLiteral("armingRequired: expected true or false");
        QTest::newRow("idle thrust without arming") << QByteArray(R"({"idleThrust": 7000})") << QStringLiteral("idleThrust: an idle thrust needs armingRequired");
        QTest::newRow("idle thrust too high") << QByteArray(R"({"armingRequired": true, "idleThrust": 20000})") << QStringLiteral("idleThrust: expected a motor command 0..15000");
        QTest::newRow("drag negative") << QByteArray(R"({"dragXY": -1})") << QStringLiteral("dragXY: expected a finite number >= 0");
    }

    void badFilesNameTheField()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        const Result<VehicleParameters> p = VehicleParameters::fromJson(json, QStringLiteral("cf.json"));
        QVERIFY(!p.ok());
        QVERIFY2(p.error().toString().contains(expected), qPrintable(p.error().toString()));
        QVERIFY(p.error().toString().startsWith(QStringLiteral("cf.json")));
    }

    void missingFileIsAnError()
    {
        const auto p = VehicleParameters::fromJsonFile(QStringLiteral("/nonexistent/cf.json"));
        QVERIFY(!p.ok());
        QVERIFY(p.error().toString().contains(QStringLiteral("/nonexistent/cf.json")));
    }

    void batteryCurveSagAndHoverEndurance()
    {
        const VehicleParameters p;
        Battery battery(p, 1.0);
        QCOMPARE(battery.openCircuitVoltage(), 4.20);
        QCOMPARE(Battery::chargeForVoltage(3.92), 0.50);
        // Hover current of a 29 g vehicle: four rotors at m g / 4 each.
        const double perMotor = p.mass * 9.81 / 4.0;
        const double current = battery.loadCurrent(4.0 * std::pow(perMotor, 1.5));
        QVERIFY(current > 1.5 && current < 2.5);
        QVERIFY(battery.terminalVoltage(current) < battery.openCircuitVoltage() - 0.2); // sag
        // Hover until the loaded voltage reaches the 3.0 V critical level: the Crazyflie's
        // "about 7 minutes" flight time (Bitcraze's Crazyflie 2.1 specification), within a minute.
        double t = 0.0;
        while (battery.terminalVoltage(current) > 3.0 && t < 1200.0) {
            battery.discharge(current, 1.0);
            t += 1.0;
        }
        qInfo("hover endurance to 3.0 V under load: %.0f s", t);
        QVERIFY2(t > 360.0 && t < 540.0, qPrintable(QStringLiteral("endurance %1 s").arg(t)));
    }
};

QTEST_GUILESS_MAIN(TestVehicleParameters)
#include "tst_vehicleparameters.moc"

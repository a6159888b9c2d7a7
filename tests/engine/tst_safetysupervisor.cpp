// The safety supervisor's rules on hand-made inputs: each fires once per incident with the
// response and a reason that names the numbers, and re-arms when the condition clears.

#include "engine/SafetySupervisor.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace swarm::engine;

class TestSafetySupervisor : public QObject
{
    Q_OBJECT

private slots:
    void rules_data();
    void rules();
    void firesOncePerIncidentAndReArms();
    void lowBatteryNeedsTheHoldTime();
    void groundedDronesAreNotJudged();
    void unreadableBatteryIsTakenAsLow();
};

namespace {

std::vector<DroneSafetyInput> hovering(std::size_t n)
{
    std::vector<DroneSafetyInput> d(n);
    for (std::size_t i = 0; i < n; ++i) {
        d[i].state = FlightState::InFormation;
        d[i].position = Eigen::Vector3d(static_cast<double>(i), 0.0, 1.0);
        d[i].batteryVoltage = 3.9;
    }
    return d;
}

} // namespace

Q_DECLARE_METATYPE(SafetyRule)
Q_DECLARE_METATYPE(SafetyResponse)

void TestSafetySupervisor::rules_data()
{
    QTest::addColumn<QString>("change");
    QTest::addColumn<SafetyRule>("rule");
    QTest::addColumn<SafetyResponse>("response");
    QTest::addColumn<QString>("reasonContains");

    QTest::newRow("mocap lost") << QStringLiteral("mocap") << SafetyRule::MocapLost << SafetyResponse::Land << QStringLiteral("no tracked pose for 0.30 s");
    QTest::newRow("radio lost") << QStringLiteral("radio") << SafetyRule::RadioLost << SafetyResponse::Stop << QStringLiteral("no ack for 0.60 s");
    QTest::newRow("geofence") << QStringLiteral("fence") << SafetyRule::Geofence << SafetyResponse::Land << QStringLiteral("at (3.10, 0.00, 1.00) m");
    QTest::newRow("hard geofence") << QStringLiteral("hard") << SafetyRule::GeofenceHard << SafetyResponse::Stop << QStringLiteral("more than 0.3 m outside");
    QTest::newRow("too close") << QStringLiteral("close") << SafetyRule::MinDistance << SafetyResponse::Stop << QStringLiteral("0.100 m apart");
    QTest::newRow("controller") << QStringLiteral("controller") << SafetyRule::ControllerFailure << SafetyResponse::LandAll << QStringLiteral("50 consecutive");
}

void TestSafetySupervisor::rules()
{
    QFETCH(QString, change);
    QFETCH(SafetyRule, rule);
    QFETCH(SafetyResponse, response);
    QFETCH(QString, reasonContains);

    SafetySupervisor supervisor(SafetySettings{}, 2);
    std::vector<DroneSafetyInput> d = hovering(2);
    std::vector<SafetyAction> actions;
    supervisor.evaluate(0.0, d, 0, actions);
    QVERIFY(actions.empty());

    int rejections = 0;
    if (change == QLatin1String("mocap"))
        d[0].mocapAge = 0.3;
    else if (change == QLatin1String("radio"))
        d[0].ackAge = 0.6;
    else if (change == QLatin1String("fence"))
        d[0].position.x() = 3.1;
    else if (change == QLatin1String("hard"))
        d[0].position.x() = 3.5;
    else if (change == QLatin1String("close"))
        d[1].position = d[0].position + Eigen::Vector3d(0.1, 0.0, 0.0);
    else
        rejections = 50;
    supervisor.evaluate(0.01, d, rejections, actions);
    QVERIFY(!actions.empty());
    QCOMPARE(actions.front().rule, rule);
    QCOMPARE(actions.front().response, response);
    QVERIFY2(actions.front().reason.contains(reasonContains), qPrintable(actions.front().reason));
    QCOMPARE(QString::fromLatin1(eventKind(rule)).left(7), QStringLiteral("safety."));
}

void TestSafetySupervisor::firesOncePerIncidentAndReArms()
{
    SafetySupervisor supervisor(SafetySettings{}, 1);
    std::vector<DroneSafetyInput> d = hovering(1);
    std::vector<SafetyAction> actions;
    d[0].position.x() = 3.1;
    for (int k = 0; k < 10; ++k)
        supervisor.evaluate(0.01 * k, d, 0, actions);
    QCOMPARE(actions.size(), std::size_t{1});
    d[0].position.x() = 2.0; // back inside: re-armed
    supervisor.evaluate(0.2, d, 0, actions);
    d[0].position.x() = 3.1;
    supervisor.evaluate(0.3, d, 0, actions);
    QCOMPARE(actions.size(), std::size_t{2});
}

void TestSafetySupervisor::lowBatteryNeedsTheHoldTime()
{
    SafetySettings s;
    SafetySupervisor supervisor(s, 1);
    std::vector<DroneSafetyInput> d = hovering(1);
    std::vector<SafetyAction> actions;
    d[0].batteryVoltage = 3.1;
    supervisor.evaluate(10.0, d, 0, actions);
    supervisor.evaluate(10.5, d, 0, actions);
    d[0].batteryVoltage = 3.3; // a sag that recovers is not a low battery
    supervisor.evaluate(10.6, d, 0, actions);
    d[0].batteryVoltage = 3.1;
    supervisor.evaluate(10.7, d, 0, actions);
    supervisor.evaluate(11.6, d, 0, actions);
    QVERIFY(actions.empty());
    supervisor.evaluate(11.7, d, 0, actions);
    QCOMPARE(actions.size(), std::size_t{1});
    QCOMPARE(actions[0].rule, SafetyRule::LowBattery);
    QCOMPARE(actions[0].drone, 0);
    d[0].batteryVoltage = std::numeric_limits<double>::quiet_NaN(); // unknown: no judgement
    supervisor.evaluate(20.0, d, 0, actions);
    QCOMPARE(actions.size(), std::size_t{1});
}

void TestSafetySupervisor::unreadableBatteryIsTakenAsLow()
{
    // A NaN pm.vbat (radio::TelemetryBlock rejects it) must not switch the rule off: the drone
    // lands after the same hold time as a low battery, and the event says why.
    SafetySettings s;
    SafetySupervisor supervisor(s, 2);
    std::vector<DroneSafetyInput> d = hovering(2);
    d[1].batteryVoltage = std::numeric_limits<double>::quiet_NaN();
    d[1].batteryUnreadable = true;
    std::vector<SafetyAction> actions;
    supervisor.evaluate(10.0, d, 0, actions);
    supervisor.evaluate(10.0 + s.lowBatteryHoldTime - 0.01, d, 0, actions);
    QVERIFY(actions.empty());
    supervisor.evaluate(10.0 + s.lowBatteryHoldTime + 0.01, d, 0, actions);
    QCOMPARE(actions.size(), std::size_t{1});
    QCOMPARE(actions[0].rule, SafetyRule::LowBattery);
    QCOMPARE(actions[0].response, SafetyResponse::Land);
    QCOMPARE(actions[0].drone, 1);
    QVERIFY2(actions[0].reason.contains(QStringLiteral("unreadable")), qPrintable(actions[0].reason));
}

void TestSafetySupervisor::groundedDronesAreNotJudged()
{
    SafetySettings s;
    s.minDistance = 0.5;
    SafetySupervisor supervisor(s, 2);
    std::vector<DroneSafetyInput> d = hovering(2);
    for (DroneSafetyInput &x : d) {
        x.state = FlightState::Ready;
        x.mocapAge = std::numeric_limits<double>::infinity();
        x.ackAge = 10.0;
        x.position = Eigen::Vector3d(5.0, 5.0, 0.0);
        x.batteryVoltage = 2.9;
    }
    std::vector<SafetyAction> actions;
    supervisor.evaluate(0.0, d, 0, actions);
    supervisor.evaluate(5.0, d, 0, actions);
    QVERIFY(actions.empty());
    // Switched-off rules stay silent in flight too.
    s.geofenceEnabled = s.mocapLossEnabled = s.radioLossEnabled = s.lowBatteryEnabled = s.minDistanceEnabled = false;
    SafetySupervisor off(s, 2);
    for (DroneSafetyInput &x : d)
        x.state = FlightState::Hovering;
    off.evaluate(0.0, d, 0, actions);
    off.evaluate(5.0, d, 0, actions);
    QVERIFY(actions.empty());
}

QTEST_GUILESS_MAIN(TestSafetySupervisor)
#include "tst_safetysupervisor.moc"

// The safety supervisor's rules on hand-made inputs: each fires just past its threshold (read
// from SafetySettings) and not just before it, once per incident with the response and a reason
// that names the limit, and re-arms when the condition clears.

#include "engine/SafetySupervisor.h"

#include <QTest>

#include <algorithm>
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

/// How far from a threshold "just below" and "just above" are: far below anything a rule could
/// round to, far above the double precision of the values compared.
constexpr double kMargin = 1e-6;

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

/// Puts the row's quantity at its threshold offset by `offset` (kMargin past it when positive,
/// kMargin short of it when negative). False for a tag no rule knows, so a mistyped row fails
/// instead of testing another rule.
bool placeAtThreshold(const QString &change, const SafetySettings &s, double offset, std::vector<DroneSafetyInput> &d,
                      int &rejections)
{
    if (change == QLatin1String("mocap")) {
        d[0].mocapAge = s.mocapTimeout + offset;
    } else if (change == QLatin1String("radio")) {
        d[0].ackAge = s.radioTimeout + offset;
    } else if (change == QLatin1String("fence")) {
        d[0].position.x() = s.geofence.max().x() + offset;
    } else if (change == QLatin1String("fence floor")) {
        d[0].position.z() = s.geofence.min().z() - offset;
    } else if (change == QLatin1String("hard")) {
        d[0].position.x() = s.geofence.max().x() + s.geofenceHardMargin + offset;
    } else if (change == QLatin1String("close")) {
        d[1].position = d[0].position + Eigen::Vector3d(s.minDistance - offset, 0.0, 0.0);
    } else if (change == QLatin1String("controller")) {
        // Whole steps: the threshold itself fires, one fewer does not.
        rejections = s.maxConsecutiveRejections - (offset > 0.0 ? 0 : 1);
    } else {
        return false;
    }
    return true;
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

    const SafetySettings s;
    const QString limit = QStringLiteral("(limit %1");
    QTest::newRow("mocap lost") << QStringLiteral("mocap") << SafetyRule::MocapLost << SafetyResponse::Land
                                << limit.arg(s.mocapTimeout);
    QTest::newRow("radio lost") << QStringLiteral("radio") << SafetyRule::RadioLost << SafetyResponse::Stop
                                << limit.arg(s.radioTimeout);
    QTest::newRow("geofence") << QStringLiteral("fence") << SafetyRule::Geofence << SafetyResponse::Land
                              << QStringLiteral("outside the geofence");
    QTest::newRow("geofence floor") << QStringLiteral("fence floor") << SafetyRule::Geofence << SafetyResponse::Land
                                    << QStringLiteral("outside the geofence");
    QTest::newRow("hard geofence") << QStringLiteral("hard") << SafetyRule::GeofenceHard << SafetyResponse::Stop
                                   << QStringLiteral("more than %1 m outside").arg(s.geofenceHardMargin);
    QTest::newRow("too close") << QStringLiteral("close") << SafetyRule::MinDistance << SafetyResponse::Stop
                               << QStringLiteral("(minimum %1 m)").arg(s.minDistance);
    QTest::newRow("controller") << QStringLiteral("controller") << SafetyRule::ControllerFailure
                                << SafetyResponse::LandAll
                                << QStringLiteral("%1 consecutive").arg(s.maxConsecutiveRejections);
}

void TestSafetySupervisor::rules()
{
    QFETCH(QString, change);
    QFETCH(SafetyRule, rule);
    QFETCH(SafetyResponse, response);
    QFETCH(QString, reasonContains);

    const SafetySettings settings;
    SafetySupervisor supervisor(settings, 2);
    std::vector<SafetyAction> actions;
    const auto fires = [&](const std::vector<SafetyAction> &list) {
        return std::any_of(list.begin(), list.end(), [&](const SafetyAction &a) { return a.rule == rule; });
    };

    // Just short of the threshold: this rule stays silent.
    std::vector<DroneSafetyInput> d = hovering(2);
    int rejections = 0;
    if (!placeAtThreshold(change, settings, -kMargin, d, rejections))
        QFAIL(qPrintable(QStringLiteral("no rule for the data tag's change \"%1\"").arg(change)));
    supervisor.evaluate(0.0, d, rejections, actions);
    QVERIFY2(!fires(actions),
             qPrintable(QStringLiteral("fired %1 short of the threshold: %2")
                            .arg(kMargin)
                            .arg(actions.empty() ? QString() : actions.front().reason)));

    // Just past it: the rule fires with its response and names the limit.
    d = hovering(2);
    rejections = 0;
    placeAtThreshold(change, settings, kMargin, d, rejections);
    actions.clear();
    supervisor.evaluate(0.01, d, rejections, actions);
    QVERIFY2(fires(actions), qPrintable(QStringLiteral("silent %1 past the threshold").arg(kMargin)));
    const SafetyAction &fired =
        *std::find_if(actions.begin(), actions.end(), [&](const SafetyAction &a) { return a.rule == rule; });
    QCOMPARE(fired.response, response);
    QVERIFY2(fired.reason.contains(reasonContains), qPrintable(fired.reason));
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
    const SafetySettings s;
    SafetySupervisor supervisor(s, 1);
    std::vector<DroneSafetyInput> d = hovering(1);
    std::vector<SafetyAction> actions;
    const double low = s.lowBatteryVoltage - kMargin, hold = s.lowBatteryHoldTime;
    d[0].batteryVoltage = low;
    supervisor.evaluate(10.0, d, 0, actions);
    supervisor.evaluate(10.0 + hold / 2.0, d, 0, actions);
    d[0].batteryVoltage = s.lowBatteryVoltage; // at the threshold is not low: the sag recovered
    supervisor.evaluate(10.0 + hold / 2.0 + 0.01, d, 0, actions);
    d[0].batteryVoltage = low; // the hold time starts again here
    const double since = 11.0;
    supervisor.evaluate(since, d, 0, actions);
    supervisor.evaluate(since + hold - kMargin, d, 0, actions);
    QVERIFY2(actions.empty(), qPrintable(actions.empty() ? QString() : actions.front().reason));
    supervisor.evaluate(since + hold + kMargin, d, 0, actions);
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
    supervisor.evaluate(10.0 + s.lowBatteryHoldTime - kMargin, d, 0, actions);
    QVERIFY(actions.empty());
    supervisor.evaluate(10.0 + s.lowBatteryHoldTime + kMargin, d, 0, actions);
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

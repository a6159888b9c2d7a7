// The pre-flight checklist line by line, just inside and just outside each limit; and the window
// of poses at rest it judges the tracking on.

#include "engine/PoseWindow.h"
#include "engine/PreflightCheck.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace swarm::engine;
using swarm::radio::SupervisorInfo;

class TestPreflightCheck : public QObject
{
    Q_OBJECT

private slots:
    void eachLineAtItsLimit_data();
    void eachLineAtItsLimit();
    void poseWindowSpreadAndSpan();
};

namespace {

PreflightInput healthy()
{
    PreflightInput in;
    in.ackRate = 1.0;
    in.batteryVoltage = 4.1;
    in.mocapAge = 0.004;
    in.position = Eigen::Vector3d(0.5, -0.5, 0.0);
    in.positionSpread = 0.001;
    in.spreadWindow = 0.49;
    in.nearestDrone = 0.5;
    in.supervisor = SupervisorInfo(0x020D, 16); // can be armed, auto-arm, can fly, high-level idle
    in.dongleDrones = 4;
    in.exchangeTime = 0.001;
    in.controlPeriod = 0.01;
    return in;
}

const PreflightItem *line(const PreflightReport &r, const QString &check)
{
    for (const PreflightItem &i : r.items) {
        if (i.check == check)
            return &i;
    }
    return nullptr;
}

} // namespace

Q_DECLARE_METATYPE(PreflightInput)

void TestPreflightCheck::eachLineAtItsLimit_data()
{
    QTest::addColumn<PreflightInput>("input");
    QTest::addColumn<QString>("check");
    QTest::addColumn<bool>("passes");
    QTest::addColumn<QString>("detail"); // a fragment of the line's text
    const PreflightSettings s;
    const auto with = [](auto change) {
        PreflightInput in = healthy();
        change(in);
        return in;
    };
    QTest::newRow("healthy") << healthy() << QStringLiteral("battery") << true << QStringLiteral("4.10 V at rest");
    QTest::newRow("ack rate at the limit") << with([&](PreflightInput &i) { i.ackRate = s.minAckRate; }) << QStringLiteral("radio") << true << QStringLiteral("90 %");
    QTest::newRow("link just died") << with([](PreflightInput &i) { i.lostInARow = PreflightCheck::kMaxLostInARow; })
                                    << QStringLiteral("radio") << false << QStringLiteral("the last 10 packets unacked");
    QTest::newRow("a few lost in a row") << with([](PreflightInput &i) { i.lostInARow = PreflightCheck::kMaxLostInARow - 1; })
                                         << QStringLiteral("radio") << true << QStringLiteral("100 %");
    QTest::newRow("ack rate below") << with([&](PreflightInput &i) { i.ackRate = s.minAckRate - 0.01; }) << QStringLiteral("radio") << false << QStringLiteral("89 %");
    QTest::newRow("battery just above") << with([&](PreflightInput &i) { i.batteryVoltage = s.minRestVoltage + 0.01; }) << QStringLiteral("battery") << true << QStringLiteral("3.81 V");
    QTest::newRow("battery just below") << with([&](PreflightInput &i) { i.batteryVoltage = s.minRestVoltage - 0.01; }) << QStringLiteral("battery") << false << QStringLiteral("3.79 V");
    QTest::newRow("battery unreadable") << with([](PreflightInput &i) { i.batteryVoltage = std::numeric_limits<double>::quiet_NaN(); })
                                        << QStringLiteral("battery") << false << QStringLiteral("unknown or unreadable");
    QTest::newRow("never streamed") << with([](PreflightInput &i) { i.mocapAge = std::numeric_limits<double>::infinity(); })
                                    << QStringLiteral("tracking") << false << QStringLiteral("never streamed");
    QTest::newRow("pose stale") << with([](PreflightInput &i) { i.mocapAge = 0.3; }) << QStringLiteral("tracking") << false << QStringLiteral("no pose for 0.30 s");
    QTest::newRow("tracked too briefly") << with([](PreflightInput &i) { i.spreadWindow = 0.3; }) << QStringLiteral("tracking") << false << QStringLiteral("0.30 s only");
    QTest::newRow("pose wanders") << with([&](PreflightInput &i) { i.positionSpread = s.maxPositionSpread + 0.001; }) << QStringLiteral("tracking") << false << QStringLiteral("11.0 mm");
    QTest::newRow("pose steady at the limit") << with([&](PreflightInput &i) { i.positionSpread = s.maxPositionSpread; }) << QStringLiteral("tracking") << true << QStringLiteral("10.0 mm");
    QTest::newRow("outside the geofence") << with([](PreflightInput &i) { i.position.x() = 3.01; }) << QStringLiteral("geofence") << false << QStringLiteral("(3.01, -0.50");
    QTest::newRow("on the geofence face") << with([](PreflightInput &i) { i.position.x() = 3.0; }) << QStringLiteral("geofence") << true << QStringLiteral("(3.00,");
    QTest::newRow("too close") << with([](PreflightInput &i) { i.nearestDrone = 0.14; }) << QStringLiteral("spacing") << false << QStringLiteral("0.14 m");
    const auto bits = [](std::initializer_list<int> set) {
        std::uint16_t v = 0;
        for (int b : set)
            v |= static_cast<std::uint16_t>(1u << b);
        return v;
    };
    QTest::newRow("supervisor locked") << with([&](PreflightInput &i) { i.supervisor = SupervisorInfo(bits({2, 6}), 16); })
                                       << QStringLiteral("supervisor") << false << QStringLiteral("locked: restart the drone");
    QTest::newRow("supervisor tumbled") << with([&](PreflightInput &i) { i.supervisor = SupervisorInfo(bits({2, 5}), 16); })
                                        << QStringLiteral("supervisor") << false << QStringLiteral("tumbled");
    QTest::newRow("supervisor crashed") << with([&](PreflightInput &i) { i.supervisor = SupervisorInfo(bits({2, 5, 7}), 16); })
                                        << QStringLiteral("supervisor") << false << QStringLiteral("crashed");
    QTest::newRow("arming needed, can arm") << with([&](PreflightInput &i) { i.supervisor = SupervisorInfo(bits({0}), 16); })
                                            << QStringLiteral("supervisor") << true << QStringLiteral("can be armed");
    QTest::newRow("arming needed, cannot arm") << with([&](PreflightInput &i) { i.supervisor = SupervisorInfo(0, 16); })
                                               << QStringLiteral("supervisor") << false << QStringLiteral("cannot be armed");
    QTest::newRow("no supervisor.info") << with([](PreflightInput &i) { i.supervisor = SupervisorInfo(); })
                                        << QStringLiteral("supervisor") << true << QStringLiteral("not reported");
    QTest::newRow("radio budget at the limit") << with([](PreflightInput &i) { i.dongleDrones = 8; })
                                               << QStringLiteral("radio budget") << true << QStringLiteral("8.0 ms of the 10 ms");
    QTest::newRow("radio budget exceeded") << with([](PreflightInput &i) { i.dongleDrones = 9; })
                                           << QStringLiteral("radio budget") << false << QStringLiteral("9 drones on dongle 0");
    QTest::newRow("radio not measured") << with([](PreflightInput &i) { i.exchangeTime = 0.0; })
                                        << QStringLiteral("radio budget") << false << QStringLiteral("no exchange");
    QTest::newRow("yaw as expected") << with([](PreflightInput &i) { i.yaw = 0.3; i.expectedYaw = 0.2; })
                                     << QStringLiteral("yaw") << true << QStringLiteral("17 deg tracked, the mission expects 11 deg");
    QTest::newRow("turned 30 deg") << with([](PreflightInput &i) { i.yaw = 30.0 * M_PI / 180.0; })
                                   << QStringLiteral("yaw") << false << QStringLiteral("30 deg tracked");
    QTest::newRow("yaw across +-180 deg") << with([](PreflightInput &i) { i.yaw = -179.0 * M_PI / 180.0; i.expectedYaw = 179.0 * M_PI / 180.0; })
                                          << QStringLiteral("yaw") << true << QStringLiteral("-179 deg tracked");
    QTest::newRow("spaced at the limit") << with([](PreflightInput &i) { i.nearestDrone = 0.15; }) << QStringLiteral("spacing") << true << QStringLiteral("0.15 m");
}

void TestPreflightCheck::eachLineAtItsLimit()
{
    QFETCH(PreflightInput, input);
    QFETCH(QString, check);
    QFETCH(bool, passes);
    QFETCH(QString, detail);
    const PreflightCheck checker{PreflightSettings{}, SafetySettings{}};
    const PreflightReport report = checker.check(input);
    const PreflightItem *item = line(report, check);
    QVERIFY2(item, qPrintable(check));
    QCOMPARE(item->passed, passes);
    QVERIFY2(item->detail.contains(detail), qPrintable(item->detail));
    QCOMPARE(report.passed(), passes); // every other line of the input is healthy
    QCOMPARE(report.failures().isEmpty(), passes);
    if (!passes)
        QVERIFY(report.failures().startsWith(check + QStringLiteral(": ")));
}

void TestPreflightCheck::poseWindowSpreadAndSpan()
{
    PoseWindow w;
    QCOMPARE(w.spread(1.0, 0.5).second, 0.0);
    for (int k = 0; k < 200; ++k) // 2 s at 100 Hz: more than the ring holds
        w.push(0.01 * k, Eigen::Vector3d(k % 2 ? 0.002 : -0.002, 0.0, 0.0));
    const auto [spread, span] = w.spread(1.99, 0.5);
    QVERIFY(std::abs(spread - 0.002) < 1e-4); // from the mean of 51 alternating poses
    QVERIFY(std::abs(span - 0.5) < 1e-9);
    w.push(2.0, Eigen::Vector3d(0.5, 0.0, 0.0)); // a jump shows at once
    QVERIFY(w.spread(2.0, 0.5).first > 0.4);
    w.clear();
    QCOMPARE(w.spread(2.0, 0.5).second, 0.0);
}

QTEST_GUILESS_MAIN(TestPreflightCheck)
#include "tst_preflightcheck.moc"

// Which swarm commands the flight controls offer in which flight states, and the reason they
// give when they offer none.

#include "main/FlightPreconditions.h"

#include <QTest>

using namespace swarm;
using engine::FlightState;

Q_DECLARE_METATYPE(std::vector<FlightState>)

namespace {

/// Every drone authorised by default: the state tests are about the states.
engine::EngineSnapshot snapshotOf(const std::vector<FlightState> &states, bool tracked = true, bool authorised = true)
{
    engine::EngineSnapshot s;
    for (std::size_t i = 0; i < states.size(); ++i) {
        engine::DroneSample d;
        d.drone = static_cast<int>(i);
        d.state = states[i];
        d.tracked = tracked;
        s.drones.push_back(d);
    }
    s.telemetry.resize(states.size());
    s.readiness.resize(states.size());
    for (engine::DroneReadiness &r : s.readiness)
        r.authorised = authorised;
    return s;
}

const QStringList kNames{QStringLiteral("cf1"), QStringLiteral("cf2"), QStringLiteral("cf3")};

} // namespace

class TestFlightPreconditions : public QObject
{
    Q_OBJECT

private slots:
    void commandsFollowTheStates_data();
    void commandsFollowTheStates();
    void takeOffNeedsEnabledTrackedDrones();
    void authoriseFollowsTheChecklist();
    void armNeedsDronesOnTheGround();
    void nothingWhileStopped();
};

void TestFlightPreconditions::commandsFollowTheStates_data()
{
    using S = FlightState;
    QTest::addColumn<std::vector<FlightState>>("states");
    // c t f m l h s r a d x: connect, take off, formation, move, land, hold, stop, restart, arm all, disarm all,
    // disconnect
    QTest::addColumn<QString>("available");
    QTest::addColumn<QString>("summary");
    QTest::addRow("idle") << std::vector<S>{S::Idle, S::Idle, S::Idle} << QStringLiteral("c") << QStringLiteral("3 idle");
    QTest::addRow("connecting") << std::vector<S>{S::Connecting, S::Connecting, S::Ready} << QStringLiteral("tradx") << QStringLiteral("2 connecting, 1 ready");
    QTest::addRow("ready") << std::vector<S>{S::Ready, S::Ready, S::Ready} << QStringLiteral("tradx") << QStringLiteral("3 ready");
    QTest::addRow("taking off") << std::vector<S>{S::TakingOff, S::TakingOff, S::TakingOff} << QStringLiteral("lhs") << QStringLiteral("3 taking off");
    QTest::addRow("hovering") << std::vector<S>{S::Hovering, S::Hovering, S::Hovering} << QStringLiteral("fls") << QStringLiteral("3 hovering");
    QTest::addRow("in formation") << std::vector<S>{S::InFormation, S::InFormation, S::InFormation} << QStringLiteral("mlhs") << QStringLiteral("3 in formation");
    QTest::addRow("one left hovering") << std::vector<S>{S::InFormation, S::InFormation, S::Hovering} << QStringLiteral("fmlhs") << QStringLiteral("1 hovering, 2 in formation");
    QTest::addRow("landing") << std::vector<S>{S::Landing, S::Landing, S::Landing} << QStringLiteral("s") << QStringLiteral("3 landing");
    QTest::addRow("landed") << std::vector<S>{S::Landed, S::Landed, S::Landed} << QStringLiteral("tradx") << QStringLiteral("3 landed");
    QTest::addRow("stopped") << std::vector<S>{S::Emergency, S::Emergency, S::Lost} << QStringLiteral("csr") << QStringLiteral("2 emergency stop, 1 lost");
}

void TestFlightPreconditions::commandsFollowTheStates()
{
    QFETCH(std::vector<FlightState>, states);
    QFETCH(QString, available);
    QFETCH(QString, summary);
    const engine::EngineSnapshot snapshot = snapshotOf(states);
    const ui::FlightPreconditions pre(snapshot, std::vector<bool>(states.size(), true), kNames, true);
    QCOMPARE(pre.stateSummary(), summary);
    const std::pair<QChar, ui::Availability> checks[] = {
        {QLatin1Char('c'), pre.connect()}, {QLatin1Char('t'), pre.takeOff()}, {QLatin1Char('f'), pre.goToFormation()},
        {QLatin1Char('m'), pre.moveFormation()}, {QLatin1Char('l'), pre.land()}, {QLatin1Char('h'), pre.hold()},
        {QLatin1Char('s'), pre.stop()}, {QLatin1Char('r'), pre.restart()}, {QLatin1Char('a'), pre.arm(true)},
        {QLatin1Char('d'), pre.arm(false)}, {QLatin1Char('x'), pre.disconnect()}};
    for (const auto &[letter, a] : checks) {
        QCOMPARE(a.available, available.contains(letter));
        // Off always says why, and names the states it saw.
        if (!a.available)
            QVERIFY2(a.reason.contains(summary), qPrintable(a.reason));
        else
            QVERIFY(a.reason.isEmpty());
    }
}

void TestFlightPreconditions::takeOffNeedsEnabledTrackedDrones()
{
    const engine::EngineSnapshot ready = snapshotOf({FlightState::Ready, FlightState::Ready, FlightState::Landed});
    const ui::FlightPreconditions some(ready, {true, false, true}, kNames, true);
    QVERIFY(some.takeOff().available);
    QCOMPARE(some.takeOffCandidates(), (std::vector<int>{0, 2}));

    const ui::FlightPreconditions none(ready, {false, false, false}, kNames, true);
    QVERIFY(!none.takeOff().available);
    QVERIFY2(none.takeOff().reason.contains(QStringLiteral("No drone is enabled")), qPrintable(none.takeOff().reason));

    const engine::EngineSnapshot blind = snapshotOf({FlightState::Ready, FlightState::Ready, FlightState::Ready}, false);
    const ui::FlightPreconditions untracked(blind, {true, true, false}, kNames, true);
    QVERIFY(!untracked.takeOff().available);
    QCOMPARE(untracked.takeOff().reason, QStringLiteral("Not tracked by motion capture: cf1, cf2."));
}

void TestFlightPreconditions::authoriseFollowsTheChecklist()
{
    // cf1 passed, cf2 is locked, cf3 passed but is left out; nobody is authorised yet.
    engine::EngineSnapshot s = snapshotOf({FlightState::Ready, FlightState::Ready, FlightState::Landed}, true, false);
    const engine::PreflightItem ok{QStringLiteral("battery"), true, QStringLiteral("4.10 V at rest, at least 3.80 V")};
    s.readiness[0].preflight.items = {ok};
    s.readiness[1].preflight.items = {ok, {QStringLiteral("supervisor"), false, QStringLiteral("locked: restart the drone")}};
    s.readiness[2].preflight.items = {ok};
    const std::vector<bool> enabled{true, true, false};
    const ui::FlightPreconditions before(s, enabled, kNames, true);
    QVERIFY(before.authorise().available);
    QCOMPARE(before.authoriseCandidates(), std::vector<int>{0});
    QVERIFY(!before.takeOff().available);
    QVERIFY2(before.takeOff().reason.contains(QStringLiteral("cf2: supervisor: locked: restart the drone")), qPrintable(before.takeOff().reason));

    // Authorised: take off lifts cf1 only; authorise has nothing left and says why.
    s.readiness[0].authorised = true;
    const ui::FlightPreconditions after(s, enabled, kNames, true);
    QVERIFY(after.takeOff().available);
    QCOMPARE(after.takeOffCandidates(), std::vector<int>{0});
    QVERIFY(!after.authorise().available);
    QVERIFY2(after.authorise().reason.contains(QStringLiteral("cf2: supervisor")), qPrintable(after.authorise().reason));
}

void TestFlightPreconditions::armNeedsDronesOnTheGround()
{
    // Arm all: the enabled drones on the ground; disarm all: every drone on the ground, so one
    // left out of the flight is not left armed.
    const engine::EngineSnapshot s = snapshotOf({FlightState::Ready, FlightState::Hovering, FlightState::Landed});
    const ui::FlightPreconditions pre(s, {true, true, false}, kNames, true);
    QCOMPARE(pre.armCandidates(true), std::vector<int>{0});
    QCOMPARE(pre.armCandidates(false), (std::vector<int>{0, 2}));
    const ui::FlightPreconditions leftOut(s, {false, true, false}, kNames, true);
    QVERIFY(!leftOut.arm(true).available);
    QVERIFY2(leftOut.arm(true).reason.contains(QStringLiteral("tick")), qPrintable(leftOut.arm(true).reason));
    QVERIFY(leftOut.arm(false).available);
}

void TestFlightPreconditions::nothingWhileStopped()
{
    const engine::EngineSnapshot snapshot = snapshotOf({FlightState::Hovering, FlightState::Ready, FlightState::Idle});
    const ui::FlightPreconditions pre(snapshot, {true, true, true}, kNames, false);
    for (const ui::Availability &a : {pre.connect(), pre.authorise(), pre.takeOff(), pre.goToFormation(), pre.moveFormation(),
             pre.land(), pre.hold(), pre.stop(), pre.restart(), pre.arm(true), pre.arm(false), pre.disconnect()}) {
        QVERIFY(!a.available);
        QVERIFY2(a.reason.contains(QStringLiteral("Restart simulation")), qPrintable(a.reason));
    }
}

QTEST_APPLESS_MAIN(TestFlightPreconditions)
#include "tst_flightpreconditions.moc"

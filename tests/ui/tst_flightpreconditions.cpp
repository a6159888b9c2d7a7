// Which swarm commands the flight controls offer in which flight states, and the reason they
// give when they offer none.

#include "main/FlightPreconditions.h"

#include <QTest>

using namespace swarm;
using engine::FlightState;

Q_DECLARE_METATYPE(std::vector<FlightState>)

namespace {

engine::EngineSnapshot snapshotOf(const std::vector<FlightState> &states, bool tracked = true)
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
    void nothingWhileStopped();
};

void TestFlightPreconditions::commandsFollowTheStates_data()
{
    using S = FlightState;
    QTest::addColumn<std::vector<FlightState>>("states");
    QTest::addColumn<QString>("available"); // c t f m l: connect, take off, formation, move, land
    QTest::addColumn<QString>("summary");
    QTest::addRow("idle") << std::vector<S>{S::Idle, S::Idle, S::Idle} << QStringLiteral("c") << QStringLiteral("3 idle");
    QTest::addRow("connecting") << std::vector<S>{S::Connecting, S::Connecting, S::Ready} << QStringLiteral("t") << QStringLiteral("2 connecting, 1 ready");
    QTest::addRow("ready") << std::vector<S>{S::Ready, S::Ready, S::Ready} << QStringLiteral("t") << QStringLiteral("3 ready");
    QTest::addRow("taking off") << std::vector<S>{S::TakingOff, S::TakingOff, S::TakingOff} << QStringLiteral("l") << QStringLiteral("3 taking off");
    QTest::addRow("hovering") << std::vector<S>{S::Hovering, S::Hovering, S::Hovering} << QStringLiteral("fl") << QStringLiteral("3 hovering");
    QTest::addRow("in formation") << std::vector<S>{S::InFormation, S::InFormation, S::InFormation} << QStringLiteral("ml") << QStringLiteral("3 in formation");
    QTest::addRow("one left hovering") << std::vector<S>{S::InFormation, S::InFormation, S::Hovering} << QStringLiteral("fml") << QStringLiteral("1 hovering, 2 in formation");
    QTest::addRow("landing") << std::vector<S>{S::Landing, S::Landing, S::Landing} << QString() << QStringLiteral("3 landing");
    QTest::addRow("landed") << std::vector<S>{S::Landed, S::Landed, S::Landed} << QStringLiteral("ct") << QStringLiteral("3 landed");
    QTest::addRow("stopped") << std::vector<S>{S::Emergency, S::Emergency, S::Lost} << QStringLiteral("c") << QStringLiteral("2 emergency stop, 1 lost");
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
        {QLatin1Char('m'), pre.moveFormation()}, {QLatin1Char('l'), pre.land()}};
    for (const auto &[letter, a] : checks) {
        QCOMPARE(a.available, available.contains(letter));
        // Off always says why, and names the states it saw.
        if (!a.available)
            QVERIFY2(a.reason.contains(summary) || a.reason.contains(QStringLiteral("tick")), qPrintable(a.reason));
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

void TestFlightPreconditions::nothingWhileStopped()
{
    const engine::EngineSnapshot snapshot = snapshotOf({FlightState::Hovering, FlightState::Ready, FlightState::Idle});
    const ui::FlightPreconditions pre(snapshot, {true, true, true}, kNames, false);
    for (const ui::Availability &a : {pre.connect(), pre.takeOff(), pre.goToFormation(), pre.moveFormation(), pre.land()}) {
        QVERIFY(!a.available);
        QVERIFY2(a.reason.contains(QStringLiteral("Restart simulation")), qPrintable(a.reason));
    }
}

QTEST_APPLESS_MAIN(TestFlightPreconditions)
#include "tst_flightpreconditions.moc"

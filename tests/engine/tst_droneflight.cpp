// The per-drone flight state machine (DroneFlight) against the transition table of docs/engine.md,
// "Flight states": every pair of states, allowed or refused, and each timer just below and just
// above its threshold.

#include "engine/DroneFlight.h"
#include "vehicle/StandardGravity.h"

#include <QTest>

#include <cmath>
#include <map>
#include <set>
#include <vector>

using namespace swarm::engine;
using S = FlightState;

Q_DECLARE_METATYPE(swarm::engine::FlightState)

class TestDroneFlight : public QObject
{
    Q_OBJECT

private slots:
    void everyPairOfStates_data();
    void everyPairOfStates();
    void operatorCommandsAreTransitions();
    void connectTimeout();
    void touchdownZeroThrust();
    void armingWait();
    void reconnectAfterRestart();
    void trackingRecovery();
    void radioLoss();
    void recoveryHover();
};

namespace {

const std::vector<S> kStates = {S::Idle,    S::Connecting, S::Ready,     S::TakingOff, S::Hovering, S::InFormation,
                                S::Landing, S::Landed,     S::Emergency, S::Lost,      S::Crashed};

/// docs/engine.md, "Flight states", the transition table, written out here once more: where each
/// state may go. Emergency is reachable from every other state (an emergency stop).
const std::map<S, std::set<S>> kTable = {
    {S::Idle, {S::Connecting, S::Emergency}},
    {S::Connecting, {S::Ready, S::Idle, S::Emergency}},
    {S::Ready, {S::TakingOff, S::Idle, S::Emergency}},
    {S::TakingOff, {S::Hovering, S::Landing, S::Lost, S::Crashed, S::Emergency}},
    {S::Hovering, {S::InFormation, S::Landing, S::Lost, S::Crashed, S::Emergency}},
    {S::InFormation, {S::Hovering, S::Landing, S::Lost, S::Crashed, S::Emergency}},
    {S::Landing, {S::Landed, S::Lost, S::Crashed, S::Emergency}},
    {S::Landed, {S::TakingOff, S::Connecting, S::Idle, S::Emergency}},
    {S::Emergency, {S::Connecting, S::Idle}},
    {S::Lost, {S::Hovering, S::Crashed, S::Connecting, S::Emergency}},
    {S::Crashed, {S::Connecting, S::Idle, S::Emergency}},
};

/// A way from idle to each state through the table.
const std::map<S, std::vector<S>> kPath = {
    {S::Idle, {}},
    {S::Connecting, {S::Connecting}},
    {S::Ready, {S::Connecting, S::Ready}},
    {S::TakingOff, {S::Connecting, S::Ready, S::TakingOff}},
    {S::Hovering, {S::Connecting, S::Ready, S::TakingOff, S::Hovering}},
    {S::InFormation, {S::Connecting, S::Ready, S::TakingOff, S::Hovering, S::InFormation}},
    {S::Landing, {S::Connecting, S::Ready, S::TakingOff, S::Hovering, S::Landing}},
    {S::Landed, {S::Connecting, S::Ready, S::TakingOff, S::Hovering, S::Landing, S::Landed}},
    {S::Emergency, {S::Emergency}},
    {S::Lost, {S::Connecting, S::Ready, S::TakingOff, S::Lost}},
    {S::Crashed, {S::Connecting, S::Ready, S::TakingOff, S::Crashed}},
};

constexpr double kJust = 1e-6; ///< s, "just below" and "just above" a threshold

FlightTimeouts timeouts()
{
    FlightTimeouts f; // deliberately not the defaults, so a default hidden in the code shows
    f.connect = 4.0;
    f.disarm = 2.0;
    f.arm = 0.8;
    f.restart = 1.2;
    f.recovery = 0.3;
    return f;
}

/// A flight brought to `state`, the last transition at time t.
DroneFlight flightIn(S state, double t)
{
    DroneFlight flight(timeouts());
    const std::vector<S> &path = kPath.at(state);
    for (std::size_t k = 0; k < path.size(); ++k) {
        const double at = t - static_cast<double>(path.size() - 1 - k);
        if (!flight.enter(path[k], at))
            qFatal("path to %s refused at %s", toString(state), toString(path[k]));
    }
    return flight;
}

} // namespace

void TestDroneFlight::everyPairOfStates_data()
{
    QTest::addColumn<S>("from");
    QTest::addColumn<S>("to");
    for (S from : kStates) {
        for (S to : kStates)
            QTest::newRow(
                qPrintable(QStringLiteral("%1 -> %2").arg(QLatin1String(toString(from)), QLatin1String(toString(to)))))
                << from << to;
    }
}

void TestDroneFlight::everyPairOfStates()
{
    QFETCH(S, from);
    QFETCH(S, to);
    DroneFlight flight = flightIn(from, 10.0);
    QCOMPARE(flight.state(), from);
    const bool legal = kTable.at(from).count(to) == 1;
    QCOMPARE(DroneFlight::isTransition(from, to), legal);

    const swarm::Status moved = flight.enter(to, 12.5);
    if (legal) {
        QVERIFY(moved.ok());
        QCOMPARE(flight.state(), to);
        QCOMPARE(flight.since(), 12.5);
        return;
    }
    // Refused: nothing moved, and the refusal names both states.
    QVERIFY(!moved.ok());
    QCOMPARE(flight.state(), from);
    QCOMPARE(flight.since(), from == S::Idle ? 0.0 : 10.0);
    const QString expected =
        QStringLiteral("no transition %1 -> %2").arg(QLatin1String(toString(from)), QLatin1String(toString(to)));
    QCOMPARE(moved.error().what, expected);
}

void TestDroneFlight::operatorCommandsAreTransitions()
{
    // What the operator's buttons and commands may ask (isCommandTransition) the machine can do.
    for (S from : kStates) {
        for (S to : kStates) {
            if (isCommandTransition(from, to))
                QVERIFY2(
                    DroneFlight::isTransition(from, to),
                    qPrintable(
                        QStringLiteral("%1 -> %2").arg(QLatin1String(toString(from)), QLatin1String(toString(to)))));
        }
    }
}

void TestDroneFlight::connectTimeout()
{
    DroneFlight flight = flightIn(S::Connecting, 10.0);
    QVERIFY(!flight.connectTimedOut(10.0 + 4.0 - kJust));
    QVERIFY(!flight.connectTimedOut(10.0 + 4.0)); // "after 4 s": not at 4 s
    QVERIFY(flight.connectTimedOut(10.0 + 4.0 + kJust));
    // Only a connect times out.
    QVERIFY(flight.enter(S::Ready, 11.0).ok());
    QVERIFY(!flight.connectTimedOut(100.0));
}

void TestDroneFlight::touchdownZeroThrust()
{
    DroneFlight flight = flightIn(S::Landing, 10.0);
    QVERIFY(!flight.touchdownStreamed(20.0)); // motors off now: the zero-thrust stream begins
    QVERIFY(!flight.touchdownStreamed(20.0 + 2.0 - kJust));
    QVERIFY(flight.touchdownStreamed(20.0 + 2.0));

    // A new landing streams anew (after a take-off from the landed spot).
    QVERIFY(flight.enter(S::Landed, 22.0).ok());
    QVERIFY(!flight.touchdownStreamed(22.0)); // not landing
    QVERIFY(flight.enter(S::TakingOff, 30.0).ok());
    QVERIFY(flight.enter(S::Landing, 31.0).ok());
    QVERIFY(!flight.touchdownStreamed(40.0));
    QVERIFY(!flight.touchdownStreamed(42.0 - kJust));
    QVERIFY(flight.touchdownStreamed(42.0));
}

void TestDroneFlight::armingWait()
{
    DroneFlight flight = flightIn(S::Ready, 10.0);
    QVERIFY(!flight.awaitingArming());
    flight.awaitArming(15.0);
    QVERIFY(flight.awaitingArming());
    QVERIFY(!flight.armingTimedOut(15.0 + 0.8 - kJust));
    QVERIFY(flight.armingTimedOut(15.0 + 0.8 + kJust));
    flight.endArmingWait();
    QVERIFY(!flight.awaitingArming());
    QVERIFY(!flight.armingTimedOut(100.0));

    // Any transition ends the wait: the take-off began, or the drone left the ground otherwise.
    flight.awaitArming(16.0);
    QVERIFY(flight.enter(S::Emergency, 16.1).ok());
    QVERIFY(!flight.awaitingArming());
    DroneFlight climbing = flightIn(S::Landed, 10.0);
    climbing.awaitArming(11.0);
    QVERIFY(climbing.enter(S::TakingOff, 11.2).ok());
    QVERIFY(!climbing.awaitingArming());
}

void TestDroneFlight::reconnectAfterRestart()
{
    DroneFlight flight = flightIn(S::Crashed, 10.0);
    QVERIFY(flight.enter(S::Idle, 20.0).ok());
    flight.scheduleReconnect(20.0);
    QVERIFY(!flight.reconnectDue(20.0 + 1.2 - kJust));
    QVERIFY(flight.reconnectDue(20.0 + 1.2));

    // A connect or an emergency stop before then: no reconnect is pending any more.
    flight.scheduleReconnect(30.0);
    QVERIFY(flight.enter(S::Emergency, 30.5).ok());
    QVERIFY(!flight.reconnectDue(40.0));
    QVERIFY(flight.enter(S::Idle, 41.0).ok());
    QVERIFY(!flight.reconnectDue(50.0));
}

void TestDroneFlight::trackingRecovery()
{
    DroneFlight flight = flightIn(S::Lost, 10.0);
    flight.recordLoss(LostCause::Mocap, 0.8, 9.99);
    QCOMPARE(flight.loss().cause, LostCause::Mocap);
    QCOMPARE(flight.loss().at, 10.0);
    QCOMPARE(flight.loss().height, 0.8);
    QVERIFY(!flight.trackedAgain(10.5, true)); // the first fresh pose
    QVERIFY(!flight.trackedAgain(10.5 + 0.3 - kJust, true));
    QVERIFY(!flight.trackedAgain(10.9, false)); // a gap: counting starts again
    QVERIFY(!flight.trackedAgain(11.0, true));
    QVERIFY(!flight.trackedAgain(11.0 + 0.3 - kJust, true));
    QVERIFY(flight.trackedAgain(11.0 + 0.3, true));
    QCOMPARE(flight.loss().freshSince, 11.0);

    // A new loss forgets the old one.
    QVERIFY(flight.enter(S::Hovering, 11.3).ok());
    QVERIFY(flight.enter(S::Lost, 12.0).ok());
    QCOMPARE(flight.loss().cause, LostCause::None);
    QCOMPARE(flight.loss().freshSince, -1.0);
    QCOMPARE(flight.loss().at, 12.0);
}

void TestDroneFlight::radioLoss()
{
    DroneFlight flight = flightIn(S::Lost, 10.0);
    const double lastAck = 9.9;
    const double height = 1.2;
    flight.recordLoss(LostCause::Radio, height, lastAck);
    QCOMPARE(flight.loss().silentSince, lastAck);

    // Taken back only if an ack arrives more than 0.1 s before the firmware's 2 s watchdog.
    QVERIFY(!flight.radioBackInTime(lastAck)); // no new ack
    QVERIFY(flight.radioBackInTime(lastAck + 1.9 - kJust));
    QVERIFY(!flight.radioBackInTime(lastAck + 1.9 + kJust));

    QVERIFY(!flight.firmwareStoppedMotors(lastAck + 1.9 - kJust));
    QVERIFY(flight.firmwareStoppedMotors(lastAck + 1.9 + kJust));

    // On the floor at the latest: watchdog, then a free fall from its height, then 0.5 s.
    const double down = lastAck + 2.0 + std::sqrt(2.0 * height / swarm::vehicle::kStandardGravity) + 0.5;
    QVERIFY(!flight.mustBeDown(down - kJust));
    QVERIFY(flight.mustBeDown(down + kJust));

    // Lost below the floor (a mocap offset): no fall time, never a negative one.
    DroneFlight low = flightIn(S::Lost, 10.0);
    low.recordLoss(LostCause::Radio, -0.05, lastAck);
    QVERIFY(!low.mustBeDown(lastAck + 2.5 - kJust));
    QVERIFY(low.mustBeDown(lastAck + 2.5 + kJust));

    // A loss is recorded only for a lost drone.
    DroneFlight hovering = flightIn(S::Hovering, 10.0);
    hovering.recordLoss(LostCause::Radio, height, lastAck);
    QCOMPARE(hovering.loss().cause, LostCause::None);
}

void TestDroneFlight::recoveryHover()
{
    DroneFlight flight = flightIn(S::Lost, 10.0);
    QVERIFY(flight.enter(S::Hovering, 20.0).ok());
    QVERIFY(!flight.recoveryHoverEnded(21.0 - kJust));
    QVERIFY(flight.recoveryHoverEnded(21.0));
    QVERIFY(!flight.recoveryHoverEnded(22.0)); // once

    // Left hovering before the hover ended: the operator or a rule decided, nothing to finish.
    DroneFlight decided = flightIn(S::Lost, 10.0);
    QVERIFY(decided.enter(S::Hovering, 20.0).ok());
    QVERIFY(decided.enter(S::Landing, 20.5).ok());
    QVERIFY(!decided.recoveryHoverEnded(21.0));
    QVERIFY(!decided.recoveryHoverEnded(25.0));

    // Hovering after a take-off is no recovery.
    DroneFlight climbed = flightIn(S::Hovering, 10.0);
    QVERIFY(!climbed.recoveryHoverEnded(100.0));

    // A new connect forgets a recovery that was pending.
    DroneFlight reconnected = flightIn(S::Lost, 10.0);
    QVERIFY(reconnected.enter(S::Hovering, 20.0).ok());
    QVERIFY(reconnected.enter(S::Emergency, 20.2).ok());
    QVERIFY(reconnected.enter(S::Connecting, 20.4).ok());
    QVERIFY(reconnected.enter(S::Ready, 20.5).ok());
    QVERIFY(reconnected.enter(S::TakingOff, 20.6).ok());
    QVERIFY(reconnected.enter(S::Hovering, 20.7).ok());
    QVERIFY(!reconnected.recoveryHoverEnded(21.0));
}

QTEST_APPLESS_MAIN(TestDroneFlight)
#include "tst_droneflight.moc"

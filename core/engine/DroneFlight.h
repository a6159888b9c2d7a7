#pragma once

#include "engine/FlightState.h"
#include "util/Result.h"

namespace swarm::engine {

/// Why a drone is Lost.
enum class LostCause {
    None,
    Mocap,
    Radio
};

/// The timers of a drone's flight, from EngineSettings and SafetySettings.
struct FlightTimeouts
{
    double connect = 5.0; ///< s, connecting -> idle after this (EngineSettings::connectTimeout)
    double disarm = 2.5;  ///< s of zero thrust after touchdown before landed (EngineSettings::disarmTime)
    double arm = 1.0;     ///< s a take-off waits for the drone to arm (EngineSettings::armTimeout)
    double restart = 1.5; ///< s from a restart to the next connect (EngineSettings::restartTime)
    double recovery =
        0.2; ///< s of fresh poses before a drone lost by mocap is flown again (SafetySettings::recoveryTime)
};

/// The flight state machine of one drone (docs/engine.md, "Flight states" has the transition
/// table): its state, since when, which transitions are legal, and the timers that decide when the
/// engine moves it on. The engine decides why a drone moves (commands, safety rules, telemetry) and
/// what it flies; this class only knows where it may go from here and how long it has waited.
class DroneFlight
{
public:
    /// A radio-lost drone is taken back only if its link answers this long before its firmware's
    /// watchdog stops the motors, so the setpoint that answers reaches the firmware in time.
    static constexpr double kFirmwareStopMargin = 0.1; ///< s
    /// commander.c COMMANDER_WDT_TIMEOUT_SHUTDOWN: the firmware stops its motors this long after
    /// the last setpoint it received.
    static constexpr double kFirmwareStopTimeout = 2.0; ///< s
    /// commander.c COMMANDER_WDT_TIMEOUT_STABILIZE: it levels out this long after the last setpoint.
    static constexpr double kFirmwareLevelTimeout = 0.5; ///< s
    /// A recovered drone hovers this long before it rejoins the formation or lands.
    static constexpr double kRecoveryHover = 1.0; ///< s

    /// What is known about the loss of a Lost drone.
    struct Loss
    {
        LostCause cause = LostCause::None;
        double at = -1.0;         ///< s, when it became lost
        double height = 0.0;      ///< m, its height then
        double silentSince = 0.0; ///< s, radio lost: its last ack before the silence
        double freshSince = -1.0; ///< s, mocap lost: fresh poses since then (-1: none)
        double downAfter = -1.0;  ///< s, radio lost: when it must be on the floor
    };

    explicit DroneFlight(const FlightTimeouts &timeouts) : m_timeouts(timeouts) {}

    FlightState state() const { return m_state; }
    /// s, when it entered its state.
    double since() const { return m_since; }

    /// Whether the state machine has a transition from `from` to `to` (staying is none).
    static bool isTransition(FlightState from, FlightState to);

    /// Moves to `to` at t. Refused, the state unchanged, when there is no such transition from
    /// the current state. Every transition ends a wait for arming and a pending reconnect;
    /// entering landing starts a new touchdown, entering lost a new loss (recordLoss), entering
    /// connecting forgets a recovery, and lost -> hovering starts the recovery hover.
    Status enter(FlightState to, double t);

    /// connecting for longer than the connect timeout.
    bool connectTimedOut(double t) const
    {
        return m_state == FlightState::Connecting && t - m_since > m_timeouts.connect;
    }

    /// Landing with its motors off: the zero-thrust stream began at the first such call; true
    /// once it has lasted the disarm time.
    bool touchdownStreamed(double t);

    /// A take-off waits for its drone on the ground to arm, from t.
    void awaitArming(double t) { m_armingSince = t; }
    void endArmingWait() { m_armingSince = -1.0; }
    bool awaitingArming() const { return m_armingSince >= 0.0; }
    /// Waiting for arming longer than the arm timeout.
    bool armingTimedOut(double t) const { return awaitingArming() && t - m_armingSince > m_timeouts.arm; }

    /// Restarted at t (idle): it connects again after the restart time.
    void scheduleReconnect(double t) { m_reconnectAt = t + m_timeouts.restart; }
    bool reconnectDue(double t) const
    {
        return m_state == FlightState::Idle && m_reconnectAt >= 0.0 && t >= m_reconnectAt;
    }

    /// The loss just entered (lost): its cause, its height and, for the radio, the last ack
    /// before the silence. No effect in any other state.
    void recordLoss(LostCause cause, double height, double lastAck);
    const Loss &loss() const { return m_loss; }
    /// Lost by mocap: a fresh pose (or none) at t; true once poses have been fresh for the
    /// recovery time without a gap.
    bool trackedAgain(double t, bool fresh);
    /// Lost by radio: its acks came back (last ack `lastAck`) early enough to fly it on.
    bool radioBackInTime(double lastAck) const;
    /// Lost by radio: its firmware has stopped (or is stopping) the motors by now.
    bool firmwareStoppedMotors(double t) const
    {
        return t - m_loss.silentSince >= kFirmwareStopTimeout - kFirmwareStopMargin;
    }
    /// Lost by radio: by now it must have fallen to the floor.
    bool mustBeDown(double t) const { return t >= m_loss.downAfter; }

    /// The recovery hover that began at lost -> hovering has lasted its time: true once, if the
    /// drone is still hovering (else the operator or a rule has decided already).
    bool recoveryHoverEnded(double t);

private:
    FlightTimeouts m_timeouts;
    FlightState m_state = FlightState::Idle;
    double m_since = 0.0;
    double m_disarmUntil = -1.0; ///< s, landing: zero thrust until then (-1: motors not off yet)
    double m_armingSince = -1.0;
    double m_reconnectAt = -1.0;
    double m_recoveredAt = -1.0; ///< s, back under control after a loss (-1: no recovery hover)
    Loss m_loss;
};

} // namespace swarm::engine

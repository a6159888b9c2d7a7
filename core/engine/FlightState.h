#pragma once

namespace swarm::engine {

/// The flight state of one drone as the engine tracks it (issue "engine"; docs/engine.md has the
/// transition diagram). Emergency and Crashed end a drone's flight: it leaves them only by a new
/// connect. Lost is the time between losing the drone's mocap or radio and knowing how that ended:
/// back under control (hovering) or down without a controlled landing (crashed).
enum class FlightState {
    Idle,        ///< configured, not yet talking to the station
    Connecting,  ///< radio link and telemetry being set up
    Ready,       ///< on the ground, link up, tracked: may take off
    TakingOff,   ///< climbing to the take-off height under the hover controller
    Hovering,    ///< holding a position under the hover controller
    InFormation, ///< flown by the formation controller (the MPC)
    Landing,     ///< descending, then motors off
    Landed,      ///< on the ground after a flight, motors off
    Emergency,   ///< motors stopped by an emergency stop (operator or safety rule)
    Lost,        ///< no mocap or no radio beyond the supervisor's timeout, still coming down
    Crashed,     ///< came down without a controlled landing: a fall, a failure, a blind descent's end
};

const char *toString(FlightState state);

/// Taking off, hovering, in formation or landing: the motors are (meant to be) spinning.
bool isAirborne(FlightState state);

/// The drone's flight, if any, ended well: it landed under control, or it never took off (idle,
/// connecting, ready). Emergency, crashed, lost and airborne states did not. A run is finished
/// only when every drone ends in such a state (docs/engine.md, "Outcomes").
bool endedWell(FlightState state);

/// Whether the operator's commands are allowed to move a drone from `from` to `to` (the safety
/// supervisor and emergency stop are not bound by this).
bool isCommandTransition(FlightState from, FlightState to);

} // namespace swarm::engine

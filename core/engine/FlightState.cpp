#include "engine/FlightState.h"

namespace swarm::engine {

const char *toString(FlightState state)
{
    switch (state) {
    case FlightState::Idle: return "idle";
    case FlightState::Connecting: return "connecting";
    case FlightState::Ready: return "ready";
    case FlightState::TakingOff: return "taking_off";
    case FlightState::Hovering: return "hovering";
    case FlightState::InFormation: return "in_formation";
    case FlightState::Landing: return "landing";
    case FlightState::Landed: return "landed";
    case FlightState::Emergency: return "emergency";
    case FlightState::Lost: return "lost";
    case FlightState::Crashed: return "crashed";
    }
    return "unknown";
}

bool isAirborne(FlightState state)
{
    return state == FlightState::TakingOff || state == FlightState::Hovering || state == FlightState::InFormation
        || state == FlightState::Landing;
}

bool endedWell(FlightState state)
{
    return state == FlightState::Landed || state == FlightState::Idle || state == FlightState::Connecting
        || state == FlightState::Ready;
}

bool isCommandTransition(FlightState from, FlightState to)
{
    using S = FlightState;
    switch (to) {
    case S::Connecting: return from == S::Idle || from == S::Landed || from == S::Emergency || from == S::Lost
        || from == S::Crashed;
    case S::TakingOff: return from == S::Ready || from == S::Landed;
    case S::InFormation: return from == S::Hovering;
    case S::Hovering: return from == S::InFormation || from == S::TakingOff;
    case S::Landing: return from == S::TakingOff || from == S::Hovering || from == S::InFormation;
    case S::Idle:
    case S::Ready:
    case S::Landed:
    case S::Emergency:
    case S::Lost:
    case S::Crashed: return false; // reached by the engine itself, not asked for
    }
    return false;
}

} // namespace swarm::engine

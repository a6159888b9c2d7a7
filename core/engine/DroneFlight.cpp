#include "engine/DroneFlight.h"

#include "vehicle/StandardGravity.h"

#include <algorithm>
#include <cmath>

namespace swarm::engine {

bool DroneFlight::isTransition(FlightState from, FlightState to)
{
    using S = FlightState;
    if (from == to)
        return false;
    // An emergency stop applies in every state (docs/engine.md, "Commands").
    if (to == S::Emergency)
        return true;
    switch (from) {
    case S::Idle: return to == S::Connecting;
    case S::Connecting: return to == S::Ready || to == S::Idle;
    case S::Ready: return to == S::TakingOff || to == S::Idle;
    case S::TakingOff:
    case S::Hovering:
    case S::InFormation:
        return (to == S::Hovering || to == S::Landing || to == S::Lost || to == S::Crashed)
            || (to == S::InFormation && from == S::Hovering);
    case S::Landing: return to == S::Landed || to == S::Lost || to == S::Crashed;
    case S::Landed: return to == S::TakingOff || to == S::Connecting || to == S::Idle;
    case S::Lost: return to == S::Hovering || to == S::Crashed || to == S::Connecting;
    case S::Emergency:
    case S::Crashed: return to == S::Connecting || to == S::Idle;
    }
    return false;
}

Status DroneFlight::enter(FlightState to, double t)
{
    if (!isTransition(m_state, to)) {
        return makeError(QStringLiteral("engine.flight"),
                         QStringLiteral("no transition %1 -> %2")
                             .arg(QLatin1String(toString(m_state)), QLatin1String(toString(to))));
    }
    const FlightState from = m_state;
    m_state = to;
    m_since = t;
    m_armingSince = -1.0;
    m_reconnectAt = -1.0;
    switch (to) {
    case FlightState::Landing: m_disarmUntil = -1.0; break;
    case FlightState::Lost:
        m_loss = Loss{};
        m_loss.at = t;
        m_recoveredAt = -1.0;
        break;
    case FlightState::Connecting: m_recoveredAt = -1.0; break;
    case FlightState::Hovering:
        if (from == FlightState::Lost)
            m_recoveredAt = t;
        break;
    default: break;
    }
    return Done{};
}

bool DroneFlight::touchdownStreamed(double t)
{
    if (m_state != FlightState::Landing)
        return false;
    if (m_disarmUntil < 0.0) {
        m_disarmUntil = t + m_timeouts.disarm;
        return false;
    }
    return t >= m_disarmUntil;
}

void DroneFlight::recordLoss(LostCause cause, double height, double lastAck)
{
    if (m_state != FlightState::Lost)
        return;
    m_loss.cause = cause;
    m_loss.height = height;
    m_loss.silentSince = lastAck;
    // The firmware's watchdog, then the fall from its height, then half a second to settle.
    m_loss.downAfter =
        lastAck + kFirmwareStopTimeout + std::sqrt(2.0 * std::max(0.0, height) / vehicle::kStandardGravity) + 0.5;
}

bool DroneFlight::trackedAgain(double t, bool fresh)
{
    if (!fresh) {
        m_loss.freshSince = -1.0;
        return false;
    }
    if (m_loss.freshSince < 0.0)
        m_loss.freshSince = t;
    return t - m_loss.freshSince >= m_timeouts.recovery - 1e-9;
}

bool DroneFlight::radioBackInTime(double lastAck) const
{
    return lastAck > m_loss.silentSince && lastAck - m_loss.silentSince < kFirmwareStopTimeout - kFirmwareStopMargin;
}

bool DroneFlight::recoveryHoverEnded(double t)
{
    if (m_recoveredAt < 0.0 || t - m_recoveredAt < kRecoveryHover)
        return false;
    m_recoveredAt = -1.0;
    return m_state == FlightState::Hovering;
}

} // namespace swarm::engine

#include "engine/FlightFailureDetector.h"

#include <cmath>
#include <numbers>

namespace swarm::engine {

const char *eventKind(FlightFailure::Kind kind)
{
    return kind == FlightFailure::Kind::TakeOffFailed ? "safety.take_off_failed" : "safety.drone_failure";
}

bool FlightFailureDetector::heldFor(bool condition, double t, double duration, double &since)
{
    if (!condition) {
        since = -1.0;
        return false;
    }
    if (since < 0.0)
        since = t;
    return t - since >= duration - 1e-9;
}

void FlightFailureDetector::reset()
{
    m_fallingSince = m_floorSince = m_tiltSince = m_altitudeSince = -1.0;
}

std::optional<FlightFailure> FlightFailureDetector::check(double t, const FlightCheckInput &in)
{
    using Kind = FlightFailure::Kind;
    const SafetySettings &s = *m_s;
    const double thrustShare = in.hoverForce > 0.0 ? in.commandedForce / in.hoverForce : 0.0;
    const auto percent = [](double share) { return QStringLiteral("%1 %").arg(100.0 * share, 0, 'f', 0); };

    // A take-off that does not climb: a locked firmware (after an emergency stop), a dead motor,
    // a drone tied down. Motors spinning up on the floor would be the worst place to wait.
    if (in.state == FlightState::TakingOff) {
        const double climbed = in.position.z() - in.takeOffHeight;
        if (t - in.stateSince >= s.takeOffCheckTime && climbed < s.takeOffMinClimb) {
            return FlightFailure{Kind::TakeOffFailed,
                QStringLiteral("climbed %1 m in %2 s after its take-off command (at least %3 m expected) under %4 of its "
                               "hover thrust; motors stopped (a locked firmware after an emergency stop needs a restart; "
                               "else check the motors and propellers)")
                    .arg(climbed, 0, 'f', 2).arg(t - in.stateSince, 0, 'f', 1).arg(s.takeOffMinClimb).arg(percent(thrustShare))};
        }
    }
    if (heldFor(in.velocity.z() < -s.fallSpeed, t, s.fallTime, m_fallingSince)) {
        return FlightFailure{Kind::Falling, QStringLiteral("falling at %1 m/s (limit %2 m/s) at z = %3 m under %4 of its hover thrust")
                                                .arg(-in.velocity.z(), 0, 'f', 2).arg(s.fallSpeed).arg(in.position.z(), 0, 'f', 2)
                                                .arg(percent(thrustShare))};
    }
    const bool tilted = in.tilt > s.tumbleTilt;
    if (heldFor(tilted, t, s.tumbleTime, m_tiltSince)) {
        return FlightFailure{Kind::Tumbled, QStringLiteral("tilted %1 degrees (limit %2) for %3 s: tumbling")
                                                .arg(in.tilt * 180.0 / std::numbers::pi, 0, 'f', 0)
                                                .arg(s.tumbleTilt * 180.0 / std::numbers::pi, 0, 'f', 0).arg(s.tumbleTime)};
    }
    // Hovering and in formation the drone is meant to be well above the floor; the take-off and
    // the landing pass near it on purpose.
    const bool holding = in.state == FlightState::Hovering || in.state == FlightState::InFormation;
    const bool onTheFloor = holding && in.position.z() < s.floorHeight && thrustShare >= s.floorThrustRatio;
    if (heldFor(onTheFloor, t, s.floorTime, m_floorSince)) {
        return FlightFailure{Kind::OnTheFloor, QStringLiteral("on the floor (z = %1 m) for %2 s under %3 of its hover thrust")
                                                   .arg(in.position.z(), 0, 'f', 2).arg(s.floorTime).arg(percent(thrustShare))};
    }
    const double altitudeError = in.position.z() - in.referenceHeight;
    if (heldFor(holding && std::abs(altitudeError) > s.altitudeErrorBound, t, s.altitudeErrorTime, m_altitudeSince)) {
        return FlightFailure{Kind::AltitudeError, QStringLiteral("%1 m %2 its reference height for %3 s (limit %4 m) under %5 of its hover thrust")
                                                      .arg(std::abs(altitudeError), 0, 'f', 2)
                                                      .arg(altitudeError > 0.0 ? QStringLiteral("above") : QStringLiteral("below"))
                                                      .arg(s.altitudeErrorTime).arg(s.altitudeErrorBound).arg(percent(thrustShare))};
    }
    return std::nullopt;
}

} // namespace swarm::engine

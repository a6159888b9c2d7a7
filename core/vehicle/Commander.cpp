#include "vehicle/Commander.h"

namespace swarm::vehicle {

const char *toString(SupervisorState state)
{
    switch (state) {
    case SupervisorState::PreFlight:
        return "pre-flight";
    case SupervisorState::Flying:
        return "flying";
    case SupervisorState::WarningLevelOut:
        return "warning: level out";
    case SupervisorState::Locked:
        return "locked";
    }
    return "?";
}

Commander::Commander(FirmwareVersion version) : m_traits(traitsOf(version)) {}

void Commander::submitRpyt(const RpytCommand &command, double t)
{
    if (m_state == SupervisorState::Locked)
        return;
    // crtp_commander_rpyt.c: thrust stays 0 until one packet with thrust exactly 0 arrives.
    if (m_thrustLocked && command.thrust == 0)
        m_thrustLocked = false;
    std::uint16_t thrust = m_thrustLocked ? 0 : command.thrust;
    if (thrust < kMinThrust)
        thrust = 0;
    if (thrust > kMaxThrust)
        thrust = kMaxThrust;

    m_setpoint.rollDeg = command.rollDeg;
    m_setpoint.pitchDeg = command.pitchDeg; // passed through: the legacy frame is pitch-inverted
    m_setpoint.yawRateDegPerS = -command.yawRateDegPerS; // "legacy rate input is inverted"
    m_setpoint.thrust = thrust;
    m_lastSetpointTime = t;
    if (thrust > 0) {
        m_lastThrustTime = t;
        m_state = SupervisorState::Flying;
    } else if (t - m_lastThrustTime > kFlyingHysteresis) {
        m_state = SupervisorState::PreFlight;
    } else {
        m_state = SupervisorState::Flying;
    }
}

void Commander::submitStop(double t)
{
    if (m_state == SupervisorState::Locked)
        return;
    m_setpoint = AttitudeSetpoint{};
    m_lastSetpointTime = t;
}

void Commander::emergencyStop()
{
    m_state = SupervisorState::Locked;
    m_setpoint = AttitudeSetpoint{};
}

AttitudeSetpoint Commander::setpointAt(double t)
{
    if (m_state == SupervisorState::Locked || m_lastSetpointTime < 0.0)
        return {};
    const double age = t - m_lastSetpointTime;
    if (m_traits.timeoutLocks) {
        // supervisor.c: timeouts matter only while flying (nonzero thrust within 2 s).
        const bool flying = m_state == SupervisorState::Flying || m_state == SupervisorState::WarningLevelOut;
        if (!flying)
            return m_setpoint;
        if (age > kShutdownTimeout) {
            m_state = SupervisorState::Locked;
            m_setpoint = AttitudeSetpoint{};
            return {};
        }
        if (age > kLevelOutTimeout) {
            m_state = SupervisorState::WarningLevelOut;
            return {0.0, 0.0, 0.0, m_setpoint.thrust};
        }
        return m_setpoint;
    }
    // commander.c before 2023.06: level out at 500 ms (and re-arm the thrust lock), cut the motors
    // at 2 s without latching.
    if (age > kShutdownTimeout)
        return {};
    if (age > kLevelOutTimeout) {
        if (m_traits.timeoutRearmsThrustLock)
            m_thrustLocked = true;
        return {0.0, 0.0, 0.0, m_setpoint.thrust};
    }
    return m_setpoint;
}

} // namespace swarm::vehicle

#include "vehicle/Commander.h"

namespace swarm::vehicle {

Commander::Commander(FirmwareVersion version) : m_traits(traitsOf(version)) {}

void Commander::submitRpyt(const RpytCommand &command, double t)
{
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
}

void Commander::submitStop(double t)
{
    m_setpoint = AttitudeSetpoint{};
    m_lastSetpointTime = t;
}

AttitudeSetpoint Commander::setpointAt(double t)
{
    if (m_lastSetpointTime < 0.0)
        return {};
    if (m_traits.timeoutLocks)
        return m_setpoint; // supervisor.c judges the age (Supervisor)
    const double age = t - m_lastSetpointTime;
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

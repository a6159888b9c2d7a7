#include "vehicle/AttitudeController.h"

#include <algorithm>
#include <cmath>

namespace swarm::vehicle {

namespace {
std::int16_t saturateInt16(double value)
{
    return static_cast<std::int16_t>(std::clamp(value, -32767.0, 32767.0));
}
double wrapDegrees(double angle)
{
    return std::remainder(angle, 360.0);
}
} // namespace

AttitudeGains AttitudeGains::firmwareDefaults()
{
    AttitudeGains gains;
    gains.yawRate.kp = 120;
    return gains;
}

AttitudeController::AttitudeController(const AttitudeGains &gains)
    : m_gains(gains), m_roll(gains.roll), m_pitch(gains.pitch), m_yaw(gains.yaw, true),
      m_rollRate(gains.rollRate), m_pitchRate(gains.pitchRate), m_yawRate(gains.yawRate)
{
}

ControlOutput AttitudeController::update(const AttitudeSetpoint &setpoint,
    const AttitudeEstimate &estimate, double dt)
{
    if (setpoint.thrust <= 0.0) {
        reset(estimate.yawDeg);
        return {};
    }
    m_yawSetpointDeg = wrapDegrees(m_yawSetpointDeg + setpoint.yawRateDegPerS * dt);

    const double rollRateDesired = m_roll.update(setpoint.rollDeg - estimate.rollDeg, estimate.rollDeg, dt);
    const double pitchRateDesired =
        m_pitch.update(setpoint.pitchDeg - estimate.pitchDeg, estimate.pitchDeg, dt);
    const double yawRateDesired =
        m_yaw.update(wrapDegrees(m_yawSetpointDeg - estimate.yawDeg), estimate.yawDeg, dt);

    const double pitchRateMeasured = -estimate.gyroY; // legacy frame: pitch inverted
    ControlOutput out;
    out.roll = saturateInt16(m_rollRate.update(rollRateDesired - estimate.gyroX, estimate.gyroX, dt));
    out.pitch = saturateInt16(
        m_pitchRate.update(pitchRateDesired - pitchRateMeasured, pitchRateMeasured, dt));
    out.yaw = static_cast<std::int16_t>(
        -saturateInt16(m_yawRate.update(yawRateDesired - estimate.gyroZ, estimate.gyroZ, dt)));
    out.thrust = setpoint.thrust;
    return out;
}

void AttitudeController::reset(double currentYawDeg)
{
    for (Pid *pid : {&m_roll, &m_pitch, &m_yaw, &m_rollRate, &m_pitchRate, &m_yawRate})
        pid->reset();
    m_yawSetpointDeg = currentYawDeg;
}

} // namespace swarm::vehicle

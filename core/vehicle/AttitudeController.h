#pragma once

#include "vehicle/Pid.h"

#include <cstdint>

namespace swarm::vehicle {

/// Gains of the onboard cascade, angle PID -> rate PID (thesis §5.1, table 2).
struct AttitudeGains
{
    PidGains roll{6, 3, 0, 20};
    PidGains pitch{6, 3, 0, 20};
    PidGains yaw{6, 1, 0.35, 360};
    PidGains rollRate{250, 500, 2.5, 33.3};
    PidGains pitchRate{250, 500, 2.5, 33.3};
    /// Thesis table 2 gives kp 70; firmware platform_defaults_cf2.h has 120 since 2018.
    PidGains yawRate{70, 16.7, 0, 166.7};

    static AttitudeGains thesisTable2() { return {}; }
    static AttitudeGains firmwareDefaults();
};

/// Attitude setpoint in the firmware's legacy frame (stabilizer_types.h): degrees, pitch
/// inverted (positive = nose up), yaw rate counter-clockwise positive (after the RPYT decoder's
/// negation).
struct AttitudeSetpoint
{
    double rollDeg = 0.0;
    double pitchDeg = 0.0;
    double yawRateDegPerS = 0.0;
    double thrust = 0.0; ///< 16-bit command units
};

/// The estimator's output in the same legacy frame, and the gyro in the body frame (deg/s).
struct AttitudeEstimate
{
    double rollDeg = 0.0;
    double pitchDeg = 0.0; ///< legacy: positive = nose up
    double yawDeg = 0.0;
    double gyroX = 0.0, gyroY = 0.0, gyroZ = 0.0; ///< body rates, x forward y left z up
    /// Accelerometer, body frame [g]: the specific force (thrust and contact, not gravity) over g,
    /// so 1 on z at rest level. The supervisor's tumble check reads it.
    double accX = 0.0, accY = 0.0, accZ = 1.0;
};

/// The controller's output to the mixer (control_t): int16 torque commands and the thrust.
/// yaw is already negated, as controller_pid.c does before power distribution.
struct ControlOutput
{
    std::int16_t roll = 0;
    std::int16_t pitch = 0;
    std::int16_t yaw = 0;
    double thrust = 0.0;
};

/// controller_pid.c + attitude_pid_controller.c at ATTITUDE_RATE (500 Hz): yaw in rate mode is
/// integrated into a yaw setpoint; the angle loops output rate setpoints; the rate loops run on
/// (gyro.x, -gyro.y, gyro.z) because the legacy frame inverts pitch.
class AttitudeController
{
public:
    explicit AttitudeController(const AttitudeGains &gains = {});

    ControlOutput update(const AttitudeSetpoint &setpoint, const AttitudeEstimate &estimate, double dt);
    /// Zero thrust: every PID is reset and the yaw setpoint follows the current yaw.
    void reset(double currentYawDeg);

    double yawSetpointDeg() const { return m_yawSetpointDeg; }
    const AttitudeGains &gains() const { return m_gains; }

private:
    AttitudeGains m_gains;
    Pid m_roll, m_pitch, m_yaw, m_rollRate, m_pitchRate, m_yawRate;
    double m_yawSetpointDeg = 0.0;
};

} // namespace swarm::vehicle

#pragma once

namespace swarm::vehicle {

struct PidGains
{
    double kp = 0.0;
    double ki = 0.0;
    double kd = 0.0;
    double integralLimit = 5000.0; ///< bound on the integral state (the integral of e dt)
};

/// The firmware PID (src/utils/src/pid.c): the integral state is clamped to +-integralLimit before
/// ki multiplies it, and the derivative acts on the measurement, so setpoint steps cause no
/// derivative kick.
class Pid
{
public:
    Pid() = default;
    /// wrapDegrees: the measurement is an angle in degrees whose differences wrap at +-180
    /// (the yaw-angle PID).
    explicit Pid(const PidGains &gains, bool wrapDegrees = false)
        : m_gains(gains), m_wrapDegrees(wrapDegrees)
    {
    }

    /// One update with the error already formed (the caller wraps angles), the measurement for the
    /// derivative, and the period dt [s].
    double update(double error, double measurement, double dt);
    void reset();

    const PidGains &gains() const { return m_gains; }
    double integral() const { return m_integral; }

private:
    PidGains m_gains;
    bool m_wrapDegrees = false;
    double m_integral = 0.0;
    double m_previousMeasurement = 0.0;
    bool m_hasPrevious = false;
};

} // namespace swarm::vehicle

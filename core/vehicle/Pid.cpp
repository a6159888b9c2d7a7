#include "vehicle/Pid.h"

#include <algorithm>
#include <cmath>

namespace swarm::vehicle {

double Pid::update(double error, double measurement, double dt)
{
    m_integral = std::clamp(m_integral + error * dt, -m_gains.integralLimit, m_gains.integralLimit);
    double change = measurement - m_previousMeasurement;
    if (m_wrapDegrees)
        change = std::remainder(change, 360.0);
    const double derivative = m_hasPrevious ? -change / dt : 0.0;
    m_previousMeasurement = measurement;
    m_hasPrevious = true;
    return m_gains.kp * error + m_gains.ki * m_integral + m_gains.kd * derivative;
}

void Pid::reset()
{
    m_integral = 0.0;
    m_hasPrevious = false;
    m_previousMeasurement = 0.0;
}

} // namespace swarm::vehicle

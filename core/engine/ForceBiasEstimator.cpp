#include "engine/ForceBiasEstimator.h"

#include <algorithm>

namespace swarm::engine {

ForceBiasEstimator::ForceBiasEstimator(double mass, const Eigen::Vector3d &gain, double limit, double radius,
    double settledSpeed, double settledRadius)
    : m_mass(mass), m_gain(gain), m_limit(limit), m_radius(radius), m_settledSpeed(settledSpeed),
      m_settledRadius(std::max(settledRadius, radius))
{
}

Eigen::Vector3d ForceBiasEstimator::update(const Eigen::Vector3d &error, const Eigen::Vector3d &velocityError, double dt)
{
    // Near the slot the error is the bias. Farther out it is the bias only once the drone has
    // stopped: a drone held 19 cm above its slot by an uncompensated thrust gain never comes
    // within `radius` by itself, so a radius alone would never start the integral.
    const double distance = error.norm();
    const bool settled = velocityError.norm() < m_settledSpeed && distance < m_settledRadius;
    if (distance < m_radius || settled)
        m_integral += error * dt;
    Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 3; ++axis) {
        if (m_gain[axis] <= 0.0)
            continue; // this axis is off
        acceleration[axis] = std::clamp(m_gain[axis] * m_integral[axis], -m_limit, m_limit);
        m_integral[axis] = acceleration[axis] / m_gain[axis]; // anti-windup: stay where the clamp is
    }
    return m_mass * acceleration;
}

} // namespace swarm::engine

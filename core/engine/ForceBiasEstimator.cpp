#include "engine/ForceBiasEstimator.h"

#include <algorithm>

namespace swarm::engine {

ForceBiasEstimator::ForceBiasEstimator(double mass, const Eigen::Vector3d &gain, double limit, double radius)
    : m_mass(mass), m_gain(gain), m_limit(limit), m_radius(radius)
{
}

Eigen::Vector3d ForceBiasEstimator::update(const Eigen::Vector3d &error, double dt)
{
    if (error.norm() < m_radius)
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

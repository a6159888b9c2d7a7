#include "control/HoverPidController.h"

namespace swarm::control {

namespace {
constexpr double kGravity = 9.81;
}

HoverPidController::HoverPidController(double mass, const Gains &gains) : m_mass(mass), m_gains(gains) {}

Eigen::Vector3d HoverPidController::update(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity,
    const Eigen::Vector3d &targetPosition, const Eigen::Vector3d &targetVelocity, double dt)
{
    const Eigen::Vector3d error = targetPosition - position;
    if (error.norm() < m_gains.integralRadius) {
        m_integral = (m_integral + error * dt)
                         .cwiseMax(-m_gains.integralLimit)
                         .cwiseMin(m_gains.integralLimit);
    }
    const Eigen::Vector3d acceleration = m_gains.kp.cwiseProduct(error)
        + m_gains.kd.cwiseProduct(targetVelocity - velocity) + m_gains.ki.cwiseProduct(m_integral);
    return m_mass * (acceleration + Eigen::Vector3d(0, 0, kGravity));
}

} // namespace swarm::control

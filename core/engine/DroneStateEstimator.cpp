#include "engine/DroneStateEstimator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swarm::engine {

DroneStateEstimator::DroneStateEstimator(double alpha, double beta) : m_alpha(alpha), m_beta(beta) {}

double DroneStateEstimator::yawOf(const Eigen::Quaterniond &q)
{
    // Z component of the z-y-x Euler angles of R_WB = Rz(psi) Ry(theta) Rx(phi).
    return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

double DroneStateEstimator::tiltOf(const Eigen::Quaterniond &q)
{
    // The body z axis in the world is the third column of R_WB; its z component is cos(tilt).
    const Eigen::Quaterniond n = q.normalized();
    const double cosTilt = 1.0 - 2.0 * (n.x() * n.x() + n.y() * n.y());
    return std::acos(std::clamp(cosTilt, -1.0, 1.0));
}

void DroneStateEstimator::update(const mocap::RigidBodyPose &pose, double captureTime)
{
    if (!pose.tracked || captureTime <= m_estimate.captureTime)
        return;
    m_estimate.yaw = yawOf(pose.orientation);
    m_estimate.tilt = tiltOf(pose.orientation);
    if (!m_estimate.valid) {
        m_estimate.position = pose.position;
        m_estimate.velocity.setZero();
    } else if (const double gap = captureTime - m_estimate.captureTime; gap > kGapRestart) {
        m_estimate.velocity = (pose.position - m_estimate.position) / gap;
        m_estimate.position = pose.position;
    } else {
        const double dt = captureTime - m_estimate.captureTime;
        const Eigen::Vector3d predicted = m_estimate.position + dt * m_estimate.velocity;
        const Eigen::Vector3d residual = pose.position - predicted;
        m_estimate.position = predicted + m_alpha * residual;
        m_estimate.velocity += (m_beta / dt) * residual;
    }
    m_estimate.captureTime = captureTime;
    m_estimate.valid = true;
}

double DroneStateEstimator::age(double now) const
{
    return m_estimate.valid ? now - m_estimate.captureTime : std::numeric_limits<double>::infinity();
}

} // namespace swarm::engine

#pragma once

#include <Eigen/Core>

#include <cmath>

namespace swarm::formation {

/// Rotation about the world z axis (z up, so a positive yaw turns x towards y, counter-clockwise
/// seen from above; the thesis writes z down, where the same turn has the opposite sign). Cosine
/// and sine are computed once, so a tick rotates every slot without further trigonometry.
class YawRotation
{
public:
    explicit YawRotation(double yaw) : m_cos(std::cos(yaw)), m_sin(std::sin(yaw)) {}

    Eigen::Vector3d apply(const Eigen::Vector3d &v) const
    {
        return {m_cos * v.x() - m_sin * v.y(), m_sin * v.x() + m_cos * v.y(), v.z()};
    }

    /// Velocity of a point rigidly attached at world offset `offset` while the frame turns at
    /// `yawRate` [rad/s]: yawRate * e_z x offset.
    static Eigen::Vector3d turnVelocity(double yawRate, const Eigen::Vector3d &offset)
    {
        return {-yawRate * offset.y(), yawRate * offset.x(), 0.0};
    }

private:
    double m_cos;
    double m_sin;
};

} // namespace swarm::formation

#pragma once

#include <Eigen/Core>

namespace swarm::formation {

/// Where the mission wants the formation's reference point at this tick (world frame, z up, SI).
/// What "reference point" means depends on the taxonomy: the leader, the swarm's centroid or a
/// virtual point (see each ReferenceGenerator). The slot offsets are turned by `yaw`.
struct MissionReference
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< [m]
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); ///< [m/s]
    double yaw = 0.0;                                   ///< [rad] formation heading about z
    double yawRate = 0.0;                               ///< [rad/s]

    static MissionReference hover(const Eigen::Vector3d &position, double yaw = 0.0)
    {
        MissionReference reference;
        reference.position = position;
        reference.yaw = yaw;
        return reference;
    }
};

} // namespace swarm::formation

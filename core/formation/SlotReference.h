#pragma once

#include <Eigen/Core>

namespace swarm::formation {

/// The reference one drone tracks at this tick (world frame, z up, SI): the controller's target.
struct SlotReference
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< [m]
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); ///< [m/s] feed-forward
};

} // namespace swarm::formation

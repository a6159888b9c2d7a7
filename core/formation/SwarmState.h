#pragma once

#include <Eigen/Core>

#include <span>

namespace swarm::formation {

/// The measured state of one drone as the formation layer needs it (world frame, z up, SI).
struct DroneState
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< [m]
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); ///< [m/s]
    double yaw = 0.0;                                   ///< [rad]
};

/// The measured swarm, one entry per drone, indexed like the formation's drones. A view: the engine
/// owns the storage, so a tick copies nothing.
using SwarmState = std::span<const DroneState>;

} // namespace swarm::formation

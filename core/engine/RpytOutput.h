#pragma once

#include "radio/CrtpMessages.h"
#include "vehicle/ThrustMap.h"

#include <Eigen/Core>

namespace swarm::engine {

/// The RPYT setpoint that makes a drone at 'yaw' apply 'force' [N, world, gravity compensation
/// included] and turn at 'yawRate' [rad/s]: thesis §5.2 through control::attitudeForForce, then
/// the on-wire conventions of control::toRpyt.
crtp::RpytSetpoint rpytForForce(const Eigen::Vector3d &force, double yaw, double yawRate, double maxTilt,
    const vehicle::ThrustMap &thrustMap);

} // namespace swarm::engine

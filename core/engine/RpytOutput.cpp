#include "engine/RpytOutput.h"

#include "control/ForceToAttitude.h"

namespace swarm::engine {

crtp::RpytSetpoint rpytForForce(const Eigen::Vector3d &force, double yaw, double yawRate, double maxTilt,
    const vehicle::ThrustMap &thrustMap)
{
    const control::RpytValues v = control::toRpyt(control::attitudeForForce(force, yaw), yawRate, maxTilt, thrustMap);
    return {v.rollDeg, v.pitchDeg, v.yawRateDegPerS, v.thrust};
}

} // namespace swarm::engine

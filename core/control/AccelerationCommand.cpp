#include "control/AccelerationCommand.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarm::control {

Eigen::Vector3d AccelerationCommand::saturate(const Eigen::Vector3d &acceleration) const
{
    Eigen::Vector3d a = acceleration;
    const double horizontalLimit = gravity * std::tan(maxTilt);
    const double horizontal = a.head<2>().norm();
    if (horizontal > horizontalLimit)
        a.head<2>() *= horizontalLimit / horizontal;
    const double verticalLimit = kVerticalLimit * gravity;
    a.z() = std::clamp(a.z(), -verticalLimit, verticalLimit);
    return a;
}

ControlCommand AccelerationCommand::command(const Eigen::Vector3d &acceleration, double yawRate) const
{
    ControlCommand out;
    out.force = mass * (saturate(acceleration) + Eigen::Vector3d(0.0, 0.0, gravity));
    out.yawRate = yawRate;
    out.valid = true;
    return out;
}

double yawRateTowards(double yaw, double referenceYaw, double gain)
{
    return gain * std::remainder(referenceYaw - yaw, 2.0 * std::numbers::pi);
}

} // namespace swarm::control

#include "control/ForceToAttitude.h"

#include <algorithm>
#include <cmath>

namespace swarm::control {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
}

Attitude attitudeForForce(const Eigen::Vector3d &force, double yaw)
{
    const double c = std::cos(yaw), s = std::sin(yaw);
    const Eigen::Vector3d f(c * force.x() + s * force.y(), -s * force.x() + c * force.y(), force.z());
    Attitude a;
    a.thrust = f.norm();
    if (a.thrust <= 0.0)
        return a;
    a.pitch = std::atan2(f.x(), f.z());
    a.roll = std::atan2(-f.y(), std::hypot(f.x(), f.z()));
    return a;
}

Eigen::Vector3d forceForAttitude(const Attitude &attitude, double yaw)
{
    const double cr = std::cos(attitude.roll), sr = std::sin(attitude.roll);
    const double cp = std::cos(attitude.pitch), sp = std::sin(attitude.pitch);
    const Eigen::Vector3d body(cr * sp, -sr, cr * cp);
    const double c = std::cos(yaw), s = std::sin(yaw);
    return attitude.thrust * Eigen::Vector3d(c * body.x() - s * body.y(), s * body.x() + c * body.y(), body.z());
}

RpytValues toRpyt(const Attitude &attitude, double yawRate, double maxTilt, const vehicle::ThrustMap &thrustMap)
{
    double roll = attitude.roll, pitch = attitude.pitch;
    // tan(tilt)^2 = tan(roll)^2 / cos(pitch)^2 + tan(pitch)^2 for small angles ~ roll^2 + pitch^2;
    // scale both so the combined tilt stays within maxTilt.
    const double tilt = std::hypot(roll, pitch);
    if (tilt > maxTilt) {
        roll *= maxTilt / tilt;
        pitch *= maxTilt / tilt;
    }
    RpytValues v;
    v.rollDeg = static_cast<float>(roll * kRadToDeg);
    v.pitchDeg = static_cast<float>(-pitch * kRadToDeg);
    v.yawRateDegPerS = static_cast<float>(-yawRate * kRadToDeg);
    v.thrust = static_cast<std::uint16_t>(std::lround(thrustMap.commandForThrust(std::max(0.0, attitude.thrust) / 4.0)));
    return v;
}

} // namespace swarm::control

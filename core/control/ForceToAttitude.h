#pragma once

#include "vehicle/ThrustMap.h"

#include <Eigen/Core>

#include <cstdint>

namespace swarm::control {

/// Roll, pitch and collective thrust that point the body z axis along a force, for a given yaw
/// (thesis §5.2, redone for the z-up frame). With R_WB = Rz(psi) Ry(theta) Rx(phi), the body z
/// axis is Rz(psi) (cos phi sin theta, -sin phi, cos phi cos theta); rotating the force back by
/// -psi gives f' and
///   F = |f'|,  theta = atan2(f'_x, f'_z),  phi = atan2(-f'_y, sqrt(f'_x^2 + f'_z^2)).
/// (The thesis, z down, writes theta = atan(f'_x / f'_z) and phi = atan(-f'_y cos theta / f'_z).)
struct Attitude
{
    double roll = 0.0;   ///< rad
    double pitch = 0.0;  ///< rad
    double thrust = 0.0; ///< N, collective, >= 0
};

Attitude attitudeForForce(const Eigen::Vector3d &force, double yaw);
/// The forward model: the world force of a collective thrust at an attitude.
Eigen::Vector3d forceForAttitude(const Attitude &attitude, double yaw);

/// The RPYT values that go on the wire for an attitude (firmware crtp_commander_rpyt.c, cflib
/// commander.py): roll in degrees as is, pitch negated (the firmware's legacy frame is
/// pitch-inverted), yaw rate negated (the RPYT decoder inverts it), thrust through the inverse
/// thrust map of the firmware version.
struct RpytValues
{
    float rollDeg = 0.0f;
    float pitchDeg = 0.0f;
    float yawRateDegPerS = 0.0f;
    std::uint16_t thrust = 0;
};

/// maxTilt [rad] saturates roll and pitch together (the combined tilt, as the thesis' input
/// constraint on fx^2 + fy^2 does), keeping the direction of the horizontal force.
RpytValues toRpyt(const Attitude &attitude, double yawRate, double maxTilt, const vehicle::ThrustMap &thrustMap);

} // namespace swarm::control

#pragma once

#include "vehicle/AttitudeController.h"
#include "vehicle/VehicleParameters.h"

#include <array>
#include <cstdint>

namespace swarm::vehicle {

using MotorCommands = std::array<std::uint16_t, 4>; ///< M1..M4, 16-bit

/// Legacy power distribution (power_distribution_quadrotor.c powerDistributionLegacy, thesis
/// table 3), as the PID controller uses it. Cross, with r = roll/2 and p = pitch/2 truncated:
///   m1 = T - r + p + y, m2 = T - r - p - y, m3 = T + r - p + y, m4 = T + r + p - y.
/// Plus: m1 = T + pitch + yaw, m2 = T - roll - yaw, m3 = T - pitch + yaw, m4 = T + roll - yaw.
/// Returns the unsaturated values so tests can check the table itself.
std::array<std::int32_t, 4> mixLegacy(const ControlOutput &control, MotorConfiguration configuration);

/// Saturation to 0..65535. capKeepsTorque (firmware since 2022-11): an overload is subtracted
/// from all four motors, keeping the differential torque; otherwise each is clamped alone.
MotorCommands capMotorCommands(const std::array<std::int32_t, 4> &raw, bool capKeepsTorque);

} // namespace swarm::vehicle

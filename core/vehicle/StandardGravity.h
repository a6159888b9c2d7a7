#pragma once

namespace swarm::vehicle {

/// g [m/s^2], the value the thesis and the Crazyflie firmware use (GRAVITY_MAGNITUDE 9.81).
inline constexpr double kStandardGravity = 9.81;

} // namespace swarm::vehicle

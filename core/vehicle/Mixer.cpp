#include "vehicle/Mixer.h"

#include <algorithm>

namespace swarm::vehicle {

std::array<std::int32_t, 4> mixLegacy(const ControlOutput &control, MotorConfiguration configuration)
{
    const auto thrust = static_cast<std::int32_t>(control.thrust);
    const std::int32_t yaw = control.yaw;
    if (configuration == MotorConfiguration::Cross) {
        const std::int32_t r = control.roll / 2;
        const std::int32_t p = control.pitch / 2;
        return {thrust - r + p + yaw, thrust - r - p - yaw, thrust + r - p + yaw, thrust + r + p - yaw};
    }
    const std::int32_t roll = control.roll;
    const std::int32_t pitch = control.pitch;
    return {thrust + pitch + yaw, thrust - roll - yaw, thrust - pitch + yaw, thrust + roll - yaw};
}

MotorCommands capMotorCommands(const std::array<std::int32_t, 4> &raw, bool capKeepsTorque)
{
    constexpr std::int32_t kMax = 65535;
    std::int32_t excess = 0;
    if (capKeepsTorque)
        excess = std::max(0, *std::max_element(raw.begin(), raw.end()) - kMax);
    MotorCommands out{};
    for (std::size_t i = 0; i < raw.size(); ++i)
        out[i] = static_cast<std::uint16_t>(std::clamp(raw[i] - excess, 0, kMax));
    return out;
}

} // namespace swarm::vehicle

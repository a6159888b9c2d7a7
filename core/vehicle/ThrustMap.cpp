#include "vehicle/ThrustMap.h"

#include "vehicle/StandardGravity.h"

#include <algorithm>
#include <cmath>

namespace swarm::vehicle {

namespace {
constexpr double kFullScale = 65535.0;
constexpr double kPwmSteps = 255.0; // 8-bit motor timer
} // namespace

ThrustMap::ThrustMap(const VehicleParameters &parameters, FirmwareVersion version)
    : m_p(parameters), m_version(version), m_traits(traitsOf(version))
{
}

double ThrustMap::foersterThrust(double command) const
{
    return (m_p.thrustA2 * command + m_p.thrustA1) * command + m_p.thrustA0;
}

double ThrustMap::foersterCommandForThrust(double thrust) const
{
    if (thrust <= m_p.thrustA0)
        return 0.0;
    const double a = m_p.thrustA2, b = m_p.thrustA1, c = m_p.thrustA0 - thrust;
    return (-b + std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
}

double ThrustMap::rotorThrust(double rotorSpeed) const
{
    if (rotorSpeed <= 0.0)
        return 0.0;
    if (rotorSpeed < m_p.speedB0) {
        const double ratio = rotorSpeed / m_p.speedB0;
        return m_p.thrustA0 * ratio * ratio;
    }
    return foersterThrust((rotorSpeed - m_p.speedB0) / m_p.speedB1);
}

double ThrustMap::steadyRotorSpeed(double duty, double supplyVoltage) const
{
    if (duty <= 0.0 || supplyVoltage <= 0.0)
        return 0.0;
    const double equivalentCommand = std::min(duty, 1.0) * kFullScale * supplyVoltage / m_p.mapVoltage;
    return m_p.speedB1 * equivalentCommand + m_p.speedB0;
}

double ThrustMap::dutyForThrust(double thrust, double supplyVoltage) const
{
    if (thrust <= 0.0 || supplyVoltage <= 0.0)
        return 0.0;
    const double command = foersterCommandForThrust(thrust);
    return std::clamp(command / kFullScale * m_p.mapVoltage / supplyVoltage, 0.0, 1.0);
}

double ThrustMap::thrustForCommand(double command) const
{
    command = std::clamp(command, 0.0, kFullScale);
    switch (m_traits.thrustMeaning) {
    case ThrustMeaning::RawDuty:
        return command > 0.0 ? foersterThrust(command) : 0.0;
    case ThrustMeaning::TotalSixtyGrams:
        return command / 65536.0 * 0.060 * kStandardGravity / 4.0;
    case ThrustMeaning::PerMotorNewtons:
        return command / kFullScale * m_traits.thrustMax;
    }
    return 0.0;
}

double ThrustMap::commandForThrust(double thrustPerMotor) const
{
    double command = 0.0;
    switch (m_traits.thrustMeaning) {
    case ThrustMeaning::RawDuty:
        command = foersterCommandForThrust(thrustPerMotor);
        break;
    case ThrustMeaning::TotalSixtyGrams:
        command = thrustPerMotor * 4.0 / (0.060 * kStandardGravity) * 65536.0;
        break;
    case ThrustMeaning::PerMotorNewtons:
        command = thrustPerMotor / m_traits.thrustMax * kFullScale;
        break;
    }
    return std::clamp(command, 0.0, kFullScale);
}

double ThrustMap::commandAtSupply(double command, double supplyVoltage) const
{
    if (m_traits.thrustMeaning != ThrustMeaning::RawDuty || !std::isfinite(supplyVoltage) || supplyVoltage <= 0.0 || command <= 0.0)
        return command;
    return dutyForThrust(thrustForCommand(command), supplyVoltage) * kFullScale;
}

double ThrustMap::dutyForCommand(std::uint16_t command, double filteredBatteryVoltage) const
{
    double duty = 0.0;
    if (m_traits.thrustMeaning == ThrustMeaning::RawDuty) {
        duty = command / kFullScale;
    } else {
        // The firmware inverts its own motor model with the filtered battery voltage
        // (motorsCompensateBatteryVoltage); modelled as the exact inverse of the simulator's map,
        // so the only errors left are the voltage filter lag and the saturation at duty 1.
        duty = dutyForThrust(thrustForCommand(command), filteredBatteryVoltage);
    }
    return std::floor(std::clamp(duty, 0.0, 1.0) * kPwmSteps) / kPwmSteps;
}

double ThrustMap::bitcrazeThrust2015(double p)
{
    const double totalGrams = 0.409e-3 * p * p + 0.1405 * p - 0.099;
    return std::max(0.0, totalGrams) * kStandardGravity / 1000.0 / 4.0;
}

} // namespace swarm::vehicle

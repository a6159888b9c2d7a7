#include "vehicle/OnboardFirmware.h"

#include <cmath>

namespace swarm::vehicle {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
// stabilizer.c batteryCompensation: first-order filter b = 0.01 per 1 kHz step, so
// 1 - 0.99^2 per 500 Hz step.
constexpr double kBatteryFilter = 1.0 - 0.99 * 0.99;
} // namespace

OnboardFirmware::OnboardFirmware(const VehicleParameters &parameters, const FirmwareConfig &config)
    : m_parameters(parameters), m_config(config), m_traits(traitsOf(config.version)),
      m_thrustMap(parameters, config.version), m_commander(config.version), m_attitude(config.gains)
{
}

AttitudeEstimate OnboardFirmware::estimateOf(const RigidBodyState &body)
{
    AttitudeEstimate e;
    e.rollDeg = body.euler.x() * kRadToDeg;
    e.pitchDeg = -body.euler.y() * kRadToDeg; // legacy frame: "pitch seems to be inverted"
    e.yawDeg = body.euler.z() * kRadToDeg;
    e.gyroX = body.bodyRate.x() * kRadToDeg;
    e.gyroY = body.bodyRate.y() * kRadToDeg;
    e.gyroZ = body.bodyRate.z() * kRadToDeg;
    return e;
}

Eigen::Vector4d OnboardFirmware::step(const AttitudeEstimate &estimate, double batteryVoltage, double t)
{
    m_filteredBattery = m_filteredBattery < 0.0
        ? batteryVoltage
        : m_filteredBattery + kBatteryFilter * (batteryVoltage - m_filteredBattery);

    m_setpoint = m_commander.setpointAt(t);
    m_control = m_attitude.update(m_setpoint, estimate, kPeriod);
    if (m_control.thrust <= 0.0) {
        m_motorCommands = {0, 0, 0, 0};
    } else {
        m_motorCommands = capMotorCommands(mixLegacy(m_control, m_parameters.configuration),
            m_traits.capKeepsTorque);
    }
    Eigen::Vector4d duty;
    for (int i = 0; i < 4; ++i)
        duty[i] = m_thrustMap.dutyForCommand(m_motorCommands[static_cast<std::size_t>(i)], m_filteredBattery);
    return duty;
}

} // namespace swarm::vehicle

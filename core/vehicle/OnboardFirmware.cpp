#include "vehicle/OnboardFirmware.h"

#include <algorithm>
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
      m_thrustMap(parameters, config.version), m_commander(config.version),
      m_supervisor(m_traits, parameters.armingRequired), m_attitude(config.gains)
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

    if (m_bootTime < 0.0)
        m_bootTime = t;
    ++m_steps;

    AttitudeSetpoint setpoint = m_commander.setpointAt(t);
    // stabilizer.c reads supervisorAreMotorsAllowedToRun() before supervisorUpdate(), so a state
    // change gates the motors from the next step; the override applies at once.
    bool allowed = m_supervisor.motorsAllowed();
    // RATE_DO_EXECUTE(RATE_SUPERVISOR, step): every 40th 1 kHz step, every 20th step here.
    constexpr std::uint64_t kStepsPerTick = static_cast<std::uint64_t>(kRate / Supervisor::kRate);
    if (m_steps % kStepsPerTick == 0) {
        SupervisorInputs inputs;
        inputs.t = t;
        const double since = m_commander.lastSetpointTime() >= 0.0 ? m_commander.lastSetpointTime() : m_bootTime;
        inputs.setpointAge = t - since;
        // isFlyingCheck reads the motor ratios of the last step against the idle thrust.
        for (std::uint16_t command : m_motorCommands)
            inputs.motorsOverIdle = inputs.motorsOverIdle || command > m_parameters.idleThrust;
        inputs.accX = estimate.accX;
        inputs.accY = estimate.accY;
        inputs.accZ = estimate.accZ;
        inputs.emergencyStop = m_emergencyStop;
        m_supervisor.update(inputs);
    }
    if (!m_traits.timeoutLocks && m_emergencyStop)
        allowed = false; // stabilizer.c before 2023.06 checked the stop flag on every step
    m_setpoint = m_supervisor.overrideSetpoint(setpoint);
    if (!m_traits.timeoutLocks && m_emergencyStop)
        m_setpoint = {};

    m_control = m_attitude.update(m_setpoint, estimate, kPeriod);
    if (!allowed) {
        m_motorCommands = {0, 0, 0, 0}; // motorsStop()
    } else {
        if (m_control.thrust <= 0.0)
            m_motorCommands = {0, 0, 0, 0}; // controller_pid.c: zero thrust zeroes every output
        else
            m_motorCommands = capMotorCommands(mixLegacy(m_control, m_parameters.configuration),
                m_traits.capKeepsTorque);
        // powerDistributionCap: capMinThrust(..., powerDistributionGetIdleThrust()), so armed
        // motors of a platform with an idle thrust never drop below it.
        const auto idle = static_cast<std::uint16_t>(m_parameters.idleThrust);
        for (std::uint16_t &command : m_motorCommands)
            command = std::max(command, idle);
    }
    Eigen::Vector4d duty;
    for (int i = 0; i < 4; ++i)
        duty[i] = m_thrustMap.dutyForCommand(m_motorCommands[static_cast<std::size_t>(i)], m_filteredBattery);
    return duty;
}

} // namespace swarm::vehicle

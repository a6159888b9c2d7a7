#pragma once

#include "vehicle/AttitudeController.h"
#include "vehicle/Commander.h"
#include "vehicle/Mixer.h"
#include "vehicle/QuadrotorDynamics.h"
#include "vehicle/ThrustMap.h"

#include <Eigen/Core>

namespace swarm::vehicle {

struct FirmwareConfig
{
    FirmwareVersion version = kDefaultFirmwareVersion;
    AttitudeGains gains = AttitudeGains::thesisTable2();
};

/// The stock Crazyflie stabilizer as the ground station sees it, at ATTITUDE_RATE 500 Hz
/// (stabilizer.c controlMotors order): commander + watchdog -> attitude/rate PID cascade ->
/// legacy mixer -> cap -> battery compensation -> 8-bit PWM duty. It takes typed setpoints; the
/// simulated Crazyflie in core/sim feeds it from CRTP bytes.
class OnboardFirmware
{
public:
    static constexpr double kRate = 500.0;
    static constexpr double kPeriod = 1.0 / kRate;

    OnboardFirmware(const VehicleParameters &parameters, const FirmwareConfig &config);

    Commander &commander() { return m_commander; }
    const Commander &commander() const { return m_commander; }

    /// One stabilizer step at time t: returns the PWM duty per motor.
    Eigen::Vector4d step(const AttitudeEstimate &estimate, double batteryVoltage, double t);

    /// What an ideal onboard estimator reports for a true state, in the legacy frame.
    static AttitudeEstimate estimateOf(const RigidBodyState &body);

    const MotorCommands &motorCommands() const { return m_motorCommands; }
    const ControlOutput &lastControl() const { return m_control; }
    const AttitudeSetpoint &lastSetpoint() const { return m_setpoint; }
    double filteredBatteryVoltage() const { return m_filteredBattery; }
    const ThrustMap &thrustMap() const { return m_thrustMap; }
    const FirmwareConfig &config() const { return m_config; }

private:
    VehicleParameters m_parameters;
    FirmwareConfig m_config;
    FirmwareTraits m_traits;
    ThrustMap m_thrustMap;
    Commander m_commander;
    AttitudeController m_attitude;
    AttitudeSetpoint m_setpoint;
    ControlOutput m_control;
    MotorCommands m_motorCommands{};
    double m_filteredBattery = -1.0;
};

} // namespace swarm::vehicle

#pragma once

#include "vehicle/AttitudeController.h"
#include "vehicle/Commander.h"
#include "vehicle/Mixer.h"
#include "vehicle/QuadrotorDynamics.h"
#include "vehicle/Supervisor.h"
#include "vehicle/ThrustMap.h"

#include <Eigen/Core>

namespace swarm::vehicle {

struct FirmwareConfig
{
    FirmwareVersion version = kDefaultFirmwareVersion;
    AttitudeGains gains = AttitudeGains::thesisTable2();
};

/// The stock Crazyflie stabilizer as the ground station sees it, at ATTITUDE_RATE 500 Hz
/// (stabilizer.c stabilizerTask order): commander -> supervisor (25 Hz, may the motors run?,
/// setpoint override) -> attitude/rate PID cascade -> legacy mixer -> cap and idle thrust ->
/// battery compensation -> 8-bit PWM duty; motors stopped while the supervisor forbids them. It
/// takes typed setpoints; the simulated Crazyflie in core/sim feeds it from CRTP bytes. A reboot
/// is a new OnboardFirmware.
class OnboardFirmware
{
public:
    static constexpr double kRate = 500.0;
    static constexpr double kPeriod = 1.0 / kRate;

    OnboardFirmware(const VehicleParameters &parameters, const FirmwareConfig &config);

    Commander &commander() { return m_commander; }
    const Commander &commander() const { return m_commander; }
    const Supervisor &supervisor() const { return m_supervisor; }

    /// An emergency stop (supervisor port cmd 0x03, legacy localization type 3, stabilizer.stop,
    /// the keep-alive expiring): latched until reboot, as crtp_supervisor.c's flag is. With the
    /// supervisor it takes effect on the next 25 Hz tick; before 2023.06 at once.
    void requestEmergencyStop() { m_emergencyStop = true; }
    bool emergencyStopRequested() const { return m_emergencyStop; }
    /// supervisorRequestArming (arm or disarm); false when refused: arming only in
    /// PreFlChecksPassed, never on firmware before 2023.06.
    bool requestArming(bool arm) { return m_supervisor.requestArming(arm); }
    /// supervisor.info as this firmware version logs it.
    std::uint16_t supervisorInfo() const { return m_supervisor.info(); }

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
    Supervisor m_supervisor;
    AttitudeController m_attitude;
    AttitudeSetpoint m_setpoint;
    ControlOutput m_control;
    MotorCommands m_motorCommands{};
    double m_filteredBattery = -1.0;
    std::uint64_t m_steps = 0; ///< stabilizer steps since boot (500 Hz)
    double m_bootTime = -1.0;  ///< time of the first step, the "boot" the setpoint age counts from
    bool m_emergencyStop = false;
};

} // namespace swarm::vehicle

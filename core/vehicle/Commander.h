#pragma once

#include "vehicle/AttitudeController.h"
#include "vehicle/FirmwareVersion.h"

#include <cstdint>

namespace swarm::vehicle {

/// An RPYT setpoint as it arrives on port 3 (on-wire signs: yaw rate clockwise positive, pitch
/// in the legacy inverted frame).
struct RpytCommand
{
    double rollDeg = 0.0;
    double pitchDeg = 0.0;
    double yawRateDegPerS = 0.0;
    std::uint16_t thrust = 0;
};

/// The supervisor's view of the vehicle (supervisor_state_machine.c, simplified to what a ground
/// station can observe).
enum class SupervisorState {
    PreFlight,       ///< motors off, waiting for setpoints
    Flying,          ///< fresh setpoints drive the motors
    WarningLevelOut, ///< setpoint older than 500 ms: level attitude, keep thrust
    Locked,          ///< emergency stop or 2 s timeout (2023.06+): motors off until reboot
};

const char *toString(SupervisorState state);

/// The commander and setpoint watchdog: crtp_commander_rpyt.c (thrust lock, thrust limits, yaw
/// rate negation), commander.c / supervisor.c (500 ms level-out, 2 s shutdown) for the selected
/// firmware version (reference crazyflie-simulation.md §3.4, §3.5; radio-protocol §3.1, §3.3).
class Commander
{
public:
    static constexpr double kLevelOutTimeout = 0.5; ///< COMMANDER_WDT_TIMEOUT_STABILIZE
    static constexpr double kShutdownTimeout = 2.0; ///< COMMANDER_WDT_TIMEOUT_SHUTDOWN
    static constexpr double kFlyingHysteresis = 2.0; ///< supervisor "is flying" hold time
    static constexpr std::uint16_t kMinThrust = 1000;
    static constexpr std::uint16_t kMaxThrust = 60000;

    explicit Commander(FirmwareVersion version);

    /// A decoded RPYT packet at time t [s].
    void submitRpyt(const RpytCommand &command, double t);
    /// Generic "stop" setpoint: motors off, not latched.
    void submitStop(double t);
    /// Supervisor emergency stop (or stabilizer.stop != 0): motors off until reboot.
    void emergencyStop();

    /// The setpoint the controller sees at time t, after the watchdog.
    AttitudeSetpoint setpointAt(double t);

    SupervisorState state() const { return m_state; }
    bool thrustLocked() const { return m_thrustLocked; }
    /// Time of the last accepted setpoint [s], negative before the first.
    double lastSetpointTime() const { return m_lastSetpointTime; }

private:
    FirmwareTraits m_traits;
    AttitudeSetpoint m_setpoint;
    SupervisorState m_state = SupervisorState::PreFlight;
    bool m_thrustLocked = true;
    double m_lastSetpointTime = -1.0;
    double m_lastThrustTime = -1e9; ///< last time a nonzero thrust was commanded
};

} // namespace swarm::vehicle

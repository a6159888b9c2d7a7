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

/// The commander: crtp_commander_rpyt.c (thrust lock, thrust limits, yaw rate negation) and, for
/// firmware before the supervisor (2017, 2021.06), commander.c's own setpoint watchdog (500 ms
/// level-out, 2 s cut). From 2023.06 the watchdog is the supervisor's (Supervisor), which sees the
/// setpoint's age (crazyflie-firmware src/modules/src/commander.c, crtp_commander_rpyt.c).
class Commander
{
public:
    static constexpr double kLevelOutTimeout = 0.5; ///< COMMANDER_WDT_TIMEOUT_STABILIZE
    static constexpr double kShutdownTimeout = 2.0; ///< COMMANDER_WDT_TIMEOUT_SHUTDOWN
    static constexpr std::uint16_t kMinThrust = 1000;
    static constexpr std::uint16_t kMaxThrust = 60000;

    explicit Commander(FirmwareVersion version);

    /// A decoded RPYT packet at time t [s].
    void submitRpyt(const RpytCommand &command, double t);
    /// Generic "stop" setpoint: motors off, not latched.
    void submitStop(double t);
    /// The setpoint the controller sees at time t: after commander.c's watchdog before 2023.06,
    /// the latest setpoint as it is from 2023.06 (the supervisor judges its age).
    AttitudeSetpoint setpointAt(double t);

    bool thrustLocked() const { return m_thrustLocked; }
    /// Time of the last accepted setpoint [s], negative before the first.
    double lastSetpointTime() const { return m_lastSetpointTime; }

private:
    FirmwareTraits m_traits;
    AttitudeSetpoint m_setpoint;
    bool m_thrustLocked = true;
    double m_lastSetpointTime = -1.0;
};

} // namespace swarm::vehicle

#pragma once

#include "vehicle/AttitudeController.h"
#include "vehicle/FirmwareVersion.h"

#include <cstdint>

namespace swarm::vehicle {

/// The states of crazyflie-firmware src/modules/interface/supervisor_state_machine.h, in its
/// order. ExceptFreeFall passes to Locked on the next tick.
enum class SupervisorState {
    NotInitialized,
    PreFlChecksNotPassed,
    PreFlChecksPassed,
    ReadyToFly,
    Flying,
    Landed,
    Reset,
    WarningLevelOut,
    ExceptFreeFall,
    Locked,
    Crashed,
};

const char *toString(SupervisorState state);

/// What supervisorUpdate() looks at on one tick (supervisor.c updateAndPopulateConditions).
struct SupervisorInputs
{
    double t = 0.0;            ///< s, the firmware's clock
    double setpointAge = 0.0;  ///< s since the commander's latest setpoint (since boot if none)
    bool motorsOverIdle = false; ///< a motor ratio above the idle thrust (isFlyingCheck)
    double accX = 0.0, accY = 0.0, accZ = 1.0; ///< accelerometer, body frame [g]
    bool emergencyStop = false; ///< CRTP request, keep-alive expired or stabilizer.stop
};

/// Bits of supervisor.info (supervisor.c updateLogData; cflib supervisor.py BIT_*).
namespace supervisor_info {
inline constexpr std::uint16_t kCanBeArmed = 1u << 0;
inline constexpr std::uint16_t kArmed = 1u << 1;
inline constexpr std::uint16_t kAutoArm = 1u << 2;
inline constexpr std::uint16_t kCanFly = 1u << 3;
inline constexpr std::uint16_t kFlying = 1u << 4;
inline constexpr std::uint16_t kTumbled = 1u << 5;
inline constexpr std::uint16_t kLocked = 1u << 6;
inline constexpr std::uint16_t kCrashed = 1u << 7;
inline constexpr std::uint16_t kHighLevelFlying = 1u << 8;
inline constexpr std::uint16_t kHighLevelFinished = 1u << 9;
inline constexpr std::uint16_t kHighLevelDisabled = 1u << 10;
inline constexpr std::uint16_t kDeckFault = 1u << 11;
} // namespace supervisor_info

/// The firmware supervisor (crazyflie-firmware src/modules/src/supervisor.c and
/// supervisor_state_machine.c, tag 2026.04, with the differences of older tags as FirmwareTraits):
/// a state machine run at RATE_SUPERVISOR (25 Hz) that decides whether the motors may run, arms
/// (automatically, or on request when the platform requires arming), levels out after 500 ms
/// without setpoints, locks after 2 s or an emergency stop until reboot, and cuts the motors on a
/// tumble. For firmware before the supervisor (2017, 2021.06) only the flags are kept (flying,
/// tumbled, emergency stop) and nothing is gated but the emergency stop.
class Supervisor
{
public:
    static constexpr double kRate = 25.0;            ///< RATE_SUPERVISOR (stabilizer_types.h)
    static constexpr double kLevelOutTimeout = 0.5;  ///< COMMANDER_WDT_TIMEOUT_STABILIZE
    static constexpr double kShutdownTimeout = 2.0;  ///< COMMANDER_WDT_TIMEOUT_SHUTDOWN
    static constexpr double kFlyingHysteresis = 2.0; ///< IS_FLYING_HYSTERESIS_THRESHOLD
    // platform_defaults.h tumble check: tilted over 60 deg for 1 s, or upside down for 100 ms.
    static constexpr double kTiltAccZ = 0.5;
    static constexpr double kTiltTime = 1.0;
    static constexpr double kUpsideDownAccZ = -0.2;
    static constexpr double kUpsideDownTime = 0.1;
    static constexpr double kFreeFallAcc = 0.1;

    Supervisor(const FirmwareTraits &traits, bool armingRequired);

    /// One supervisor tick (supervisorUpdate when RATE_DO_EXECUTE(RATE_SUPERVISOR) holds).
    void update(const SupervisorInputs &inputs);

    /// supervisorRequestArming: true when the request was accepted (or already so). Arming is
    /// accepted only in PreFlChecksPassed (supervisorCanArm); disarming always. Firmware without
    /// the supervisor refuses.
    bool requestArming(bool arm);
    /// supervisorRequestCrashRecovery(true): clears "crashed" unless still tumbled.
    bool requestCrashRecovery();

    /// supervisorAreMotorsAllowedToRun.
    bool motorsAllowed() const;
    /// supervisorOverrideSetpoint: level out in WarningLevelOut, the null setpoint where the motors
    /// may not run.
    AttitudeSetpoint overrideSetpoint(const AttitudeSetpoint &setpoint) const;

    SupervisorState state() const { return m_state; }
    bool armed() const { return m_armed; }
    bool canArm() const { return m_state == SupervisorState::PreFlChecksPassed; }
    bool autoArming() const { return !m_armingRequired; }
    bool tumbled() const { return m_tumbled; }
    bool crashed() const { return m_crashed; }
    bool locked() const { return m_state == SupervisorState::Locked; }
    /// supervisor.info as this firmware version sets it, updated on each tick (updateLogData).
    std::uint16_t info() const { return m_info; }

private:
    bool legacy() const { return !m_traits.timeoutLocks; }
    bool tumbleCheck(const SupervisorInputs &in);
    SupervisorState nextState(bool isFlying, bool wdtWarning, bool wdtTimeout, bool emergencyStop,
        bool preflightTimeout, bool landingTimeout) const;
    void enter(SupervisorState next, double t);
    void updateInfo();

    FirmwareTraits m_traits;
    bool m_armingRequired = false;
    SupervisorState m_state = SupervisorState::NotInitialized;
    bool m_armed = false;
    bool m_tumbled = false;
    bool m_crashed = false;
    bool m_legacyStopped = false;
    double m_tumbleSince = -1.0;     ///< initialTumbleTick; < 0: none
    double m_lastThrustTime = -1.0;  ///< latestThrustTick; < 0: none yet
    double m_armingTime = -1.0;      ///< latestArmingTick
    double m_landingTime = -1.0;     ///< latestLandingTick; < 0: no landing yet
    std::uint16_t m_info = 0;
};

} // namespace swarm::vehicle

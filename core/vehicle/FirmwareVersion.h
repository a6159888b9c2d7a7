#pragma once

#include "util/Result.h"

#include <QString>

#include <cstdint>

namespace swarm::vehicle {

/// The Crazyflie firmware releases whose ground-facing behaviour differs
/// (bitcraze/crazyflie-firmware at those tags: src/drivers/src/motors.c battery compensation,
/// src/modules/src/crtp_commander_rpyt.c thrust lock, commander.c and, from 2023.06 (commit
/// d9fc6f99), supervisor.c watchdog; docs/simulation.md).
enum class FirmwareVersion {
    Fw2017,   ///< the thesis era: raw duty, no battery compensation, commander.c watchdog
    Fw2021_06, ///< battery compensated, command = total thrust c/65536 x 60 g; commander.c watchdog
    Fw2023_06, ///< same thrust meaning; supervisor watchdog that locks after 2 s
    Fw2025_09, ///< per-motor thrust c/65535 x THRUST_MAX (0.1125 N); supervisor watchdog
    Fw2026_04, ///< per-motor thrust, THRUST_MAX 0.12 N (2.1+ props); supervisor watchdog. Default.
};

/// What the 16-bit motor command means to the firmware's output stage.
enum class ThrustMeaning {
    RawDuty,          ///< duty = c / 65535
    TotalSixtyGrams,  ///< c / 65536 x 60 g read as total thrust, so per motor a quarter of it
    PerMotorNewtons,  ///< c / 65535 x thrustMax per motor
};

struct FirmwareTraits
{
    ThrustMeaning thrustMeaning = ThrustMeaning::PerMotorNewtons;
    double thrustMax = 0.12; ///< N per motor at c = 65535 (PerMotorNewtons only)
    /// The supervisor state machine of supervisor.c / supervisor_state_machine.c (2023.06+, added
    /// with "Basic arming functionality", crazyflie-firmware 449b2469): arming, a 2 s setpoint gap
    /// while flying locks the motors until reboot, tumble detection. Before, the commander cut the
    /// motors without latching and nothing could be armed.
    bool timeoutLocks = true;
    /// commander.c before 2023.06: the 500 ms timeout dropped the priority to DISABLE, which
    /// re-arms the RPYT thrust lock, so a new zero-thrust packet is needed after every gap.
    bool timeoutRearmsThrustLock = false;
    /// powerDistributionCap since 2022-11: an overload is subtracted from all four motors, which
    /// keeps the torque; before, each motor was clamped on its own.
    bool capKeepsTorque = true;
    /// The supervisor port 9 (emergency stop, arming) exists from CRTP protocol 12, firmware
    /// 2026.04; older firmware only knows the localization-port emergency stop.
    bool hasSupervisorPort = true;
    /// supervisor.info is the 16-bit bitfield of supervisor.c (log type u16), as in current
    /// firmware. The releases before the supervisor (2023.06 here) are modelled logging it as u8,
    /// the older width the ground station must still decode.
    bool supervisorInfo16Bit = true;
    /// The bits of supervisor.info this release sets (supervisor.c updateLogData): bits 0-5 (can
    /// arm, armed, auto-arm, can fly, flying, tumbled) since 2023.06, bit 6 locked since 2023.11
    /// (d843555a "Added locked info to supervisor"), bit 7 crashed since 2024.10 (971eeb20 "Added
    /// crashed state"), bits 8-10 high-level commander state since 2025.09, bit 11 deck fault only
    /// after 2026.04. The releases before 2023.06 had no supervisor.info (only sys.canfly,
    /// sys.isFlying, sys.isTumbled); the model logs those three in bits 3-5 of its u8 field.
    std::uint16_t supervisorInfoMask = 0x07FF;
    /// 2024.10+: a tumble while flying enters the Crashed state (recovery or reboot needed); in
    /// 2023.06 it went through ExceptFreeFall to Locked.
    bool hasCrashedState = true;
    /// 2024.10+: Landed lets the motors run and waits LANDING_TIMEOUT_MS (3 s) for a new take-off
    /// before it resets and disarms; 2023.06 reset on the next supervisor tick. 0 = no wait.
    double landingTimeout = 3.0;
    /// 2025.09+: ReadyToFly without taking off for PREFLIGHT_TIMEOUT_MS (30 s) disarms. 0 = never.
    double preflightTimeout = 30.0;
    /// Platform port 13 channel 0 command 1 (arm) answers [cmd, success, armed] in 2026.04; the
    /// releases before set p->size = 2, so only [cmd, success] goes back.
    bool platformArmingReplyHasArmed = true;
};

FirmwareTraits traitsOf(FirmwareVersion version);

/// "2017", "2021.06", "2023.06", "2025.09", "2026.04".
QString toString(FirmwareVersion version);
Result<FirmwareVersion> parseFirmwareVersion(const QString &text, const QString &where);

inline constexpr FirmwareVersion kDefaultFirmwareVersion = FirmwareVersion::Fw2026_04;

} // namespace swarm::vehicle

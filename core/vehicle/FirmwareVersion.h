#pragma once

#include "util/Result.h"

#include <QString>

namespace swarm::vehicle {

/// The Crazyflie firmware releases whose ground-facing behaviour differs
/// (reference/crazyflie-simulation.md §2.3, §3.4, §3.5; crazyflie-radio-protocol.md §3.1, §3.3).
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
    /// Supervisor (2023.06+): a 2 s setpoint gap while flying locks the motors until reboot.
    /// Before, the commander cut the motors without latching.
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
};

FirmwareTraits traitsOf(FirmwareVersion version);

/// "2017", "2021.06", "2023.06", "2025.09", "2026.04".
QString toString(FirmwareVersion version);
Result<FirmwareVersion> parseFirmwareVersion(const QString &text, const QString &where);

inline constexpr FirmwareVersion kDefaultFirmwareVersion = FirmwareVersion::Fw2026_04;

} // namespace swarm::vehicle

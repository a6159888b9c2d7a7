#pragma once

#include <QString>

#include <cstdint>
#include <optional>

namespace swarm::radio {

/// One flag of supervisor.info: its bit number (crazyflie-firmware src/modules/src/supervisor.c,
/// log group "supervisor", variable "info"; cflib crazyflie/supervisor.py BIT_*).
enum class SupervisorFlag : std::uint8_t {
    CanBeArmed = 0,          ///< the supervisor accepts an arming request (PreFlChecksPassed)
    Armed = 1,
    AutoArm = 2,             ///< the firmware arms by itself (no CONFIG_MOTORS_REQUIRE_ARMING)
    CanFly = 3,              ///< the motors may run
    Flying = 4,
    Tumbled = 5,
    Locked = 6,              ///< emergency stop or setpoint timeout: only a restart clears it
    Crashed = 7,             ///< tumbled while flying: crash recovery or a restart needed
    HighLevelFlying = 8,
    HighLevelFinished = 9,
    HighLevelDisabled = 10,
    DeckFault = 11,
};

/// What an operator needs to know, most urgent first.
enum class SupervisorSummary {
    Unknown,    ///< nothing reported, or not enough bits to tell
    Locked,     ///< "locked: restart the drone"
    Crashed,
    Tumbled,
    NotArmed,
    ReadyToFly,
    Flying,
};

/// supervisor.info decoded on the ground: each flag known or unknown, and a summary. A bit is
/// known when the drone reported it: the low `validBits` bits of the logged value (16 for u16, 8
/// for u8 firmware, 0 for no sample; radio::Telemetry::supervisorBits), further narrowed by
/// `knownMask` when the caller knows which bits its firmware release sets (older releases log
/// 0 in bits they did not have yet, which is not "clear": locked came in 2023.11, crashed in
/// 2024.10). No engine dependency: the engine passes what TelemetryBlock decoded.
class SupervisorInfo
{
public:
    static constexpr std::uint16_t kDefinedBits = 0x0FFF; ///< bits 0..11 have a meaning

    SupervisorInfo() = default;
    SupervisorInfo(std::uint16_t value, int validBits, std::uint16_t knownMask = kDefinedBits);

    /// The flag's value, or nullopt when the drone did not report it.
    std::optional<bool> flag(SupervisorFlag which) const;
    bool known(SupervisorFlag which) const;
    /// True only when known and set.
    bool isSet(SupervisorFlag which) const { return flag(which).value_or(false); }

    SupervisorSummary summary() const;
    /// For an operator: "locked: restart the drone", "crashed", "tumbled", "not armed",
    /// "ready to fly", "flying", "unknown".
    QString summaryText() const;

    std::uint16_t value() const { return m_value; }
    std::uint16_t knownBits() const { return m_known; }

private:
    std::uint16_t m_value = 0; ///< only known bits kept
    std::uint16_t m_known = 0;
};

const char *toString(SupervisorSummary summary);

} // namespace swarm::radio

#pragma once

#include "radio/CrtpMessages.h"
#include "util/Result.h"

#include <QString>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>

namespace swarm::radio {

/// What one drone's log block reports, decoded on the ground.
///
/// Every value of a sample is checked before it is used (TelemetryBlock::decode): its log type,
/// its finiteness and its range. A value that fails is NOT used: its field then holds the
/// "unknown" value given below (never the last good one, never a clamped one), its *Rejected flag
/// is set, `problem` says why in words and `rejectedSamples` counts the sample. The other fields
/// of the same sample are used as usual. What a rejected value means is the caller's decision; the
/// engine's contract (docs/radio.md, "Telemetry"):
///  - `batteryVoltageRejected` (or any NaN `batteryVoltage` while `valid`): the voltage is not
///    known, so the low-battery rule must assume a low battery rather than skip the check;
///  - a change of `rejectedSamples` is a new bad sample: raise an event with `problem` as text.
struct Telemetry
{
    /// pm.vbat [V], finite and within TelemetryBlock::kMinBatteryVoltage..kMaxBatteryVoltage;
    /// NaN when not known: before the first sample, or the latest sample's value was rejected.
    float batteryVoltage = std::numeric_limits<float>::quiet_NaN();
    /// supervisor.info, the whole 16-bit field of supervisor.c (crazyflie-firmware
    /// src/modules/src/supervisor.c, log group "supervisor"): bit 0 can be armed, 1 armed,
    /// 2 auto-arm, 3 can fly, 4 flying, 5 tumbled, 6 locked, 7 crashed, 8-10 high-level commander
    /// state, 11 deck fault. Only the low supervisorBits bits were reported; the others are 0.
    /// 0 when not known (supervisorBits == 0).
    std::uint16_t supervisorState = 0;
    /// How many low bits of supervisorState the drone reported: 16 when its TOC types
    /// supervisor.info as u16 (current firmware; also u32, i16, i32, float, fp16 once the value
    /// passed the 0..65535 check), 8 when it types it as u8 or i8 (older firmware: bits 8-15 are
    /// unknown, not "clear"), 0 when not known (no sample yet, or the latest value was rejected).
    std::uint8_t supervisorBits = 0;
    std::int8_t powerState = -1;      ///< pm.state: 0 battery, 1 charging, 2 charged, 3 low power,
                                      ///< 4 shutdown (pm.h PMStates); -1 when not known: the TOC
                                      ///< has no pm.state, or the latest value was rejected
    std::uint32_t onboardTimeMs = 0;  ///< LogData timestamp: ms since the Crazyflie booted, u24, wraps
    double lastUpdate = -1.0;         ///< s on the run clock, when the sample was handled
    std::uint64_t updates = 0;        ///< samples decoded so far, rejected values or not
    bool valid = false;               ///< at least one sample decoded (its values may be rejected)

    // Of the latest sample: which values were rejected, and why. All false and `problem` empty
    // when every value of the latest sample was used.
    bool batteryVoltageRejected = false; ///< pm.vbat was not a finite voltage in range
    bool supervisorRejected = false;     ///< supervisor.info was not an integer 0..65535
    bool powerStateRejected = false;     ///< pm.state was not an integer 0..4
    /// One reason per rejected value, "; " between them, each naming the variable, the TOC type,
    /// the value and the block: "pm.vbat: float NaN in LogData of block 1 is not a voltage in
    /// 0..6 V", "supervisor.info: float 1e+30 in LogData of block 1 is not a 16-bit integer
    /// (0..65535)". Empty when nothing of the latest sample was rejected.
    QString problem;
    /// Samples with at least one rejected value, since the client (re)started.
    std::uint64_t rejectedSamples = 0;

    /// The latest pm.vbat was used: a finite voltage in range.
    bool batteryVoltageKnown() const { return std::isfinite(batteryVoltage); }
};

/// The telemetry log block: which TOC variables it holds (pm.vbat and supervisor.info, pm.state
/// when the firmware has it), the CREATE_BLOCK_V2 request for them and the decoding of its LogData
/// values (firmware docs/functional-areas/crtp/crtp_log.md, src/modules/src/log.c). Filled from the
/// TOC one entry at a time.
class TelemetryBlock
{
public:
    /// Plausible pm.vbat of a Crazyflie's 1S LiPo [V]. The upper bound matters for safety: a
    /// reading above it would pass the low-battery rule as a healthy battery, and no 1S cell
    /// (4.2 V full, 4.35 V for LiHV) nor the 5 V USB supply reads above 6 V. The lower bound is 0
    /// (a voltage is not negative) and no higher on purpose: a low reading errs toward landing,
    /// and the engine's low-battery rule, not the decoder, judges it.
    static constexpr float kMinBatteryVoltage = 0.0f;
    static constexpr float kMaxBatteryVoltage = 6.0f;
    /// pm.state values: PMStates of crazyflie-firmware src/hal/interface/pm.h, battery..shutDown.
    static constexpr int kMaxPowerState = 4;

    /// Takes note of one log TOC entry if it is a variable of the block. The error says which
    /// variable has a type log.h does not define.
    Status offer(const crtp::TocItemReply &item);
    /// Every variable, the optional one included, has been seen: the TOC search can stop.
    bool complete() const;
    /// The required variables not seen yet, "pm.vbat or supervisor.info"; empty when none.
    QString missing() const;

    crtp::LogCreateBlock createRequest(std::uint8_t blockId) const;
    /// Bytes of values in one LogData packet of the block.
    std::size_t valueBytes() const { return m_valueBytes; }
    /// Decodes the values of one LogData packet of block blockId (for the reasons) into `out`:
    /// every value field, the *Rejected flags and `problem` are overwritten, `rejectedSamples` is
    /// incremented when a value was rejected (see Telemetry); the timestamp and counters are the
    /// caller's. values.size() must be valueBytes() (asserted). Any bytes under any TOC type are
    /// decoded without undefined behaviour. Allocates only to word a rejection.
    void decode(std::uint8_t blockId, std::span<const std::uint8_t> values, Telemetry &out) const;
    /// "pm.vbat float, supervisor.info u16, pm.state i8", for messages.
    QString layout() const;

private:
    /// The block's variables, in block order.
    enum Variable : std::uint8_t { Vbat, Supervisor, PowerState, VariableCount };
    struct Slot
    {
        bool found = false;
        std::uint16_t id = 0;
        std::uint8_t type = 0; ///< log.h type from the TOC
    };

    std::array<Slot, VariableCount> m_slots{};
    std::size_t m_valueBytes = 0;
};

} // namespace swarm::radio

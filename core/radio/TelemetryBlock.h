#pragma once

#include "radio/CrtpMessages.h"
#include "util/Result.h"

#include <array>
#include <cstdint>
#include <span>

namespace swarm::radio {

/// What one drone's log block reports, decoded on the ground.
struct Telemetry
{
    float batteryVoltage = 0.0f;      ///< pm.vbat [V]
    std::uint8_t supervisorState = 0; ///< supervisor.info, low byte
    std::int8_t powerState = -1;      ///< pm.state: 0 battery, 1 charging, 2 charged, 3 low power,
                                      ///< 4 shutdown; -1 when the drone's TOC has no pm.state
    std::uint32_t onboardTimeMs = 0;  ///< LogData timestamp: ms since the Crazyflie booted, u24, wraps
    double lastUpdate = -1.0;         ///< s on the run clock, when the sample was handled
    std::uint64_t updates = 0;        ///< samples decoded so far
    bool valid = false;               ///< at least one sample decoded
};

/// The telemetry log block: which TOC variables it holds (pm.vbat and supervisor.info, pm.state
/// when the firmware has it), the CREATE_BLOCK_V2 request for them and the decoding of its
/// LogData values (crazyflie-radio-protocol.md §6.3). Filled from the TOC one entry at a time.
class TelemetryBlock
{
public:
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
    /// Decodes the values of one LogData packet; values.size() must be valueBytes() (asserted).
    void decode(std::span<const std::uint8_t> values, Telemetry &out) const;
    /// "pm.vbat float, supervisor.info u8, pm.state i8", for messages.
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

#pragma once

#include "util/Result.h"

#include <array>
#include <cstdint>
#include <span>

namespace swarm::crtp {

/// CRTP ports (firmware src/modules/interface/crtp.h).
enum class Port : std::uint8_t {
    Console = 0,
    Param = 2,
    Commander = 3,
    Memory = 4,
    Log = 5,
    Localization = 6,
    GenericSetpoint = 7,
    HighLevelCommander = 8,
    Supervisor = 9,
    Platform = 13,
    LinkControl = 15,
};

inline constexpr std::size_t kMaxPayload = 30; ///< CRTP_MAX_DATA_SIZE
inline constexpr std::size_t kMaxPacket = kMaxPayload + 1;

/// One CRTP packet as it travels in a radio payload: header byte plus up to 30 data bytes.
/// Fixed storage, so building and copying packets never allocates (the control loop sends one per
/// drone per tick).
class Packet
{
public:
    /// The null packet 0xFF (port 15, channel 3), used to poll the Crazyflie for downlink data.
    Packet();

    /// Builds a packet with the cflib header convention: (port << 4) | 0x0C | channel
    /// (crtpstack.py ORs the two link bits in "for legacy support of the bootloader").
    /// Asserts channel <= 3 and payload.size() <= kMaxPayload: a programming error, not input.
    static Packet make(Port port, std::uint8_t channel, std::span<const std::uint8_t> payload);

    /// Validates raw bytes from the radio (1..31 bytes). The error names the length it got.
    static Result<Packet> fromBytes(std::span<const std::uint8_t> bytes);

    std::uint8_t header() const { return m_bytes[0]; }
    Port port() const { return static_cast<Port>(m_bytes[0] >> 4); }
    std::uint8_t channel() const { return m_bytes[0] & 0x03; }
    /// The firmware's test for null packets: (header & 0xF3) == 0xF3 (crtp.h).
    bool isNull() const { return (m_bytes[0] & 0xF3) == 0xF3; }

    std::span<const std::uint8_t> bytes() const { return {m_bytes.data(), m_size}; }
    std::span<const std::uint8_t> payload() const { return {m_bytes.data() + 1, m_size - 1u}; }
    std::size_t size() const { return m_size; }

    bool operator==(const Packet &other) const;

private:
    std::array<std::uint8_t, kMaxPacket> m_bytes{};
    std::uint8_t m_size = 0;
};

} // namespace swarm::crtp

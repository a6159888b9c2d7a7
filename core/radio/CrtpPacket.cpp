#include "radio/CrtpPacket.h"

#include <algorithm>
#include <cassert>

namespace swarm::crtp {

namespace {

// cflib's crtpstack.py sets both link bits (3..2) on every header it builds; the firmware ignores
// them unless safelink toggles them (firmware src/modules/interface/crtp.h; crazyflie2-nrf-firmware
// src/esb.c).
constexpr std::uint8_t kLegacyLinkBits = 0x0C;
constexpr std::uint8_t kNullHeader = 0xFF;

} // namespace

Packet::Packet()
{
    m_bytes[0] = kNullHeader;
    m_size = 1;
}

Packet Packet::make(Port port, std::uint8_t channel, std::span<const std::uint8_t> payload)
{
    assert(channel <= 3);
    assert(payload.size() <= kMaxPayload);
    Packet packet;
    packet.m_bytes[0] = static_cast<std::uint8_t>(
        (static_cast<std::uint8_t>(port) << 4) | kLegacyLinkBits | (channel & 0x03));
    std::copy(payload.begin(), payload.end(), packet.m_bytes.begin() + 1);
    packet.m_size = static_cast<std::uint8_t>(payload.size() + 1);
    return packet;
}

Result<Packet> Packet::fromBytes(std::span<const std::uint8_t> bytes)
{
    if (bytes.empty() || bytes.size() > kMaxPacket) {
        return makeError(QStringLiteral("CRTP packet"),
            QStringLiteral("has %1 bytes, expected 1..%2 (header plus at most %3 data bytes)")
                .arg(bytes.size())
                .arg(kMaxPacket)
                .arg(kMaxPayload));
    }
    Packet packet;
    std::copy(bytes.begin(), bytes.end(), packet.m_bytes.begin());
    packet.m_size = static_cast<std::uint8_t>(bytes.size());
    return packet;
}

bool Packet::operator==(const Packet &other) const
{
    return std::ranges::equal(bytes(), other.bytes());
}

} // namespace swarm::crtp

#pragma once

// Pure NatNet packet functions, no sockets (layouts of the NatNet SDK's NatNetTypes.h and
// samples/PacketClient/PacketClient.cpp, docs/mocap.md). Decoders take the whole datagram (header
// included) so error offsets match a packet capture.

#include "mocap/NatNetMessages.h"
#include "util/Result.h"

#include <QByteArray>

#include <cstdint>
#include <span>

namespace swarm::mocap::natnet {

/// The header (NatNetTypes.h sPacket), checked against the datagram: nDataBytes must fit in it
/// (trailing bytes beyond nDataBytes are ignored: short datagrams may be padded).
Result<Header> decodeHeader(std::span<const std::uint8_t> datagram);

/// A NAT_SERVERINFO datagram (NatNetTypes.h sSender_Server).
Result<ServerInfo> decodeServerInfo(std::span<const std::uint8_t> datagram);

/// A NAT_FRAMEOFDATA datagram laid out for the given NatNet version (PacketClient.cpp
/// UnpackFrameData): 3.0-4.0 or 4.1+. Sections other than the rigid bodies are walked (3.x) or
/// skipped by their byte count (4.1+, PacketClient.cpp UnpackDataSize); every count is checked
/// against the bytes left, the end-of-data tag must be 0 and the frame must end exactly at
/// nDataBytes. Versions before 3.0 are refused.
Result<FrameOfData> decodeFrameOfData(std::span<const std::uint8_t> datagram, const Version &version);

/// Same, decoding into `out` so the rigid-body vector's capacity is reused frame after frame.
Status decodeFrameOfData(std::span<const std::uint8_t> datagram, const Version &version, FrameOfData &out);

/// NAT_CONNECT with an empty payload (as PacketClient.cpp of SDK 3.1, libmotioncapture and
/// mocap_optitrack send it: accepted by every server version; Motive then streams its newest
/// bitstream).
QByteArray encodeConnect();
/// NAT_KEEPALIVE, empty payload (PacketClient.cpp: unicast clients send it at least every 2 s).
QByteArray encodeKeepAlive();
/// NAT_DISCONNECT, empty payload.
QByteArray encodeDisconnect();

inline std::span<const std::uint8_t> bytesOf(const QByteArray &data)
{
    return {reinterpret_cast<const std::uint8_t *>(data.constData()), static_cast<std::size_t>(data.size())};
}

} // namespace swarm::mocap::natnet

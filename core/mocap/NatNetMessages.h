#pragma once

// The NatNet wire vocabulary (NatNet SDK include/NatNetTypes.h): message ids, versions, and the decoded
// contents of NAT_SERVERINFO and NAT_FRAMEOFDATA, still in Motive's y-up frame. Conversion to the
// world frame happens once, in MotiveToWorld.h (docs/mocap.md, Frame conversion).

#include <QString>

#include <array>
#include <cstdint>
#include <vector>

namespace swarm::mocap::natnet {

/// Message ids (NatNetTypes.h NAT_*). Only the ones this client sends or reads are named.
enum class MessageId : std::uint16_t {
    Connect = 0, ///< old name NAT_PING
    ServerInfo = 1, ///< old name NAT_PINGRESPONSE
    Request = 2,
    Response = 3,
    RequestModelDef = 4,
    ModelDef = 5,
    RequestFrameOfData = 6,
    FrameOfData = 7,
    MessageString = 8,
    Disconnect = 9,
    KeepAlive = 10,
    DisconnectByTimeout = 11,
    EchoRequest = 12,
    EchoResponse = 13,
    Discovery = 14,
    UnrecognizedRequest = 100, ///< 0x64 on the wire (mje-nz/python_natnet test_data/raw/traffic.pcapng)
};

/// "major.minor.build.revision", one byte each (NatNetTypes.h sSender).
struct Version
{
    std::array<std::uint8_t, 4> parts{};

    int major() const { return parts[0]; }
    int minor() const { return parts[1]; }
    /// (major, minor) >= (maj, min). NatNet major 0 is the samples' wildcard for "latest" (PacketClient.cpp).
    bool atLeast(int maj, int min) const
    {
        if (parts[0] == 0)
            return true;
        return major() > maj || (major() == maj && minor() >= min);
    }
    QString toString() const
    {
        return QStringLiteral("%1.%2.%3.%4").arg(parts[0]).arg(parts[1]).arg(parts[2]).arg(parts[3]);
    }
    friend bool operator==(const Version &, const Version &) = default;
};

/// The 4-byte header of every datagram (NatNetTypes.h sPacket): little-endian id and payload length.
struct Header
{
    std::uint16_t messageId = 0;
    std::uint16_t dataBytes = 0; ///< payload length, excluding these 4 bytes
};
constexpr std::size_t kHeaderSize = 4;

/// NAT_SERVERINFO payload, sSender_Server (NatNetTypes.h). The connection fields exist from NatNet 3.0.
struct ServerInfo
{
    QString applicationName;
    Version applicationVersion;
    Version natNetVersion;
    std::uint64_t highResClockFrequency = 0; ///< server ticks per second
    std::uint16_t dataPort = 0;
    bool multicast = false;
    std::array<std::uint8_t, 4> multicastGroup{};
    bool hasConnectionInfo = false; ///< false for servers older than NatNet 3.0

    QString multicastGroupString() const
    {
        return QStringLiteral("%1.%2.%3.%4").arg(multicastGroup[0]).arg(multicastGroup[1]).arg(multicastGroup[2]).arg(multicastGroup[3]);
    }
};

/// One rigid-body record of a frame (NatNetTypes.h sRigidBodyData), Motive frame (y up), metres.
struct RigidBodyRecord
{
    std::int32_t id = 0;
    std::array<float, 3> position{};
    std::array<float, 4> quaternion{0.0f, 0.0f, 0.0f, 1.0f}; ///< x, y, z, w as on the wire
    float meanError = 0.0f;
    std::int16_t params = 0;

    bool trackingValid() const { return (params & 0x01) != 0; } // NatNetTypes.h: bit 0
};

/// The frame suffix (PacketClient.cpp UnpackFrameSuffixData, NatNetTypes.h sFrameOfMocapData).
struct FrameTiming
{
    std::uint32_t timecode = 0;
    std::uint32_t timecodeSubframe = 0;
    double timestamp = 0.0; ///< s since Motive started
    std::uint64_t cameraMidExposure = 0; ///< server ticks, 0 when unavailable
    std::uint64_t cameraDataReceived = 0;
    std::uint64_t transmit = 0;
    std::uint32_t precisionSeconds = 0; ///< NatNet >= 4.1, 0 if absent
    std::uint32_t precisionFractionalSeconds = 0;
    std::int16_t params = 0; ///< bit0 recording, bit1 model list changed, bit2 edit, bit3 bitstream changed
};

/// NAT_FRAMEOFDATA as far as a ground station needs it: the rigid bodies and the timing; the
/// other sections are walked (or skipped by byte count) and only counted.
struct FrameOfData
{
    std::int32_t frameNumber = 0;
    int markerSetCount = 0;
    int labeledMarkerCount = 0;
    std::vector<RigidBodyRecord> rigidBodies;
    FrameTiming timing;
};

} // namespace swarm::mocap::natnet

#include "NatNetPacket.h"

#include "NatNetByteReader.h"

#include <algorithm>
#include <cstring>

namespace swarm::mocap::natnet {

namespace {

constexpr std::size_t kRigidBodyRecordSize = 38; // NatNetTypes.h sRigidBodyData, NatNet 3.0-4.x
constexpr std::size_t kLabeledMarkerSize = 26;   // PacketClient.cpp labeled marker (3.x/4.x)
constexpr std::size_t kMarkerSize = 12; // 3 floats
constexpr std::size_t kServerNameSize = 256; // NatNetTypes.h sSender_Server

QByteArray emptyMessage(MessageId id)
{
    QByteArray data(static_cast<qsizetype>(kHeaderSize), '\0');
    const auto value = static_cast<std::uint16_t>(id);
    std::memcpy(data.data(), &value, sizeof value); // little-endian host (NatNetByteReader.h)
    return data; // nDataBytes stays 0
}

/// The payload of a message: the datagram cut to 4 + nDataBytes, after checking the id.
Result<std::span<const std::uint8_t>> messageBytes(std::span<const std::uint8_t> datagram, MessageId expected, const char *name)
{
    Result<Header> header = decodeHeader(datagram);
    if (!header)
        return header.error();
    if (header->messageId != static_cast<std::uint16_t>(expected))
        return makeError(QStringLiteral("%1 offset 0 (message id)").arg(QLatin1String(name)),
                         QStringLiteral("expected %1, got %2").arg(static_cast<int>(expected)).arg(header->messageId));
    return datagram.first(kHeaderSize + header->dataBytes);
}

/// v >= 4.1 puts an int32 byte count after each section's element count (PacketClient.cpp
/// UnpackDataSize).
int readSectionByteCount(ByteReader &r, const QString &section)
{
    const std::size_t at = r.offset();
    const auto bytes = r.read<std::int32_t>(section + QStringLiteral(" byte count"));
    if (r.failed())
        return 0;
    if (bytes < 0 || static_cast<std::size_t>(bytes) > r.remaining()) {
        r.fail(at, section + QStringLiteral(" byte count"), QStringLiteral("byte count %1 but %2 bytes left").arg(bytes).arg(r.remaining()));
        return 0;
    }
    return bytes;
}

/// A section a 4.1+ parser jumps over by its byte count (PacketClient.cpp); returns the element count.
int skipSection(ByteReader &r, const QString &section)
{
    const int count = r.readCount(section + QStringLiteral(" count"), 0);
    r.skip(static_cast<std::size_t>(readSectionByteCount(r, section)), section);
    return count;
}

// --- NatNet 3.0-4.0: every section before the suffix is walked (PacketClient.cpp) -------------------

int walkMarkerSets(ByteReader &r)
{
    const int sets = r.readCount(QStringLiteral("marker set count"), 5); // name NUL + int32
    for (int i = 0; i < sets && !r.failed(); ++i) {
        r.readCString(QStringLiteral("marker set %1 name").arg(i));
        const int markers = r.readCount(QStringLiteral("marker set %1 marker count").arg(i), kMarkerSize);
        r.skip(static_cast<std::size_t>(markers) * kMarkerSize, QStringLiteral("marker set %1 markers").arg(i));
    }
    return sets;
}

void walkSkeletons(ByteReader &r)
{
    const int skeletons = r.readCount(QStringLiteral("skeleton count"), 8);
    for (int i = 0; i < skeletons && !r.failed(); ++i) {
        r.read<std::int32_t>(QStringLiteral("skeleton %1 id").arg(i));
        const int bones = r.readCount(QStringLiteral("skeleton %1 bone count").arg(i), kRigidBodyRecordSize);
        r.skip(static_cast<std::size_t>(bones) * kRigidBodyRecordSize, QStringLiteral("skeleton %1 bones").arg(i));
    }
}

/// Force plates and devices share one shape (PacketClient.cpp).
void walkChannelSection(ByteReader &r, const QString &section)
{
    const int items = r.readCount(section + QStringLiteral(" count"), 8);
    for (int i = 0; i < items && !r.failed(); ++i) {
        r.read<std::int32_t>(QStringLiteral("%1 %2 id").arg(section).arg(i));
        const int channels = r.readCount(QStringLiteral("%1 %2 channel count").arg(section).arg(i), 4);
        for (int c = 0; c < channels && !r.failed(); ++c) {
            const int frames = r.readCount(QStringLiteral("%1 %2 channel %3 frame count").arg(section).arg(i).arg(c), 4);
            r.skip(static_cast<std::size_t>(frames) * 4, QStringLiteral("%1 %2 channel %3 values").arg(section).arg(i).arg(c));
        }
    }
}

void readRigidBodies(ByteReader &r, bool byteCounts, std::vector<RigidBodyRecord> &bodies)
{
    const std::size_t countAt = r.offset();
    const int count = r.readCount(QStringLiteral("rigid body count"), kRigidBodyRecordSize);
    if (byteCounts) {
        const std::size_t bytesAt = r.offset();
        const int bytes = readSectionByteCount(r, QStringLiteral("rigid body"));
        if (!r.failed() && static_cast<std::size_t>(bytes) != static_cast<std::size_t>(count) * kRigidBodyRecordSize)
            r.fail(bytesAt, QStringLiteral("rigid body byte count"),
                   QStringLiteral("%1 bytes for %2 rigid bodies (count at offset %3), expected %4")
                       .arg(bytes).arg(count).arg(countAt).arg(static_cast<std::size_t>(count) * kRigidBodyRecordSize));
    }
    for (int i = 0; i < count && !r.failed(); ++i) {
        RigidBodyRecord b;
        const QString name = QStringLiteral("rigid body %1 ").arg(i);
        b.id = r.read<std::int32_t>(name + QStringLiteral("id"));
        b.position = r.read<std::array<float, 3>>(name + QStringLiteral("position"));
        b.quaternion = r.read<std::array<float, 4>>(name + QStringLiteral("quaternion")); // x, y, z, w
        b.meanError = r.read<float>(name + QStringLiteral("mean error"));
        b.params = r.read<std::int16_t>(name + QStringLiteral("params"));
        bodies.push_back(b);
    }
}

/// The frame suffix for v >= 3.0 (PacketClient.cpp UnpackFrameSuffixData, NatNetTypes.h).
void readSuffix(ByteReader &r, bool precisionTimestamps, FrameTiming &t)
{
    t.timecode = r.read<std::uint32_t>(QStringLiteral("timecode"));
    t.timecodeSubframe = r.read<std::uint32_t>(QStringLiteral("timecode subframe"));
    t.timestamp = r.read<double>(QStringLiteral("timestamp"));
    t.cameraMidExposure = r.read<std::uint64_t>(QStringLiteral("camera mid-exposure timestamp"));
    t.cameraDataReceived = r.read<std::uint64_t>(QStringLiteral("camera data received timestamp"));
    t.transmit = r.read<std::uint64_t>(QStringLiteral("transmit timestamp"));
    if (precisionTimestamps) {
        t.precisionSeconds = r.read<std::uint32_t>(QStringLiteral("precision timestamp seconds"));
        t.precisionFractionalSeconds = r.read<std::uint32_t>(QStringLiteral("precision timestamp fraction"));
    }
    t.params = r.read<std::int16_t>(QStringLiteral("frame params"));
    const std::size_t tagAt = r.offset();
    const auto tag = r.read<std::int32_t>(QStringLiteral("end-of-data tag"));
    if (!r.failed() && tag != 0)
        r.fail(tagAt, QStringLiteral("end-of-data tag"), QStringLiteral("is %1, expected 0 (misaligned: wrong NatNet version?)").arg(tag));
    if (!r.failed() && r.remaining() != 0)
        r.fail(r.offset(), QStringLiteral("after end-of-data tag"),
               QStringLiteral("%1 bytes left over, nDataBytes promised more than the layout holds (wrong NatNet version?)").arg(r.remaining()));
}

} // namespace

Result<Header> decodeHeader(std::span<const std::uint8_t> datagram)
{
    ByteReader r(datagram, "NatNet header");
    Header h;
    h.messageId = r.read<std::uint16_t>(QStringLiteral("message id"));
    h.dataBytes = r.read<std::uint16_t>(QStringLiteral("nDataBytes"));
    if (r.failed())
        return r.error();
    if (h.dataBytes > r.remaining())
        return makeError(QStringLiteral("NatNet header offset 2 (nDataBytes)"),
                         QStringLiteral("truncated: promises %1 payload bytes, the datagram holds %2").arg(h.dataBytes).arg(r.remaining()));
    return h;
}

Result<ServerInfo> decodeServerInfo(std::span<const std::uint8_t> datagram)
{
    Result<std::span<const std::uint8_t>> bytes = messageBytes(datagram, MessageId::ServerInfo, "NAT_SERVERINFO");
    if (!bytes)
        return bytes.error();
    ByteReader r(*bytes, "NAT_SERVERINFO");
    r.skip(kHeaderSize, QStringLiteral("header"));
    ServerInfo info;
    const std::size_t nameAt = r.offset();
    r.skip(kServerNameSize, QStringLiteral("application name"));
    if (!r.failed()) {
        // Bytes after the first NUL are stale garbage (python_natnet serverinfo_packet_v3.bin): stop there.
        const auto *name = reinterpret_cast<const char *>(bytes->data() + nameAt);
        info.applicationName = QString::fromUtf8(name, static_cast<qsizetype>(qstrnlen(name, kServerNameSize)));
    }
    info.applicationVersion.parts = r.read<std::array<std::uint8_t, 4>>(QStringLiteral("application version"));
    info.natNetVersion.parts = r.read<std::array<std::uint8_t, 4>>(QStringLiteral("NatNet version"));
    // The connection fields exist from NatNet 3.0 (NatNetTypes.h sServerDescription); an older
    // server may stop here.
    if (!r.failed() && (info.natNetVersion.major() >= 3 || r.remaining() > 0)) {
        info.highResClockFrequency = r.read<std::uint64_t>(QStringLiteral("high-resolution clock frequency"));
        info.dataPort = r.read<std::uint16_t>(QStringLiteral("data port"));
        info.multicast = r.read<std::uint8_t>(QStringLiteral("multicast flag")) != 0;
        info.multicastGroup = r.read<std::array<std::uint8_t, 4>>(QStringLiteral("multicast group"));
        info.hasConnectionInfo = true;
    }
    if (r.failed())
        return r.error();
    return info;
}

Status decodeFrameOfData(std::span<const std::uint8_t> datagram, const Version &version, FrameOfData &out)
{
    Result<std::span<const std::uint8_t>> bytes = messageBytes(datagram, MessageId::FrameOfData, "NAT_FRAMEOFDATA");
    if (!bytes)
        return bytes.error();
    if (!version.atLeast(3, 0))
        return makeError(QStringLiteral("NAT_FRAMEOFDATA"),
                         QStringLiteral("NatNet %1 frames are not supported (3.0 or newer; Motive 2.0+)").arg(version.toString()));
    const bool v41 = version.atLeast(4, 1); // byte counts, assets, precision timestamps (PacketClient.cpp)
    ByteReader r(*bytes, "NAT_FRAMEOFDATA");
    r.skip(kHeaderSize, QStringLiteral("header"));
    out.rigidBodies.clear();
    out.frameNumber = r.read<std::int32_t>(QStringLiteral("frame number"));
    if (v41) {
        out.markerSetCount = skipSection(r, QStringLiteral("marker set"));
        skipSection(r, QStringLiteral("legacy marker"));
        readRigidBodies(r, true, out.rigidBodies);
        skipSection(r, QStringLiteral("skeleton"));
        skipSection(r, QStringLiteral("asset"));
        out.labeledMarkerCount = skipSection(r, QStringLiteral("labeled marker"));
        skipSection(r, QStringLiteral("force plate"));
        skipSection(r, QStringLiteral("device"));
    } else {
        out.markerSetCount = walkMarkerSets(r);
        const int legacy = r.readCount(QStringLiteral("legacy marker count"), kMarkerSize);
        r.skip(static_cast<std::size_t>(legacy) * kMarkerSize, QStringLiteral("legacy markers"));
        readRigidBodies(r, false, out.rigidBodies);
        walkSkeletons(r);
        out.labeledMarkerCount = r.readCount(QStringLiteral("labeled marker count"), kLabeledMarkerSize);
        r.skip(static_cast<std::size_t>(out.labeledMarkerCount) * kLabeledMarkerSize, QStringLiteral("labeled markers"));
        walkChannelSection(r, QStringLiteral("force plate"));
        walkChannelSection(r, QStringLiteral("device"));
    }
    readSuffix(r, v41, out.timing);
    if (r.failed())
        return r.error();
    return Done{};
}

Result<FrameOfData> decodeFrameOfData(std::span<const std::uint8_t> datagram, const Version &version)
{
    FrameOfData frame;
    Status status = decodeFrameOfData(datagram, version, frame);
    if (!status)
        return status.error();
    return frame;
}

QByteArray encodeConnect()
{
    return emptyMessage(MessageId::Connect);
}

QByteArray encodeKeepAlive()
{
    return emptyMessage(MessageId::KeepAlive);
}

QByteArray encodeDisconnect()
{
    return emptyMessage(MessageId::Disconnect);
}

} // namespace swarm::mocap::natnet

#pragma once

// Test-side NatNet encoder, written from the layouts of the NatNet SDK (NatNetTypes.h, PacketClient.cpp)
// independently of core/mocap's decoder: QDataStream little-endian, one function per message.
// It exists so the decoder and the client are tested against bytes they did not produce.

#include <QByteArray>
#include <QDataStream>
#include <QIODevice>
#include <QString>

#include <array>
#include <cstdint>
#include <vector>

namespace swarm::mocap::test {

struct TestRigidBody
{
    std::int32_t id = 1;
    std::array<float, 3> position{}; ///< Motive frame, y up
    std::array<float, 4> quaternion{0.0f, 0.0f, 0.0f, 1.0f}; ///< x, y, z, w
    float meanError = 0.0f;
    bool tracked = true;
};

struct TestMarkerSet
{
    QByteArray name;
    int markers = 0;
};

/// A frame's content; the sections a ground station skips get plausible filler.
struct TestFrame
{
    std::int32_t frameNumber = 0;
    std::vector<TestMarkerSet> markerSets;
    int legacyMarkers = 0;
    std::vector<TestRigidBody> bodies;
    std::vector<int> skeletonBones; ///< one entry per skeleton: its bone count
    int assets = 0; ///< 4.1+ only: assets with one rigid body and two markers each
    int labeledMarkers = 0;
    std::vector<std::vector<int>> forcePlates; ///< per plate, per channel: frame count
    std::vector<std::vector<int>> devices;
    std::uint32_t timecode = 0;
    std::uint32_t timecodeSubframe = 0;
    double timestamp = 0.0;
    std::uint64_t midExposure = 0;
    std::uint64_t dataReceived = 0;
    std::uint64_t transmit = 0;
    std::uint32_t precisionSeconds = 0;
    std::uint32_t precisionFraction = 0;
    std::int16_t params = 0;
};

class LittleEndianWriter
{
public:
    LittleEndianWriter() : m_stream(&m_bytes, QIODevice::WriteOnly)
    {
        m_stream.setByteOrder(QDataStream::LittleEndian);
        m_stream.setFloatingPointPrecision(QDataStream::SinglePrecision);
    }
    LittleEndianWriter &i16(std::int16_t v) { m_stream << static_cast<qint16>(v); return *this; }
    LittleEndianWriter &u16(std::uint16_t v) { m_stream << static_cast<quint16>(v); return *this; }
    LittleEndianWriter &i32(std::int32_t v) { m_stream << static_cast<qint32>(v); return *this; }
    LittleEndianWriter &u32(std::uint32_t v) { m_stream << static_cast<quint32>(v); return *this; }
    LittleEndianWriter &u64(std::uint64_t v) { m_stream << static_cast<quint64>(v); return *this; }
    LittleEndianWriter &u8(std::uint8_t v) { m_stream << static_cast<quint8>(v); return *this; }
    LittleEndianWriter &f32(float v) { m_stream << v; return *this; }
    LittleEndianWriter &f64(double v)
    {
        m_stream.setFloatingPointPrecision(QDataStream::DoublePrecision);
        m_stream << v;
        m_stream.setFloatingPointPrecision(QDataStream::SinglePrecision);
        return *this;
    }
    LittleEndianWriter &cstr(const QByteArray &s) { m_stream.writeRawData(s.constData(), static_cast<int>(s.size())); return u8(0); }
    LittleEndianWriter &raw(const QByteArray &b) { m_stream.writeRawData(b.constData(), static_cast<int>(b.size())); return *this; }
    const QByteArray &bytes() const { return m_bytes; }

private:
    QByteArray m_bytes;
    QDataStream m_stream;
};

/// Header (NatNetTypes.h sPacket): uint16 id, uint16 payload length, then the payload.
inline QByteArray message(std::uint16_t id, const QByteArray &payload)
{
    LittleEndianWriter w;
    w.u16(id).u16(static_cast<std::uint16_t>(payload.size())).raw(payload);
    return w.bytes();
}

struct TestServerInfo
{
    QByteArray name = "Motive";
    std::array<std::uint8_t, 4> appVersion{2, 1, 0, 0};
    std::array<std::uint8_t, 4> natNetVersion{3, 0, 0, 0};
    std::uint64_t clockFrequency = 3312787;
    std::uint16_t dataPort = 1511;
    bool multicast = true;
    std::array<std::uint8_t, 4> group{239, 255, 42, 99};
};

/// NAT_SERVERINFO (sSender_Server): 256-byte name field (stale bytes after the NUL, as Motive sends),
/// versions, then the 3.0+ connection fields. 279 bytes of payload.
inline QByteArray serverInfoMessage(const TestServerInfo &s)
{
    QByteArray name(256, 'x');
    name.replace(0, s.name.size() + 1, s.name + QByteArray(1, '\0'));
    name.replace(s.name.size() + 1, 3, QByteArray("ib\0", 3));
    LittleEndianWriter w;
    w.raw(name);
    for (std::uint8_t b : s.appVersion)
        w.u8(b);
    for (std::uint8_t b : s.natNetVersion)
        w.u8(b);
    w.u64(s.clockFrequency).u16(s.dataPort).u8(s.multicast ? 1 : 0);
    for (std::uint8_t b : s.group)
        w.u8(b);
    return message(1, w.bytes());
}

/// NAT_FRAMEOFDATA (PacketClient.cpp UnpackFrameData) for NatNet 3.0-4.0 or, with byteCounts, 4.1+.
inline QByteArray frameMessage(const TestFrame &f, bool v41)
{
    // Each section: count, [4.1+: byte count of what follows], the records.
    auto section = [v41](LittleEndianWriter &out, int count, const QByteArray &records) {
        out.i32(count);
        if (v41)
            out.i32(static_cast<std::int32_t>(records.size()));
        out.raw(records);
    };
    auto rigidBodyRecord = [](LittleEndianWriter &w, const TestRigidBody &b) {
        w.i32(b.id);
        for (float p : b.position)
            w.f32(p);
        for (float q : b.quaternion)
            w.f32(q);
        w.f32(b.meanError).i16(b.tracked ? 1 : 0);
    };
    LittleEndianWriter out;
    out.i32(f.frameNumber);
    {
        LittleEndianWriter w;
        for (const TestMarkerSet &set : f.markerSets) {
            w.cstr(set.name).i32(set.markers);
            for (int m = 0; m < set.markers * 3; ++m)
                w.f32(0.25f * static_cast<float>(m));
        }
        section(out, static_cast<int>(f.markerSets.size()), w.bytes());
    }
    {
        LittleEndianWriter w;
        for (int m = 0; m < f.legacyMarkers * 3; ++m)
            w.f32(-1.5f);
        section(out, f.legacyMarkers, w.bytes());
    }
    {
        LittleEndianWriter w;
        for (const TestRigidBody &b : f.bodies)
            rigidBodyRecord(w, b);
        section(out, static_cast<int>(f.bodies.size()), w.bytes());
    }
    {
        LittleEndianWriter w;
        for (std::size_t s = 0; s < f.skeletonBones.size(); ++s) {
            w.i32(static_cast<std::int32_t>(s) + 100).i32(f.skeletonBones[s]);
            for (int b = 0; b < f.skeletonBones[s]; ++b)
                rigidBodyRecord(w, TestRigidBody{static_cast<std::int32_t>(((s + 100) << 16) | static_cast<std::size_t>(b)), {9.f, 9.f, 9.f}, {0.f, 0.f, 0.f, 1.f}, 0.f, true});
        }
        section(out, static_cast<int>(f.skeletonBones.size()), w.bytes());
    }
    if (v41) {
        LittleEndianWriter w;
        for (int a = 0; a < f.assets; ++a) {
            w.i32(a + 200).i32(1); // asset id, one rigid body (38 bytes)
            w.i32(7).f32(1.f).f32(2.f).f32(3.f).f32(0.f).f32(0.f).f32(0.f).f32(1.f).f32(0.001f).i16(1);
            w.i32(2); // two markers (26 bytes each)
            for (int m = 0; m < 2; ++m)
                w.i32(m).f32(1.f).f32(2.f).f32(3.f).f32(0.01f).i16(0).f32(0.0001f);
        }
        section(out, f.assets, w.bytes());
    }
    {
        LittleEndianWriter w;
        for (int m = 0; m < f.labeledMarkers; ++m)
            w.i32(0x00020001 + m).f32(0.1f).f32(0.2f).f32(0.3f).f32(0.014f).i16(0x04).f32(0.0002f);
        section(out, f.labeledMarkers, w.bytes());
    }
    for (const auto *items : {&f.forcePlates, &f.devices}) {
        LittleEndianWriter w;
        for (std::size_t i = 0; i < items->size(); ++i) {
            w.i32(static_cast<std::int32_t>(i) + 1).i32(static_cast<std::int32_t>((*items)[i].size()));
            for (int frames : (*items)[i]) {
                w.i32(frames);
                for (int k = 0; k < frames; ++k)
                    w.f32(3.5f);
            }
        }
        section(out, static_cast<int>(items->size()), w.bytes());
    }
    out.u32(f.timecode).u32(f.timecodeSubframe).f64(f.timestamp).u64(f.midExposure).u64(f.dataReceived).u64(f.transmit);
    if (v41)
        out.u32(f.precisionSeconds).u32(f.precisionFraction);
    out.i16(f.params).i32(0); // frame params, end-of-data tag
    return message(7, out.bytes());
}

/// The fixture's rigid body (mje-nz/python_natnet test_data/mocapframe_packet_v3.bin, frame
/// 162734, Motive 2.1 / NatNet 3.0).
inline TestRigidBody fixtureRigidBody()
{
    return TestRigidBody{2, {0.1744466f, 1.4471314f, -0.7343040f}, {-0.0545942f, 0.5099482f, 0.0437036f, -0.8573577f}, 0.000515f, true};
}

} // namespace swarm::mocap::test

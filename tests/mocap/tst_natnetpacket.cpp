// core/mocap/NatNetPacket: NAT_SERVERINFO and NAT_FRAMEOFDATA (3.0 and 4.1) decoded from fixed
// byte vectors written out from the NatNet SDK's layouts (NatNetSdkFrames.h, every decoded field
// asserted), and from bytes of the test's own encoder (NatNetTestWriter.h) for the many shapes;
// truncated, inconsistent and random datagrams give errors that name the field and offset.

#include "NatNetSdkFrames.h"
#include "NatNetTestWriter.h"

#include "mocap/NatNetPacket.h"

#include <QRandomGenerator>
#include <QTest>

using namespace swarm::mocap;
using namespace swarm::mocap::test;

namespace {

natnet::Version version(int major, int minor)
{
    natnet::Version v;
    v.parts = {static_cast<std::uint8_t>(major), static_cast<std::uint8_t>(minor), 0, 0};
    return v;
}

/// The python_natnet fixture frame's shape (test_data/mocapframe_packet_v3.bin): 5 legacy markers,
/// 1 rigid body, 6 labeled markers, frame 162734, its timing.
TestFrame fixtureFrame()
{
    TestFrame f;
    f.frameNumber = 162734;
    f.legacyMarkers = 5;
    f.bodies = {fixtureRigidBody()};
    f.labeledMarkers = 6;
    f.timestamp = 1356.117;
    f.midExposure = 1416497730518;
    f.dataReceived = 1416497745808;
    f.transmit = 1416497748722;
    return f;
}

/// Every section populated, two bodies: the decoder must walk (3.x) or skip (4.1) the rest.
TestFrame busyFrame()
{
    TestFrame f = fixtureFrame();
    f.frameNumber = 4242;
    f.markerSets = {{"FakeTree", 5}, {"all", 5}, {"", 0}};
    f.bodies.push_back(TestRigidBody{7, {-1.25f, 0.5f, 2.0f}, {0.0f, 0.7071068f, 0.0f, 0.7071068f}, 0.0021f, false});
    f.skeletonBones = {3, 1};
    f.assets = 2;
    f.labeledMarkers = 4;
    f.forcePlates = {{2, 0, 1}};
    f.devices = {{1}, {}};
    f.timecode = 0x01020304;
    f.timecodeSubframe = 5;
    f.precisionSeconds = 1765000000;
    f.precisionFraction = 123456;
    f.params = 0x01;
    return f;
}

std::span<const std::uint8_t> bytes(const QByteArray &b)
{
    return natnet::bytesOf(b);
}

/// A copy with nDataBytes rewritten to match a cut datagram (a "consistent" short packet).
QByteArray cutTo(QByteArray datagram, qsizetype length)
{
    datagram.truncate(length);
    if (length >= 4) {
        const auto payload = static_cast<std::uint16_t>(length - 4);
        datagram[2] = static_cast<char>(payload & 0xff);
        datagram[3] = static_cast<char>(payload >> 8);
    }
    return datagram;
}

void overwriteInt32(QByteArray &datagram, qsizetype offset, std::int32_t value)
{
    for (int i = 0; i < 4; ++i)
        datagram[offset + i] = static_cast<char>((static_cast<std::uint32_t>(value) >> (8 * i)) & 0xff);
}

} // namespace

class TestNatNetPacket : public QObject
{
    Q_OBJECT

private slots:
    void serverInfoVector()
    {
        // python_natnet serverinfo_packet_v3.bin: Motive 2.1.0.0, NatNet 3.0.0.0, 3 312 787 Hz,
        // port 1511, multicast.
        const QByteArray datagram = serverInfoMessage(TestServerInfo{});
        QCOMPARE(datagram.size(), 283);
        const auto info = natnet::decodeServerInfo(bytes(datagram));
        QVERIFY2(info.ok(), qPrintable(info.ok() ? QString() : info.error().toString()));
        QCOMPARE(info->applicationName, QStringLiteral("Motive")); // stops at the NUL, ignores "ib"
        QCOMPARE(info->applicationVersion.toString(), QStringLiteral("2.1.0.0"));
        QCOMPARE(info->natNetVersion.toString(), QStringLiteral("3.0.0.0"));
        QCOMPARE(info->highResClockFrequency, std::uint64_t{3312787});
        QCOMPARE(info->dataPort, std::uint16_t{1511});
        QVERIFY(info->multicast);
        QCOMPARE(info->multicastGroupString(), QStringLiteral("239.255.42.99"));
        QVERIFY(info->hasConnectionInfo);
    }

    void serverInfoErrors_data()
    {
        QTest::addColumn<QByteArray>("datagram");
        QTest::addColumn<QString>("expected");
        const QByteArray good = serverInfoMessage(TestServerInfo{});
        QTest::newRow("empty") << QByteArray() << QStringLiteral("NatNet header offset 0 (message id)");
        QTest::newRow("header only, promises 279") << good.left(4) << QStringLiteral("offset 2 (nDataBytes)");
        QTest::newRow("name cut") << cutTo(good, 100) << QStringLiteral("NAT_SERVERINFO offset 4 (application name)");
        QTest::newRow("3.0 without connection fields") << cutTo(good, 268) << QStringLiteral("offset 268 (high-resolution clock frequency)");
        QTest::newRow("group cut") << cutTo(good, 281) << QStringLiteral("offset 279 (multicast group)");
        QTest::newRow("a frame, not server info") << frameMessage(fixtureFrame(), false) << QStringLiteral("NAT_SERVERINFO offset 0 (message id)");
    }
    void serverInfoErrors()
    {
        QFETCH(QByteArray, datagram);
        QFETCH(QString, expected);
        const auto info = natnet::decodeServerInfo(bytes(datagram));
        QVERIFY(!info.ok());
        QVERIFY2(info.error().toString().contains(expected), qPrintable(info.error().toString()));
    }

    void sdkFrame30()
    {
        // NatNetSdkFrames.h: the values below are the ones its rows name, not the encoder's.
        const auto frame = natnet::decodeFrameOfData(kSdkFrame30, version(3, 0));
        QVERIFY2(frame.ok(), qPrintable(frame.ok() ? QString() : frame.error().toString()));
        QCOMPARE(frame->frameNumber, 162735);
        QCOMPARE(frame->markerSetCount, 1);
        QCOMPARE(frame->labeledMarkerCount, 2);
        QCOMPARE(frame->rigidBodies.size(), std::size_t{1});
        const natnet::RigidBodyRecord &body = frame->rigidBodies[0];
        QCOMPARE(body.id, 7);
        QCOMPARE(body.position, (std::array<float, 3>{0.25f, 1.5f, -0.5f}));
        QCOMPARE(body.quaternion, (std::array<float, 4>{0.5f, -0.5f, 0.5f, 0.5f}));
        QCOMPARE(body.meanError, 0.0078125f);
        QCOMPARE(body.params, std::int16_t{0x0001});
        QVERIFY(body.trackingValid());
        const natnet::FrameTiming &t = frame->timing;
        QCOMPARE(t.timecode, 0x0a0b0c0du);
        QCOMPARE(t.timecodeSubframe, 3u);
        QCOMPARE(t.timestamp, 1356.125);
        QCOMPARE(t.cameraMidExposure, std::uint64_t{1416497730518});
        QCOMPARE(t.cameraDataReceived, std::uint64_t{1416497745808});
        QCOMPARE(t.transmit, std::uint64_t{1416497748722});
        QCOMPARE(t.precisionSeconds, 0u); // not in a 3.0 suffix
        QCOMPARE(t.precisionFractionalSeconds, 0u);
        QCOMPARE(t.params, std::int16_t{0x0003});
    }

    void sdkFrame41()
    {
        const auto frame = natnet::decodeFrameOfData(kSdkFrame41, version(4, 1));
        QVERIFY2(frame.ok(), qPrintable(frame.ok() ? QString() : frame.error().toString()));
        QCOMPARE(frame->frameNumber, 918273);
        QCOMPARE(frame->markerSetCount, 1);
        QCOMPARE(frame->labeledMarkerCount, 2);
        QCOMPARE(frame->rigidBodies.size(), std::size_t{2});
        const natnet::RigidBodyRecord &first = frame->rigidBodies[0];
        QCOMPARE(first.id, 7);
        QCOMPARE(first.position, (std::array<float, 3>{0.25f, 1.5f, -0.5f}));
        QCOMPARE(first.quaternion, (std::array<float, 4>{0.5f, -0.5f, 0.5f, 0.5f}));
        QCOMPARE(first.meanError, 0.0078125f);
        QCOMPARE(first.params, std::int16_t{0x0001});
        QVERIFY(first.trackingValid());
        const natnet::RigidBodyRecord &second = frame->rigidBodies[1];
        QCOMPARE(second.id, 9);
        QCOMPARE(second.position, (std::array<float, 3>{-1.25f, 0.125f, 3.0f}));
        QCOMPARE(second.quaternion, (std::array<float, 4>{-0.5f, 0.5f, 0.5f, 0.5f}));
        QCOMPARE(second.meanError, 0.001953125f);
        QCOMPARE(second.params, std::int16_t{0x0002});
        QVERIFY(!second.trackingValid()); // bit 0 clear
        const natnet::FrameTiming &t = frame->timing;
        QCOMPARE(t.timecode, 0x0a0b0c0du);
        QCOMPARE(t.timecodeSubframe, 3u);
        QCOMPARE(t.timestamp, 2712.25);
        QCOMPARE(t.cameraMidExposure, std::uint64_t{1416497730518});
        QCOMPARE(t.cameraDataReceived, std::uint64_t{1416497745808});
        QCOMPARE(t.transmit, std::uint64_t{1416497748722});
        QCOMPARE(t.precisionSeconds, 1765000000u);
        QCOMPARE(t.precisionFractionalSeconds, 0x80000000u);
        QCOMPARE(t.params, std::int16_t{0x0003});
    }

    void sdkFramesReadWithTheOtherLayoutFail()
    {
        // The byte counts and the asset section are what tell 4.1 from 3.0: each read as the
        // other misaligns and is refused, never decoded into plausible numbers.
        QVERIFY(!natnet::decodeFrameOfData(kSdkFrame30, version(4, 1)).ok());
        QVERIFY(!natnet::decodeFrameOfData(kSdkFrame41, version(3, 0)).ok());
        QVERIFY(!natnet::decodeFrameOfData(kSdkFrame41, version(4, 0)).ok());
    }

    void frameSizesMatchTheFactSheet()
    {
        // Rigid-bodies-only 82 + 38 N (3.0-4.0), 126 + 38 N (4.1+) (docs/mocap.md); the fixture is 336 B.
        TestFrame f;
        f.bodies = {fixtureRigidBody(), fixtureRigidBody(), fixtureRigidBody(), fixtureRigidBody()};
        QCOMPARE(frameMessage(f, false).size(), 82 + 38 * 4); // the UDP payload: NatNet header included
        QCOMPARE(frameMessage(f, true).size(), 126 + 38 * 4);
        QCOMPARE(frameMessage(fixtureFrame(), false).size(), 336);
    }

    void decodeFrame_data()
    {
        QTest::addColumn<int>("major");
        QTest::addColumn<int>("minor");
        QTest::addColumn<bool>("busy");
        QTest::newRow("3.0 fixture shape") << 3 << 0 << false;
        QTest::newRow("3.1 fixture shape") << 3 << 1 << false;
        QTest::newRow("4.0 fixture shape") << 4 << 0 << false;
        QTest::newRow("4.1 fixture shape") << 4 << 1 << false;
        QTest::newRow("4.2 fixture shape") << 4 << 2 << false;
        QTest::newRow("3.0 every section") << 3 << 0 << true;
        QTest::newRow("4.1 every section") << 4 << 1 << true;
    }
    void decodeFrame()
    {
        QFETCH(int, major);
        QFETCH(int, minor);
        QFETCH(bool, busy);
        const bool v41 = major > 4 || (major == 4 && minor >= 1);
        const TestFrame source = busy ? busyFrame() : fixtureFrame();
        const QByteArray datagram = frameMessage(source, v41);
        const auto frame = natnet::decodeFrameOfData(bytes(datagram), version(major, minor));
        QVERIFY2(frame.ok(), qPrintable(frame.ok() ? QString() : frame.error().toString()));
        QCOMPARE(frame->frameNumber, source.frameNumber);
        QCOMPARE(frame->markerSetCount, static_cast<int>(source.markerSets.size()));
        QCOMPARE(frame->labeledMarkerCount, source.labeledMarkers);
        QCOMPARE(frame->rigidBodies.size(), source.bodies.size());
        for (std::size_t i = 0; i < source.bodies.size(); ++i) {
            const natnet::RigidBodyRecord &got = frame->rigidBodies[i];
            const TestRigidBody &want = source.bodies[i];
            QCOMPARE(got.id, want.id);
            for (int k = 0; k < 3; ++k)
                QCOMPARE(got.position[static_cast<std::size_t>(k)], want.position[static_cast<std::size_t>(k)]);
            for (int k = 0; k < 4; ++k)
                QCOMPARE(got.quaternion[static_cast<std::size_t>(k)], want.quaternion[static_cast<std::size_t>(k)]);
            QCOMPARE(got.meanError, want.meanError);
            QCOMPARE(got.trackingValid(), want.tracked);
        }
        const natnet::FrameTiming &t = frame->timing;
        QCOMPARE(t.timecode, source.timecode);
        QCOMPARE(t.timecodeSubframe, source.timecodeSubframe);
        QCOMPARE(t.timestamp, source.timestamp);
        QCOMPARE(t.cameraMidExposure, source.midExposure);
        QCOMPARE(t.cameraDataReceived, source.dataReceived);
        QCOMPARE(t.transmit, source.transmit);
        QCOMPARE(t.precisionSeconds, v41 ? source.precisionSeconds : 0u);
        QCOMPARE(t.precisionFractionalSeconds, v41 ? source.precisionFraction : 0u);
        QCOMPARE(t.params, source.params);
    }

    void frameErrors_data()
    {
        QTest::addColumn<QByteArray>("datagram");
        QTest::addColumn<int>("major");
        QTest::addColumn<int>("minor");
        QTest::addColumn<QString>("expected");
        const QByteArray v30 = frameMessage(fixtureFrame(), false);
        const QByteArray v41 = frameMessage(fixtureFrame(), true);
        // 3.0 offsets as in the python_natnet fixture: nRB@76, RB id@80, pos@84, quat@96, labeled
        // count@122, timecode@290, eod@332.
        QTest::newRow("3.0 header only") << v30.left(4) << 3 << 0 << QStringLiteral("NatNet header offset 2 (nDataBytes)");
        QTest::newRow("3.0 no frame number") << cutTo(v30, 6) << 3 << 0 << QStringLiteral("NAT_FRAMEOFDATA offset 4 (frame number)");
        QTest::newRow("3.0 cut in rigid body position") << cutTo(v30, 90) << 3 << 0
                                                        << QStringLiteral("NAT_FRAMEOFDATA offset 76 (rigid body count): count 1 needs at least 38 bytes, 10 left");
        QTest::newRow("3.0 cut in suffix") << cutTo(v30, 300) << 3 << 0 << QStringLiteral("NAT_FRAMEOFDATA offset 298 (timestamp): truncated");
        QTest::newRow("3.0 no end tag") << cutTo(v30, 334) << 3 << 0 << QStringLiteral("offset 332 (end-of-data tag): truncated");
        QTest::newRow("3.0 datagram shorter than nDataBytes") << v30.left(200) << 3 << 0
                                                              << QStringLiteral("NatNet header offset 2 (nDataBytes): truncated: promises 332 payload bytes, the datagram holds 196");
        QByteArray negative = v30;
        overwriteInt32(negative, 76, -1097420973);
        QTest::newRow("3.0 negative rigid body count") << negative << 3 << 0 << QStringLiteral("offset 76 (rigid body count): negative count -1097420973");
        QByteArray huge = v30;
        overwriteInt32(huge, 122, 1000);
        QTest::newRow("3.0 labeled count too large") << huge << 3 << 0 << QStringLiteral("offset 122 (labeled marker count): count 1000");
        QByteArray tag = v30;
        overwriteInt32(tag, 332, 77);
        QTest::newRow("3.0 end tag not zero") << tag << 3 << 0 << QStringLiteral("offset 332 (end-of-data tag): is 77, expected 0");
        QByteArray longer = v30 + QByteArray(8, '\0');
        longer[2] = static_cast<char>((longer.size() - 4) & 0xff);
        longer[3] = static_cast<char>((longer.size() - 4) >> 8);
        QTest::newRow("3.0 bytes after the end tag") << longer << 3 << 0 << QStringLiteral("offset 336 (after end-of-data tag): 8 bytes left over");
        QTest::newRow("4.1 frame read as 3.0") << v41 << 3 << 0 << QStringLiteral("NAT_FRAMEOFDATA offset");
        QTest::newRow("3.0 frame read as 4.1") << v30 << 4 << 1 << QStringLiteral("NAT_FRAMEOFDATA offset");
        QTest::newRow("2.9 refused") << v30 << 2 << 9 << QStringLiteral("NatNet 2.9.0.0 frames are not supported");
        QTest::newRow("4.1 cut in rigid bodies") << cutTo(v41, 100) << 4 << 1 << QStringLiteral("NAT_FRAMEOFDATA offset 84 (rigid body count)");
        QByteArray bodyBytes = v41;
        overwriteInt32(bodyBytes, 88, 40); // 4.1 layout: frame@4, sets@8/12, legacy@16/20 + 60, RB count@84, bytes@88
        QTest::newRow("4.1 rigid body byte count wrong") << bodyBytes << 4 << 1 << QStringLiteral("offset 88 (rigid body byte count): 40 bytes for 1 rigid bodies");
        QByteArray skip = v41;
        overwriteInt32(skip, 20, 5000);
        QTest::newRow("4.1 legacy byte count beyond the packet") << skip << 4 << 1 << QStringLiteral("offset 20 (legacy marker byte count): byte count 5000");
        QTest::newRow("server info is not a frame") << serverInfoMessage(TestServerInfo{}) << 3 << 0 << QStringLiteral("NAT_FRAMEOFDATA offset 0 (message id): expected 7, got 1");
    }
    void frameErrors()
    {
        QFETCH(QByteArray, datagram);
        QFETCH(int, major);
        QFETCH(int, minor);
        QFETCH(QString, expected);
        const auto frame = natnet::decodeFrameOfData(bytes(datagram), version(major, minor));
        QVERIFY(!frame.ok());
        QVERIFY2(frame.error().toString().contains(expected), qPrintable(frame.error().toString()));
    }

    void randomBytesNeverCrash_data()
    {
        QTest::addColumn<bool>("v41");
        QTest::newRow("3.0") << false;
        QTest::newRow("4.1") << true;
    }
    void randomBytesNeverCrash()
    {
        // Random payloads behind a frame header, and random bit flips of a real frame: every one
        // decodes or returns an error; none reads out of bounds (run under ASan too).
        QFETCH(bool, v41);
        QRandomGenerator random(20261214);
        const QByteArray real = frameMessage(busyFrame(), v41);
        int errors = 0;
        for (int i = 0; i < 4000; ++i) {
            QByteArray datagram;
            if (i % 2 == 0) {
                const qsizetype length = random.bounded(0, 600);
                datagram.resize(length);
                for (char &c : datagram)
                    c = static_cast<char>(random.bounded(256));
                if (length >= 4) {
                    datagram[0] = 7;
                    datagram[1] = 0;
                }
            } else {
                datagram = real;
                for (int flips = 0; flips < 3; ++flips)
                    datagram[random.bounded(static_cast<int>(datagram.size()))] ^= static_cast<char>(1 << random.bounded(8));
            }
            const auto frame = natnet::decodeFrameOfData(bytes(datagram), version(v41 ? 4 : 3, v41 ? 1 : 0));
            if (!frame.ok()) {
                ++errors;
                QVERIFY2(frame.error().where.contains(QStringLiteral(" offset ")), qPrintable(frame.error().toString()));
            }
        }
        QVERIFY(errors > 2000); // almost every random payload is caught
    }

    void clientMessages()
    {
        // NatNetTypes.h: NAT_CONNECT (0) and NAT_KEEPALIVE (10) with empty payloads.
        QCOMPARE(natnet::encodeConnect(), QByteArray("\x00\x00\x00\x00", 4));
        QCOMPARE(natnet::encodeKeepAlive(), QByteArray("\x0a\x00\x00\x00", 4));
        QCOMPARE(natnet::encodeDisconnect(), QByteArray("\x09\x00\x00\x00", 4));
    }
};

QTEST_GUILESS_MAIN(TestNatNetPacket)
#include "tst_natnetpacket.moc"

// core/mocap/NatNetClient end to end over loopback UDP against FakeMotiveServer (unicast, ephemeral
// ports): the handshake, the measured frame rate, keep-latest, z-up poses, a silent server, garbage
// datagrams, keep-alives and a bounded stop.

#include "FakeMotiveSettings.h"

#include "mocap/NatNetClient.h"

#include <QElapsedTimer>
#include <QRandomGenerator>
#include <QUdpSocket>
#include <QTest>

#include <cmath>
#include <thread>

using namespace swarm::mocap;
using namespace swarm::mocap::test;
using namespace std::chrono_literals;

namespace {

NatNetSettings settingsFor(const FakeMotiveServer &server) { return unicastSettingsFor(server, 1000ms); }

template <typename Predicate>
bool waitFor(Predicate done, std::chrono::milliseconds timeout)
{
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!done()) {
        if (std::chrono::steady_clock::now() > deadline)
            return false;
        std::this_thread::sleep_for(2ms);
    }
    return true;
}

QString text(const swarm::Status &s)
{
    return s.ok() ? QString() : s.error().toString();
}

} // namespace

class TestNatNetClient : public QObject
{
    Q_OBJECT

private slots:
    void handshakeReadsServerInfo_data()
    {
        QTest::addColumn<int>("major");
        QTest::addColumn<int>("minor");
        QTest::newRow("NatNet 3.0") << 3 << 0;
        QTest::newRow("NatNet 4.1") << 4 << 1;
    }
    void handshakeReadsServerInfo()
    {
        QFETCH(int, major);
        QFETCH(int, minor);
        FakeMotiveServer::Options options;
        options.info.natNetVersion = {static_cast<std::uint8_t>(major), static_cast<std::uint8_t>(minor), 0, 0};
        options.v41 = major == 4 && minor >= 1;
        FakeMotiveServer server(options);
        NatNetClient client(settingsFor(server));
        QVERIFY2(client.start().ok(), "start");
        QVERIFY(client.isRunning());
        const NatNetStatistics s = client.statistics();
        QVERIFY(s.serverInfo.has_value());
        QCOMPARE(s.serverInfo->applicationName, QStringLiteral("Motive"));
        QCOMPARE(s.serverInfo->natNetVersion.major(), major);
        QCOMPARE(s.serverInfo->highResClockFrequency, std::uint64_t{3312787});
        QVERIFY(!s.multicast);
        // Frames of that version decode and the bodies arrive in the z-up frame.
        QVERIFY(waitFor([&] { return client.statistics().framesReceived >= 5; }, 1000ms));
        MocapFrame frame;
        QVERIFY(client.takeLatest(frame));
        QCOMPARE(frame.bodies.size(), std::size_t{3});
        const RigidBodyPose *body3 = frame.body(3);
        QVERIFY(body3 != nullptr);
        // Motive (0.001 n, 1, 3) -> world (0.001 n, -3, 1).
        QVERIFY(std::abs(body3->position.x() - 0.001 * static_cast<double>(frame.frameNumber)) < 1e-6);
        QVERIFY(std::abs(body3->position.y() + 3.0) < 1e-6);
        QVERIFY(std::abs(body3->position.z() - 1.0) < 1e-6);
        QVERIFY(body3->tracked);
        QVERIFY(frame.arrivalTime > 0.0);
        QVERIFY(frame.captureTime < frame.arrivalTime); // minus the 5.5 ms system latency
        QCOMPARE(client.statistics().decodeErrors, std::uint64_t{0});
        QCOMPARE(client.statistics().rigidBodyIdsSeen, (std::vector<int>{1, 2, 3}));
    }

    void measuredRateMatches120Hz()
    {
        FakeMotiveServer::Options options;
        options.frameRate = 120.0;
        options.frameCount = 60; // 0.5 s
        FakeMotiveServer server(options);
        NatNetClient client(settingsFor(server));
        QVERIFY2(client.start().ok(), "start");
        QVERIFY(waitFor([&] { return server.framesSent() >= 60; }, 2000ms));
        std::this_thread::sleep_for(50ms);
        const NatNetStatistics s = client.statistics();
        qInfo("frames %llu, rate over the last second %.2f Hz, mean %.2f Hz, missed %llu", static_cast<unsigned long long>(s.framesReceived),
              s.frameRate, s.meanFrameRate(), static_cast<unsigned long long>(s.missedFrames));
        QCOMPARE(s.framesReceived, std::uint64_t{60});
        QCOMPARE(s.missedFrames, std::uint64_t{0});
        QVERIFY2(std::abs(s.frameRate - 120.0) < 12.0, qPrintable(QString::number(s.frameRate)));
        QVERIFY2(std::abs(s.meanFrameRate() - 120.0) < 12.0, qPrintable(QString::number(s.meanFrameRate())));
        // A second after the stream ends the one-second rate falls to zero.
        QVERIFY(waitFor([&] { return client.statistics().frameRate == 0.0; }, 1500ms));
    }

    void keepLatestReturnsNewest()
    {
        FakeMotiveServer::Options options;
        options.frameCount = 1; // one paced frame, then a burst
        FakeMotiveServer server(options);
        NatNetClient client(settingsFor(server));
        QVERIFY2(client.start().ok(), "start");
        QVERIFY(waitFor([&] { return client.statistics().framesReceived >= 1; }, 1000ms));
        server.burst(200); // frames 1..200 back to back while nobody takes
        QVERIFY(waitFor([&] { return client.statistics().framesReceived >= 201; }, 2000ms));
        MocapFrame frame;
        QVERIFY(client.takeLatest(frame));
        QCOMPARE(frame.frameNumber, std::uint64_t{200});
        QVERIFY(!client.takeLatest(frame)); // taken: nothing newer, no backlog
        QCOMPARE(frame.frameNumber, std::uint64_t{200});
    }

    void silentServerFailsWithinTimeout()
    {
        FakeMotiveServer::Options options;
        options.answerConnect = false;
        FakeMotiveServer server(options);
        NatNetSettings settings = settingsFor(server);
        settings.serverInfoTimeout = 300ms;
        NatNetClient client(settings);
        QElapsedTimer timer;
        timer.start();
        const swarm::Status started = client.start();
        const qint64 elapsed = timer.elapsed();
        QVERIFY(!started.ok());
        qInfo("start() failed after %lld ms: %s", elapsed, qPrintable(started.error().toString()));
        QVERIFY(elapsed >= 290 && elapsed < 600);
        QVERIFY(started.error().toString().contains(QStringLiteral("127.0.0.1:%1").arg(server.commandPort())));
        QVERIFY(started.error().toString().contains(QStringLiteral("NAT_SERVERINFO")));
        QVERIFY(server.connectsReceived() >= 1); // it did ask (and asked again after 500 ms at most)
        QVERIFY(!client.isRunning());
        MocapFrame frame;
        QVERIFY(!client.takeLatest(frame));
    }

    void badSettingsFailBeforeTheNetwork()
    {
        NatNetSettings settings;
        settings.multicastGroup = QStringLiteral("10.0.0.1");
        NatNetClient client(settings);
        const swarm::Status started = client.start();
        QVERIFY(!started.ok());
        QVERIFY(started.error().toString().startsWith(QStringLiteral("multicast group")));
    }

    void garbageIsCountedNotFatal()
    {
        FakeMotiveServer::Options options;
        options.frameRate = 200.0;
        FakeMotiveServer server(options);
        NatNetClient client(settingsFor(server));
        QVERIFY2(client.start().ok(), "start");
        QVERIFY(waitFor([&] { return client.statistics().framesReceived >= 3; }, 1000ms));
        const QByteArray good = frameMessage(FakeMotiveServer::defaultFrame(5), false);
        QByteArray badTag = good;
        badTag[badTag.size() - 4] = 9; // end-of-data tag 9
        const QByteArray garbage[] = {
            QByteArray("\x07\x00", 2), // shorter than a header
            QByteArray("\x07\x00\xff\x00xyz", 7), // promises 255 bytes
            good.left(40), // cut, nDataBytes still says the whole frame
            badTag,
            QByteArray("\x34\x12\x00\x00", 4), // unknown message id 0x1234
            QByteArray(300, '\xee'),
        };
        for (int round = 0; round < 10; ++round) {
            for (const QByteArray &g : garbage)
                server.inject(g);
        }
        server.inject(QByteArray("\x08\x00\x03\x00hi\0", 7)); // NAT_MESSAGESTRING: fine, not a frame
        QVERIFY(waitFor([&] { return client.statistics().decodeErrors >= 60; }, 2000ms));
        const std::uint64_t framesBefore = client.statistics().framesReceived;
        QVERIFY(waitFor([&] { return client.statistics().framesReceived >= framesBefore + 10; }, 1000ms));
        const NatNetStatistics s = client.statistics();
        QCOMPARE(s.decodeErrors, std::uint64_t{60});
        QCOMPARE(s.otherMessages, std::uint64_t{1});
        // Kinds are message + field (numbers as '#'): each is logged once, all are counted.
        QCOMPARE(s.decodeErrorsByKind.size(), 3);
        QCOMPARE(s.decodeErrorsByKind.value(QStringLiteral("NatNet header offset # (nDataBytes)")), std::uint64_t{40}); // 0xeeee promises 61166 bytes
        QCOMPARE(s.decodeErrorsByKind.value(QStringLiteral("NatNet header offset # (message id)")), std::uint64_t{10});
        QCOMPARE(s.decodeErrorsByKind.value(QStringLiteral("NAT_FRAMEOFDATA offset # (end-of-data tag)")), std::uint64_t{10});
        QVERIFY(client.isRunning());
    }

    void keepAlivesInUnicast()
    {
        FakeMotiveServer server(FakeMotiveServer::Options{});
        NatNetSettings settings = settingsFor(server);
        settings.keepAliveInterval = 100ms;
        NatNetClient client(settings);
        QVERIFY2(client.start().ok(), "start");
        QVERIFY(waitFor([&] { return server.keepAlivesReceived() >= 4; }, 1000ms));
        QVERIFY(waitFor([&] { return client.statistics().keepAlivesSent >= 4; }, 200ms)); // counted after the send returns
        client.stop();
        QVERIFY(waitFor([&] { return server.disconnectsReceived() == 1; }, 500ms));
    }

    void multicastOnLoopback()
    {
        // Motive's default transport: the server advertises group and data port in
        // NAT_SERVERINFO, the client joins the group on its local interface. A free port and a
        // group of its own per run keep parallel test runs apart.
        quint16 port = 0;
        {
            QUdpSocket probe;
            QVERIFY(probe.bind(QHostAddress::AnyIPv4, 0));
            port = probe.localPort();
        }
        FakeMotiveServer::Options options;
        options.info.multicast = true;
        options.info.dataPort = port;
        options.info.group = {239, 255, static_cast<std::uint8_t>(QRandomGenerator::global()->bounded(1, 255)), static_cast<std::uint8_t>(port % 251 + 1)};
        options.multicastFrames = true;
        FakeMotiveServer server(options);
        NatNetSettings settings = settingsFor(server);
        settings.transport = NatNetTransport::Multicast;
        settings.dataPort = 1511; // the server's advertised port wins
        NatNetClient client(settings);
        const swarm::Status started = client.start();
        if (!started.ok())
            QSKIP(qPrintable(QStringLiteral("no multicast on this host's loopback: ") + started.error().toString()));
        if (!waitFor([&] { return client.statistics().framesReceived >= 10; }, 1000ms))
            QSKIP("joined, but multicast datagrams do not loop back on this host");
        QVERIFY(client.statistics().multicast);
        QCOMPARE(server.keepAlivesReceived(), 0); // multicast clients send none
        MocapFrame frame;
        QVERIFY(client.takeLatest(frame));
        QCOMPARE(frame.bodies.size(), std::size_t{3});
    }

    void stopIsBounded()
    {
        FakeMotiveServer::Options options;
        options.frameRate = 1000.0; // a busy socket while stopping
        FakeMotiveServer server(options);
        NatNetSettings settings = settingsFor(server);
        settings.stopTimeout = 500ms;
        NatNetClient client(settings);
        QVERIFY2(client.start().ok(), "start");
        QVERIFY(waitFor([&] { return client.statistics().framesReceived >= 50; }, 1000ms));
        QElapsedTimer timer;
        timer.start();
        client.stop();
        const qint64 elapsed = timer.elapsed();
        qInfo("stop() took %lld ms", elapsed);
        QVERIFY(elapsed < 200);
        QVERIFY(!client.isRunning());
        const std::uint64_t frames = client.statistics().framesReceived;
        std::this_thread::sleep_for(50ms);
        QCOMPARE(client.statistics().framesReceived, frames); // nothing runs after stop()
        client.stop(); // twice is fine
        // And it starts again.
        QVERIFY2(text(client.start()).isEmpty(), "restart");
        QVERIFY(waitFor([&] { return client.statistics().framesReceived >= 10; }, 1000ms));
    }
};

QTEST_GUILESS_MAIN(TestNatNetClient)
#include "tst_natnetclient.moc"

// core/mocap/probeNatNetServer, the GUI's "test connection": server info, measured rate and the
// rigid-body ids, against FakeMotiveServer on loopback; a silent server is an error.

#include "FakeMotiveSettings.h"

#include "mocap/NatNetProbe.h"

#include <QElapsedTimer>
#include <QTest>

#include <cmath>

using namespace swarm::mocap;
using namespace swarm::mocap::test;
using namespace std::chrono_literals;

namespace {

NatNetSettings settingsFor(const FakeMotiveServer &server) { return unicastSettingsFor(server, 300ms); }

} // namespace

class TestNatNetProbe : public QObject
{
    Q_OBJECT

private slots:
    void probe_data()
    {
        QTest::addColumn<double>("rate");
        QTest::newRow("120 Hz") << 120.0;
        QTest::newRow("240 Hz") << 240.0;
    }
    void probe()
    {
        QFETCH(double, rate);
        FakeMotiveServer::Options options;
        options.frameRate = rate;
        options.info.appVersion = {3, 1, 0, 0};
        options.info.natNetVersion = {4, 1, 0, 0};
        options.v41 = true;
        options.makeFrame = [](std::int32_t n) {
            TestFrame f = FakeMotiveServer::defaultFrame(n);
            f.bodies[1].id = 17; // ids 1, 17, 3
            return f;
        };
        FakeMotiveServer server(options);
        QElapsedTimer timer;
        timer.start();
        const auto probe = probeNatNetServer(settingsFor(server), 500ms);
        const qint64 elapsed = timer.elapsed();
        QVERIFY2(probe.ok(), qPrintable(probe.ok() ? QString() : probe.error().toString()));
        qInfo("%.0f Hz server: probe measured %.2f Hz over %llu frames in %lld ms", rate, probe->frameRate,
              static_cast<unsigned long long>(probe->framesReceived), elapsed);
        QCOMPARE(probe->serverInfo.applicationName, QStringLiteral("Motive"));
        QCOMPARE(probe->serverInfo.applicationVersion.toString(), QStringLiteral("3.1.0.0"));
        QCOMPARE(probe->serverInfo.natNetVersion.toString(), QStringLiteral("4.1.0.0"));
        QVERIFY(std::abs(probe->frameRate - rate) < 0.1 * rate);
        QCOMPARE(probe->rigidBodyIds, (std::vector<int>{1, 3, 17}));
        QCOMPARE(probe->decodeErrors, std::uint64_t{0});
        QVERIFY(!probe->multicast);
        QVERIFY(elapsed >= 500 && elapsed < 1500);
    }

    void silentServer()
    {
        FakeMotiveServer::Options options;
        options.answerConnect = false;
        FakeMotiveServer server(options);
        const auto probe = probeNatNetServer(settingsFor(server), 500ms);
        QVERIFY(!probe.ok());
        QVERIFY(probe.error().where.contains(QString::number(server.commandPort())));
    }
};

QTEST_GUILESS_MAIN(TestNatNetProbe)
#include "tst_natnetprobe.moc"

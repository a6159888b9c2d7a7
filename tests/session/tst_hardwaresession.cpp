// session::HardwareSession without hardware: real libusb on a machine without a Crazyradio (the
// error names the URI), emulated dongles (tests/radio) and an emulated Motive server on loopback
// (tests/mocap) for 1.5 s of real time, a silent Motive server, and a mission with faults, which
// hardware refuses.

#include "EmulatedCrazyradio.h"
#include "FakeMotiveSettings.h"

#include "engine/EngineObserver.h"
#include "log/RunReader.h"
#include "mission/Mission.h"
#include "radio/CrazyradioScanner.h"
#include "session/HardwareSession.h"

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <mutex>
#include <thread>

using namespace swarm;
using namespace std::chrono_literals;
using radio::test::EmulatedCrazyradio;
using mocap::test::FakeMotiveServer;

namespace {

/// Where the fake server puts rigid body `id`, in Motive's y-up frame (height on y).
std::array<float, 3> motivePosition(std::int32_t id)
{
    return {0.5f * static_cast<float>(id), 0.03f, -0.25f * static_cast<float>(id)};
}

/// The same point in the world frame, written out from docs/mocap.md, Frame conversion rather than
/// through core/mocap: world (x, y, z) = Motive (x, -z, y).
Eigen::Vector3d expectedWorld(std::int32_t id)
{
    const std::array<float, 3> m = motivePosition(id);
    return {static_cast<double>(m[0]), -static_cast<double>(m[2]), static_cast<double>(m[1])};
}

/// Counts ticks and keeps what the test asserts on; the engine thread writes, the test reads.
class Watcher final : public engine::EngineObserver
{
public:
    void tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample> drones) override
    {
        const std::lock_guard lock(mutex);
        if (ticks == 0)
            firstTick = timing.t;
        ++ticks;
        lastTick = timing.t;
        samples.assign(drones.begin(), drones.end());
        if (timing.latency > 0.0) {
            minLatency = std::min(minLatency, timing.latency);
            maxLatency = std::max(maxLatency, timing.latency);
        }
    }
    void eventRaised(const engine::EngineEvent &event) override
    {
        const std::lock_guard lock(mutex);
        events.push_back(event);
    }
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool up, const crtp::Packet &) override
    {
        if (up)
            ++packetsUp;
    }

    std::mutex mutex;
    std::int64_t ticks = 0;
    double firstTick = -1.0, lastTick = -1.0;
    double minLatency = 1e9, maxLatency = -1e9;
    std::vector<engine::DroneSample> samples;
    std::vector<engine::EngineEvent> events;
    std::atomic<std::int64_t> packetsUp{0};
};

bool hasEvent(const std::vector<engine::EngineEvent> &events, const QString &kind)
{
    return std::any_of(events.begin(), events.end(), [&](const engine::EngineEvent &e) { return e.kind == kind; });
}

} // namespace

class TestHardwareSession : public QObject
{
    Q_OBJECT

private slots:
    void noDongleIsRefusedNamingTheUri();
    void emulatedSwarmTicksOnOneClock();
    void silentMocapServerIsNamed();
    void faultsAreRefused();
};

void TestHardwareSession::noDongleIsRefusedNamingTheUri()
{
    auto scan = radio::scanCrazyradios();
    if (scan && !scan.value().empty())
        QSKIP("a Crazyradio is plugged in: this case needs a machine without one");
    session::HardwareOptions options; // no transports: the real libusb path
    options.mocap.serverInfoTimeout = 200ms;
    auto created = session::HardwareSession::create(mission::Mission::builtInDefault(), options);
    QVERIFY(!created);
    const QString error = created.error().toString();
    qInfo().noquote() << "error:" << error;
    QVERIFY2(error.contains(QStringLiteral("radio://0/80/2M/E7E7E7E701")), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("no Crazyradio with index 0")), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("swarmstation-cli radios")), qPrintable(error));
}

void TestHardwareSession::emulatedSwarmTicksOnOneClock()
{
    const mission::Mission mission = mission::Mission::builtInDefault();
    const std::size_t n = mission.drones.size();

    // One emulated dongle with a Crazyflie on every URI of the mission (all on dongle 0).
    auto dongle = EmulatedCrazyradio::create();
    for (const mission::DroneEntry &d : mission.drones) {
        QCOMPARE(d.uri.dongleIndex, 0);
        EmulatedCrazyradio::Drone drone;
        drone.address = d.uri.address;
        drone.channel = d.uri.channel;
        drone.rate = d.uri.rate;
        dongle->addDrone(drone);
    }
    // Motive streaming the mission's rigid bodies at rest.
    FakeMotiveServer::Options serverOptions;
    serverOptions.frameRate = 120.0;
    serverOptions.makeFrame = [&mission](std::int32_t frameNumber) {
        mocap::test::TestFrame f = FakeMotiveServer::defaultFrame(frameNumber);
        f.bodies.clear();
        for (const mission::DroneEntry &d : mission.drones) {
            mocap::test::TestRigidBody b;
            b.id = d.rigidBodyId;
            b.position = motivePosition(d.rigidBodyId);
            f.bodies.push_back(b);
        }
        return f;
    };
    FakeMotiveServer server(serverOptions);

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    session::HardwareOptions options;
    options.databasePath = dir.filePath(QStringLiteral("runs.sqlite"));
    options.mocap = mocap::test::unicastSettingsFor(server, 1000ms);
    options.transports = [dongle](int index) -> Result<std::unique_ptr<radio::UsbTransport>> {
        if (index != 0)
            return makeError(QStringLiteral("dongle %1").arg(index), QStringLiteral("not emulated"));
        return dongle->transport();
    };

    auto created = session::HardwareSession::create(mission, options);
    QVERIFY2(created, created ? "" : qPrintable(created.error().toString()));
    std::unique_ptr<session::HardwareSession> session = std::move(created).value();
    QVERIFY(session->runId() > 0);
    QCOMPARE(server.connectsReceived(), 1);
    Watcher watcher;
    session->engine().addObserver(&watcher);

    // A pause between create() and start(): were the link's, the client's and the engine's
    // clocks different, the latencies below would be off by about this much.
    std::this_thread::sleep_for(300ms);
    const double startedAt = std::chrono::duration<double>(std::chrono::steady_clock::now() - session->epoch()).count();
    session->start(false);
    QVERIFY(session->running());
    session->engine().commands().push(engine::ConnectCommand{});
    std::this_thread::sleep_for(1500ms);

    {
        const std::lock_guard lock(watcher.mutex);
        qInfo() << "ticks" << watcher.ticks << "first at" << watcher.firstTick << "s, last at" << watcher.lastTick
                << "s; latency" << watcher.minLatency * 1e3 << ".." << watcher.maxLatency * 1e3 << "ms; packets up"
                << watcher.packetsUp.load();
        // 1.5 s at 100 Hz is 150 ticks; a loaded machine drops some (overruns), not most.
        QVERIFY2(watcher.ticks >= 75, qPrintable(QString::number(watcher.ticks)));
        // The run clock is seconds since the session's epoch (set in create()), not since start():
        // the first tick carries the time since the epoch.
        QVERIFY2(startedAt >= 0.3 && watcher.firstTick >= startedAt && watcher.firstTick < startedAt + 0.25,
                 qPrintable(QStringLiteral("start at %1 s, first tick at %2 s").arg(startedAt).arg(watcher.firstTick)));
        // Arrival (NatNet client clock) to send (engine clock): small and positive only when
        // both are one clock; otherwise it would be near -0.3 s or +0.3 s.
        QVERIFY2(watcher.minLatency >= 0.0 && watcher.maxLatency < 0.05,
                 qPrintable(QStringLiteral("%1 .. %2").arg(watcher.minLatency).arg(watcher.maxLatency)));
        QCOMPARE(watcher.samples.size(), n);
        for (std::size_t i = 0; i < n; ++i) {
            const engine::DroneSample &s = watcher.samples[i];
            const Eigen::Vector3d expected = expectedWorld(mission.drones[i].rigidBodyId);
            QVERIFY2(s.tracked && s.estimate.valid, qPrintable(QString::number(i)));
            QVERIFY2((s.estimate.position - expected).norm() < 1e-3,
                     qPrintable(QStringLiteral("drone %1 at %2 %3 %4").arg(i).arg(s.estimate.position.x())
                                    .arg(s.estimate.position.y()).arg(s.estimate.position.z())));
        }
        QVERIFY(hasEvent(watcher.events, QStringLiteral("command.connect")));
        QStringList kinds;
        for (const engine::EngineEvent &e : watcher.events)
            kinds << QStringLiteral("%1@%2[%3]: %4").arg(e.kind).arg(e.t, 0, 'f', 2).arg(e.drone).arg(e.message);
        qInfo().noquote() << "events:" << kinds.join(QStringLiteral("; "));
    }
    // The connect sent CRTP traffic to every Crazyflie through the emulated dongle's bulk OUT.
    for (std::size_t i = 0; i < n; ++i) {
        const std::vector<QByteArray> heard = dongle->received(static_cast<int>(i));
        QVERIFY2(!heard.empty(), qPrintable(QStringLiteral("drone %1 heard nothing").arg(i)));
        QVERIFY(!heard.front().isEmpty());
    }
    QVERIFY(watcher.packetsUp.load() > 0);
    // What the engine really does with a dongle and no Crazyflie behind it: the emulated drones
    // only ack (empty payload, no log protocol), so the telemetry client's log reset goes
    // unanswered (4 requests 0.2 s apart) and every drone falls back from connecting to idle
    // with "connect failed", well before the 5 s connect timeout. Nothing ever flies.
    {
        const std::lock_guard lock(watcher.mutex);
        for (std::size_t i = 0; i < n; ++i) {
            const bool connecting = std::any_of(watcher.events.begin(), watcher.events.end(), [i](const engine::EngineEvent &e) {
                return e.drone == static_cast<int>(i) && e.kind == QStringLiteral("state.connecting");
            });
            const bool failed = std::any_of(watcher.events.begin(), watcher.events.end(), [i](const engine::EngineEvent &e) {
                return e.drone == static_cast<int>(i) && e.kind == QStringLiteral("state.idle")
                    && e.message.contains(QStringLiteral("connect failed"));
            });
            QVERIFY2(connecting && failed, qPrintable(QString::number(i)));
        }
    }
    for (std::size_t i = 0; i < n; ++i)
        QCOMPARE(session->engine().state(i), engine::FlightState::Idle);

    QElapsedTimer finishing;
    finishing.start();
    const session::SessionResult result = session->finish();
    const qint64 finishMs = finishing.elapsed();
    qInfo() << "finish took" << finishMs << "ms; final states" << result.toJson();
    QVERIFY2(finishMs < 4000, qPrintable(QString::number(finishMs)));
    QVERIFY(!session->running());
    QCOMPARE(result.runId, session->runId());
    QVERIFY(result.allLanded);
    QVERIFY(result.runSeconds > 1.5);
    QCOMPARE(result.storeStats.dropped, quint64{0});
    session.reset();
    QTRY_COMPARE_WITH_TIMEOUT(server.disconnectsReceived(), 1, 2000);

    auto reader = log::RunReader::open(options.databasePath);
    QVERIFY2(reader, reader ? "" : qPrintable(reader.error().toString()));
    auto run = reader.value().run(result.runId);
    QVERIFY2(run, run ? "" : qPrintable(run.error().toString()));
    const QJsonObject parameters = QJsonDocument::fromJson(run.value().info.parametersJson.toUtf8()).object();
    QCOMPARE(parameters.value(QStringLiteral("backend")).toString(), QStringLiteral("hardware"));
    QCOMPARE(parameters.value(QStringLiteral("real_time")).toBool(), true);
    QCOMPARE(run.value().status, log::RunStatus::Finished); // interactive: ended by the operator
    auto samples = reader.value().sampleCount(result.runId);
    QVERIFY(samples && samples.value() > 0);
    auto events = reader.value().events(result.runId);
    QVERIFY(events);
    QVERIFY(std::any_of(events.value().begin(), events.value().end(),
                        [](const log::EventRecord &e) { return e.kind == QStringLiteral("command.connect"); }));
}

void TestHardwareSession::silentMocapServerIsNamed()
{
    const mission::Mission mission = mission::Mission::builtInDefault();
    auto dongle = EmulatedCrazyradio::create();
    FakeMotiveServer::Options serverOptions;
    serverOptions.answerConnect = false;
    FakeMotiveServer server(serverOptions);
    session::HardwareOptions options;
    options.mocap = mocap::test::unicastSettingsFor(server, 300ms);
    options.transports = [dongle](int) -> Result<std::unique_ptr<radio::UsbTransport>> { return dongle->transport(); };
    QElapsedTimer timer;
    timer.start();
    auto created = session::HardwareSession::create(mission, options);
    QVERIFY(!created); // and the link opened before is stopped again, within the bound below
    QVERIFY2(timer.elapsed() < 3000, qPrintable(QString::number(timer.elapsed())));
    const QString error = created.error().toString();
    qInfo().noquote() << "error:" << error;
    QVERIFY2(error.contains(QStringLiteral("127.0.0.1")), qPrintable(error));
    QVERIFY2(error.contains(QString::number(server.commandPort())), qPrintable(error));
}

void TestHardwareSession::faultsAreRefused()
{
    mission::Mission mission = mission::Mission::builtInDefault();
    mission::FaultEntry fault;
    fault.kind = mission::FaultEntry::Kind::MocapLoss;
    fault.start = 1.0;
    fault.end = 2.0;
    fault.target = 0;
    mission.faults.push_back(fault);
    QVERIFY(mission.validate());
    session::HardwareOptions options;
    // A factory that would fail loudly: the mission must be refused before any dongle is opened.
    bool opened = false;
    options.transports = [&opened](int) -> Result<std::unique_ptr<radio::UsbTransport>> {
        opened = true;
        return makeError(QStringLiteral("dongle"), QStringLiteral("must not be opened"));
    };
    auto created = session::HardwareSession::create(mission, options);
    QVERIFY(!created);
    const QString error = created.error().toString();
    qInfo().noquote() << "error:" << error;
    QVERIFY2(error.contains(QStringLiteral("faults")), qPrintable(error));
    QVERIFY(!opened);
}

QTEST_GUILESS_MAIN(TestHardwareSession)
#include "tst_hardwaresession.moc"

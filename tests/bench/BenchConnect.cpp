#include "BenchConnect.h"

#include "engine/EngineRunner.h"
#include "engine/SwarmEngine.h"
#include "sim/SimulatedWorld.h"
#include "sim/SwarmLayout.h"

#include <QJsonArray>
#include <QTemporaryDir>

#include <chrono>
#include <cmath>
#include <memory>

namespace swarm::bench {

namespace {

/// Longest a connect may take before the run counts as failed [s of run clock].
constexpr double kConnectLimitSeconds = 30.0;

/// Counts the log TOC requests among the engine's uplink packets, from their bytes: port 5
/// channel 0, command 0x03 GET_INFO_V2 or 0x02 GET_ITEM_V2 (crazyflie-firmware log.c).
class TocRequestCounter : public engine::EngineObserver
{
public:
    void tickCompleted(const engine::TickTiming &, std::span<const engine::DroneSample>) override {}
    void eventRaised(const engine::EngineEvent &) override {}
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool up, const crtp::Packet &packet) override
    {
        if (!up)
            return;
        ++uplink;
        const std::span<const std::uint8_t> b = packet.bytes();
        if (b.size() < 2 || (b[0] >> 4) != 5 || (b[0] & 0x03) != 0)
            return;
        info += b[1] == 0x03;
        items += b[1] == 0x02;
    }

    std::uint64_t uplink = 0, info = 0, items = 0;
};

/// One connect of `drones` drones with the TOC cache in `cacheDirectory`.
Result<QJsonObject> connectOnce(int drones, const ConnectBenchmarkOptions &options, const QString &cacheDirectory,
    const QString &cache)
{
    qputenv("SWARMSTATION_TOC_CACHE", cacheDirectory.toLocal8Bit());
    const std::vector<sim::DroneSetup> setups = sim::droneGrid({drones, 5, 0.5, options.perDongle});
    sim::SimulationSettings simulation;
    simulation.seed = options.seed;
    sim::SimulatedWorld world(setups, simulation);
    engine::EngineSettings settings;
    for (const sim::DroneSetup &d : setups)
        settings.drones.push_back({d.name, d.rigidBodyId, d.vehicle, d.firmware.version, d.initialYaw});
    settings.formation.shape = formation::Shape::builtIn(formation::ShapeKind::Line, 0.5);
    settings.connectTimeout = kConnectLimitSeconds;
    auto created = engine::SwarmEngine::create(settings, world.radio(), world.mocap());
    if (!created)
        return created.error();
    engine::SwarmEngine &swarm = *created.value();
    TocRequestCounter counter;
    swarm.addObserver(&counter);
    engine::EngineRunner runner(swarm, [&world](double t) { world.advanceTo(t); });

    const auto allReady = [&swarm] {
        for (std::size_t i = 0; i < swarm.droneCount(); ++i) {
            if (swarm.state(i) != engine::FlightState::Ready)
                return false;
        }
        return true;
    };
    runner.runVirtual(0.1, [](double) { return false; }); // the mocap's first frames, before the command
    const double start = runner.time();
    swarm.commands().push(engine::ConnectCommand{});
    const auto wallStart = std::chrono::steady_clock::now();
    // The link's part (log TOC, block set up: what the cache speeds up) ends when every drone's
    // telemetry streams (its first sample, or Ready: the block started); Ready itself waits on top
    // for the pre-flight's steady window of mocap poses.
    const auto allStreaming = [&swarm] {
        for (std::size_t i = 0; i < swarm.droneCount(); ++i) {
            if (!std::isfinite(swarm.telemetry(i).batteryVoltage) && swarm.state(i) != engine::FlightState::Ready)
                return false;
        }
        return true;
    };
    double readyAt = -1.0, streamingAt = -1.0;
    runner.runVirtual(start + kConnectLimitSeconds, [&](double t) {
        if (streamingAt < 0.0 && allStreaming())
            streamingAt = t;
        if (!allReady())
            return false;
        readyAt = t;
        return true;
    });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    if (readyAt < 0.0)
        return makeError(QStringLiteral("connect, %1 drones, %2 cache").arg(drones).arg(cache),
            QStringLiteral("not every drone Ready within %1 s of run clock").arg(kConnectLimitSeconds));
    QJsonObject run;
    run[QStringLiteral("drones")] = drones;
    run[QStringLiteral("cache")] = cache;
    run[QStringLiteral("run_seconds")] = readyAt - start;
    run[QStringLiteral("streaming_seconds")] = streamingAt - start;
    run[QStringLiteral("wall_seconds")] = wall;
    run[QStringLiteral("toc_info_requests")] = static_cast<double>(counter.info);
    run[QStringLiteral("toc_item_requests")] = static_cast<double>(counter.items);
    run[QStringLiteral("uplink_packets")] = static_cast<double>(counter.uplink);
    return run;
}

} // namespace

Result<QJsonObject> runConnectBenchmark(const ConnectBenchmarkOptions &options)
{
    const QByteArray saved = qgetenv("SWARMSTATION_TOC_CACHE");
    const bool hadSaved = qEnvironmentVariableIsSet("SWARMSTATION_TOC_CACHE");
    QJsonArray runs;
    Error failure;
    for (const int drones : options.droneCounts) {
        QTemporaryDir cache; // empty: the cold connect downloads, the warm one reads what it stored
        if (!cache.isValid()) {
            failure = makeError(QStringLiteral("connect"), QStringLiteral("no temporary folder for the TOC cache"));
            break;
        }
        for (const QString &kind : {QStringLiteral("cold"), QStringLiteral("warm")}) {
            Result<QJsonObject> run = connectOnce(drones, options, cache.path(), kind);
            if (!run) {
                failure = run.error();
                break;
            }
            runs.append(run.value());
        }
        if (!failure.what.isEmpty())
            break;
    }
    if (hadSaved)
        qputenv("SWARMSTATION_TOC_CACHE", saved);
    else
        qunsetenv("SWARMSTATION_TOC_CACHE");
    if (!failure.what.isEmpty())
        return failure;
    QJsonObject result;
    result[QStringLiteral("benchmark")] = QStringLiteral("connect");
    result[QStringLiteral("per_dongle")] = options.perDongle;
    result[QStringLiteral("seed")] = static_cast<double>(options.seed);
    result[QStringLiteral("runs")] = runs;
    return result;
}

} // namespace swarm::bench

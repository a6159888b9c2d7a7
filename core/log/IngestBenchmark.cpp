#include "log/IngestBenchmark.h"

#include "log/RunStore.h"

#include <QFile>

#include <chrono>
#include <cmath>
#include <thread>

namespace swarm::log {

Result<IngestFigure> measureIngest(const QString &path, qint64 rows)
{
    for (const QString &suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-shm")})
        QFile::remove(path + suffix);
    RunStore store;
    const auto start = std::chrono::steady_clock::now();
    if (Status opened = store.open(path); !opened)
        return opened.error();
    constexpr int drones = 4;
    std::vector<DroneInfo> droneInfo;
    for (int i = 0; i < drones; ++i)
        droneInfo.push_back(DroneInfo{i, QStringLiteral("cf%1").arg(i), QString(), i + 1});
    auto run = store.startRun(RunInfo{QDateTime(), QStringLiteral("ingest-benchmark"), QString(),
                                      QStringLiteral("bench"), QString(), QString()},
                              droneInfo);
    if (!run)
        return run.error();

    const std::size_t highWater = store.queueCapacity() * 3 / 4;
    SampleRecord sample;
    for (qint64 i = 0; i < rows; ++i) {
        // Sleep, not yield: on a 2-core machine a yielding producer steals the writer's core.
        while (store.queueDepth() >= highWater)
            std::this_thread::sleep_for(std::chrono::microseconds(500));
        const double t = static_cast<double>(i / drones) * 0.01;
        sample.drone = static_cast<int>(i % drones);
        sample.t = t;
        sample.position = {std::cos(t), std::sin(t), 1.0};
        sample.velocity = {-std::sin(t), std::cos(t), 0.0};
        sample.yaw = 0.1 * t;
        sample.referencePosition = sample.position;
        sample.referenceVelocity = sample.velocity;
        sample.rollDeg = 1.5;
        sample.pitchDeg = -2.0;
        sample.yawRateDegPerS = 0.0;
        sample.thrust = 38000;
        sample.flightState = FlightState::InFormation;
        (void)store.record(sample);
    }
    if (Status flushed = store.flush(std::chrono::milliseconds(60000)); !flushed)
        return flushed.error();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const RunStoreStats stats = store.stats();
    if (stats.lost > 0 || stats.writeErrors > 0) {
        return makeError(path, QStringLiteral("ingest benchmark: %1 rows lost, %2 write errors; last: %3")
                                   .arg(stats.lost)
                                   .arg(stats.writeErrors)
                                   .arg(store.lastError() ? store.lastError()->toString() : QString()));
    }
    (void)store.finishRun();
    IngestFigure figure;
    figure.rows = static_cast<qint64>(stats.written);
    figure.dropped = stats.dropped;
    figure.seconds = seconds;
    figure.rowsPerSecond = seconds > 0.0 ? static_cast<double>(stats.written) / seconds : 0.0;
    return figure;
}

double ingestRowsPerSecond(const QString &path, qint64 rows)
{
    auto figure = measureIngest(path, rows);
    return figure ? figure.value().rowsPerSecond : -1.0;
}

} // namespace swarm::log

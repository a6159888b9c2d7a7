#include "BenchLog.h"

#include "log/FormationMetrics.h"
#include "log/RunReader.h"
#include "log/RunStore.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTextStream>

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

namespace swarm::bench {

namespace {

constexpr double kPeriod = 0.01; // s, the engine's control period (docs/engine.md)
constexpr int kDrones = 4;
constexpr int kTicks = 6000; // 60 s
constexpr int kVisibleRows = 10;

int fail(const QString &reason)
{
    QTextStream(stderr) << "swarmstation-bench store: " << reason << '\n';
    return 2;
}

log::RunInfo benchRunInfo()
{
    log::RunInfo info;
    info.startedAt = QDateTime::currentDateTimeUtc();
    info.missionName = QStringLiteral("bench");
    info.controller = QStringLiteral("cgmres-mpc");
    info.softwareVersion = QStringLiteral("bench");
    return info;
}

std::vector<log::DroneInfo> benchDrones(int count)
{
    std::vector<log::DroneInfo> drones;
    for (int i = 0; i < count; ++i)
        drones.push_back(log::DroneInfo{i, QStringLiteral("cf%1").arg(i),
                                        QStringLiteral("radio://0/80/2M/E7E7E7E70%1").arg(i), 10 + i});
    return drones;
}

/// A 60 s flight: take-off for 1 s, formation with a deviation that decays from 0.3 m to 0.01 m
/// over 2 s, landed for the last second (the shape tst_formationmetrics uses).
Result<qint64> writeSixtySeconds(const QString &path)
{
    log::RunStore store;
    if (auto opened = store.open(path); !opened)
        return opened.error();
    auto run = store.startRun(benchRunInfo(), benchDrones(kDrones));
    if (!run)
        return run.error();
    for (int k = 0; k < kTicks; ++k) {
        const log::FlightState state = k < 100 ? log::FlightState::TakingOff
            : k < 5900                         ? log::FlightState::InFormation
                                               : log::FlightState::Landed;
        const int j = k - 100;
        const double deviation = k < 100 ? 0.5 : j < 200 ? 0.3 - 0.00145 * j : 0.01;
        for (int d = 0; d < kDrones; ++d) {
            log::SampleRecord s;
            s.drone = d;
            s.t = kPeriod * k;
            s.flightState = state;
            s.referencePosition = {d % 2 ? 0.5 : -0.5, d / 2 ? 0.5 : -0.5, 1.0};
            s.position = s.referencePosition;
            s.position[0] += deviation;
            store.record(s);
        }
        store.record(log::TimingRecord{k, kPeriod * k, kPeriod, 0.002, 0.004, 0.0, QStringLiteral("ok")});
    }
    if (auto finished = store.finishRun(); !finished)
        return finished.error();
    if (store.stats().written != store.stats().accepted || store.stats().dropped != 0)
        return makeError(path, QStringLiteral("the store dropped or lost records"));
    store.close();
    return run.value();
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Milliseconds of each computeRunMetrics call over the same 60 s run.
Result<std::vector<double>> timeMetrics(const QString &path, int repeats)
{
    const Result<qint64> run = writeSixtySeconds(path);
    if (!run)
        return run.error();
    auto reader = log::RunReader::open(path);
    if (!reader)
        return reader.error();
    std::vector<double> ms;
    for (int i = 0; i < repeats; ++i) {
        QElapsedTimer timer;
        timer.start();
        const auto metrics = log::computeRunMetrics(reader.value(), run.value());
        ms.push_back(1e-6 * static_cast<double>(timer.nsecsElapsed()));
        if (!metrics)
            return metrics.error();
    }
    return ms;
}

/// Milliseconds until ten rows recorded without a flush are visible to a second connection,
/// once per fresh run (each run's first batch waits for the latency, not for the row count).
Result<std::vector<double>> timeVisibility(const QString &path, int repeats)
{
    log::RunStore store;
    if (auto opened = store.open(path); !opened)
        return opened.error();
    auto reader = log::RunReader::open(path);
    if (!reader)
        return reader.error();
    std::vector<double> ms;
    for (int i = 0; i < repeats; ++i) {
        auto run = store.startRun(benchRunInfo(), benchDrones(1));
        if (!run)
            return run.error();
        QElapsedTimer timer;
        timer.start();
        for (int k = 0; k < kVisibleRows; ++k) {
            log::SampleRecord s;
            s.t = kPeriod * k;
            store.record(s);
        }
        for (;;) {
            const Result<qint64> count = reader.value().sampleCount(run.value());
            if (!count)
                return count.error();
            if (count.value() >= kVisibleRows)
                break;
            if (timer.elapsed() > 10000)
                return makeError(path, QStringLiteral("rows not visible after 10 s"));
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        ms.push_back(1e-6 * static_cast<double>(timer.nsecsElapsed()));
        if (auto finished = store.finishRun(); !finished)
            return finished.error();
    }
    return ms;
}

} // namespace

int runStoreBenchmark(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Times computeRunMetrics over a 60 s, 4-drone run and how long rows recorded without a flush take to become "
        "visible to another connection (the run store's batch latency)."));
    parser.addHelpOption();
    const QCommandLineOption repeats(QStringLiteral("repeats"), QStringLiteral("Measurements of each kind (1-1000)."),
                                     QStringLiteral("N"), QStringLiteral("20"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({repeats, json});
    parser.process(arguments);
    bool ok = false;
    const int n = parser.value(repeats).toInt(&ok);
    if (!ok || n < 1 || n > 1000)
        return fail(QStringLiteral("--repeats: expected a whole number 1-1000, got \"%1\"").arg(parser.value(repeats)));

    QTemporaryDir dir;
    if (!dir.isValid())
        return fail(QStringLiteral("no temporary directory: %1").arg(dir.errorString()));
    const Result<std::vector<double>> metrics = timeMetrics(dir.filePath(QStringLiteral("metrics.db")), n);
    if (!metrics)
        return fail(metrics.error().toString());
    const Result<std::vector<double>> visible = timeVisibility(dir.filePath(QStringLiteral("visibility.db")), n);
    if (!visible)
        return fail(visible.error().toString());

    QJsonObject result;
    result[QStringLiteral("benchmark")] = QStringLiteral("store");
    result[QStringLiteral("repeats")] = n;
    result[QStringLiteral("metrics_sample_rows")] = kDrones * kTicks;
    result[QStringLiteral("metrics_timing_rows")] = kTicks;
    result[QStringLiteral("metrics_median_ms")] = median(metrics.value());
    result[QStringLiteral("metrics_max_ms")] = *std::max_element(metrics.value().begin(), metrics.value().end());
    result[QStringLiteral("batch_latency_ms")] = static_cast<double>(log::RunStoreOptions{}.maxBatchLatency.count());
    result[QStringLiteral("visible_after_median_ms")] = median(visible.value());
    result[QStringLiteral("visible_after_max_ms")] = *std::max_element(visible.value().begin(), visible.value().end());

    QTextStream out(stdout);
    if (parser.isSet(json)) {
        out << QJsonDocument(result).toJson(QJsonDocument::Compact) << '\n';
    } else {
        for (auto it = result.begin(); it != result.end(); ++it)
            out << it.key() << ": " << it.value().toVariant().toString() << '\n';
    }
    return 0;
}

} // namespace swarm::bench

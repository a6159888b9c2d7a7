#include "BenchEngine.h"

#include "log/RunReader.h"
#include "mission/Mission.h"
#include "session/SimulatedSession.h"

#include <QFile>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <vector>

#include <sys/resource.h>

namespace swarm::bench {

namespace {

/// The default mission with a figure-eight phase of `seconds`, flown at the same speed: the
/// shorter phase flies the same share of the loops.
Result<mission::Mission> missionFor(const EngineBenchmarkOptions &options)
{
    mission::Mission m = mission::Mission::builtInDefault();
    if (!options.trajectorySeconds)
        return m;
    for (mission::Phase &p : m.phases) {
        if (p.kind != mission::Phase::Kind::Trajectory)
            continue;
        p.trajectory.loops *= *options.trajectorySeconds / p.duration;
        p.duration = *options.trajectorySeconds;
    }
    m.name += QStringLiteral("-bench");
    if (Status valid = m.validate(m.name); !valid)
        return valid.error();
    return m;
}

/// Nearest rank: the value at rank ceil(q N), 1-based, of ascending `sorted`.
double nearestRank(const std::vector<double> &sorted, double q)
{
    if (sorted.empty())
        return 0.0;
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
    return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

/// Load average over the last minute, so a figure can be read against the machine's load.
double loadAverage()
{
    QFile file(QStringLiteral("/proc/loadavg"));
    if (!file.open(QIODevice::ReadOnly))
        return -1.0;
    bool ok = false;
    const double load = file.readLine().split(' ').value(0).toDouble(&ok);
    return ok ? load : -1.0;
}

/// User + system CPU time of the process (every thread: engine, logger) [s]. On a shared
/// machine the wall time measures the load as much as the engine; the CPU time does not.
double processCpuSeconds()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval &t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

/// The real-time figures from the run's timing table (tick 0 has no period and is skipped).
Result<QJsonObject> loopFigures(const QString &db, qint64 runId, double period)
{
    auto reader = log::RunReader::open(db);
    if (!reader)
        return reader.error();
    auto timing = reader.value().timing(runId);
    if (!timing)
        return timing.error();
    std::vector<double> deviation, controller;
    qint64 overruns = 0;
    const auto ticks = static_cast<double>(timing.value().size());
    for (const log::TimingRecord &r : timing.value()) {
        if (r.tick == 0 || !(r.loopPeriodS > 0.0))
            continue;
        deviation.push_back(std::abs(r.loopPeriodS - period));
        if (r.loopPeriodS > 2.0 * period)
            ++overruns;
        if (r.status != QLatin1String("idle"))
            controller.push_back(r.controllerS);
    }
    if (deviation.empty())
        return makeError(db, QStringLiteral("run %1 has no loop periods in its timing table").arg(runId));
    std::sort(deviation.begin(), deviation.end());
    std::sort(controller.begin(), controller.end());
    const qint64 overHalfMs = deviation.end() - std::upper_bound(deviation.begin(), deviation.end(), 0.0005);
    return QJsonObject{
        {QStringLiteral("ticks"), ticks},
        {QStringLiteral("periods"), static_cast<double>(deviation.size())},
        {QStringLiteral("period_deviation_median_ms"), nearestRank(deviation, 0.5) * 1e3},
        {QStringLiteral("period_deviation_p99_ms"), nearestRank(deviation, 0.99) * 1e3},
        {QStringLiteral("period_deviation_max_ms"), deviation.back() * 1e3},
        {QStringLiteral("periods_over_0_5_ms"), overHalfMs},
        {QStringLiteral("overruns"), overruns},
        {QStringLiteral("controller_median_ms"), nearestRank(controller, 0.5) * 1e3},
        {QStringLiteral("controller_p99_ms"), nearestRank(controller, 0.99) * 1e3},
    };
}

} // namespace

Result<QJsonObject> runEngineBenchmark(const EngineBenchmarkOptions &options)
{
    Result<mission::Mission> mission = missionFor(options);
    if (!mission)
        return mission.error();
    QTemporaryDir dir;
    if (!dir.isValid())
        return makeError(dir.path(), QStringLiteral("cannot create a temporary directory: ") + dir.errorString());
    const QString db = dir.filePath(QStringLiteral("bench-engine.db"));

    session::SessionOptions sessionOptions;
    sessionOptions.databasePath = db;
    sessionOptions.realTime = options.realTime;
    sessionOptions.seed = options.seed;
    auto created = session::SimulatedSession::create(mission.value(), sessionOptions);
    if (!created)
        return created.error();
    std::unique_ptr<session::SimulatedSession> session = std::move(created).value();
    const double period = session->engine().settings().controlPeriod;
    const double loadBefore = loadAverage();
    // Times run() only (SessionResult::wallSeconds): the engine, the world and the logging,
    // not the set-up.
    const double cpuBefore = processCpuSeconds();
    const session::SessionResult r = session->run();
    const double cpu = processCpuSeconds() - cpuBefore;
    session.reset(); // the store's last batch is in the file

    QJsonObject result{
        {QStringLiteral("benchmark"), QStringLiteral("engine")},
        {QStringLiteral("mode"), options.realTime ? QStringLiteral("realtime") : QStringLiteral("virtual")},
        {QStringLiteral("mission"), mission.value().name},
        {QStringLiteral("drones"), static_cast<int>(mission.value().drones.size())},
        {QStringLiteral("completed"), r.completed},
        {QStringLiteral("all_landed"), r.allLanded},
        {QStringLiteral("simulated_seconds"), r.simulatedSeconds},
        {QStringLiteral("wall_seconds"), r.wallSeconds},
        {QStringLiteral("realtime_factor"), r.wallSeconds > 0.0 ? r.simulatedSeconds / r.wallSeconds : 0.0},
        {QStringLiteral("wall_seconds_per_60_s"), r.simulatedSeconds > 0.0 ? r.wallSeconds * 60.0 / r.simulatedSeconds : 0.0},
        {QStringLiteral("cpu_seconds"), cpu},
        {QStringLiteral("realtime_factor_cpu"), cpu > 0.0 ? r.simulatedSeconds / cpu : 0.0},
        {QStringLiteral("records_written"), static_cast<double>(r.storeStats.written)},
        {QStringLiteral("records_dropped"), static_cast<double>(r.storeStats.dropped)},
        {QStringLiteral("loadavg_1min_before"), loadBefore},
        {QStringLiteral("loadavg_1min_after"), loadAverage()},
    };
    if (!r.completed)
        result[QStringLiteral("failure")] = r.failure;
    Result<QJsonObject> loop = loopFigures(db, r.runId, period);
    if (!loop)
        return loop.error();
    for (auto it = loop.value().begin(); it != loop.value().end(); ++it) {
        // On virtual time every period is the nominal one: the period figures say nothing there.
        const bool periodFigure = it.key().startsWith(QLatin1String("period")) || it.key() == QLatin1String("overruns");
        if (options.realTime || !periodFigure)
            result[it.key()] = it.value();
    }
    return result;
}

} // namespace swarm::bench

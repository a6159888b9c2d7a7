#include "BenchEngine.h"

#include "log/RunReader.h"
#include "mission/Mission.h"
#include "session/SimulatedSession.h"

#include <QFile>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <sys/resource.h>

namespace swarm::bench {

namespace {

/// A mission phase lasts at most an hour (MissionValidator's kMaxDuration).
constexpr double kMaxPhaseSeconds = 3600.0;
/// A 29 g Crazyflie hovers 7.0 min on its 250 mAh cell (docs/simulation.md, tst_vehicleparameters).
constexpr double kHoverEnduranceSeconds = 420.0;

/// The default mission with a figure-eight of `seconds` in total, flown at the same speed: the
/// shorter phase flies the same share of the loops. Longer than an hour it is split into
/// one-hour phases of whole loops (each ends where the next starts) and a remainder. The drones'
/// batteries are sized so the planned flight uses at most half the charge: a real 250 mAh cell
/// would trip the low-battery rule after about 6 minutes and end a soak early.
Result<mission::Mission> missionFor(const EngineBenchmarkOptions &options)
{
    mission::Mission m = mission::Mission::builtInDefault();
    if (options.trajectorySeconds) {
        const auto trajectory = std::find_if(m.phases.begin(), m.phases.end(),
            [](const mission::Phase &p) { return p.kind == mission::Phase::Kind::Trajectory; });
        if (trajectory == m.phases.end())
            return makeError(m.name, QStringLiteral("the default mission has no trajectory phase to size"));
        const mission::Phase prototype = *trajectory;
        const double loopsPerSecond = prototype.trajectory.loops / prototype.duration;
        std::vector<mission::Phase> legs;
        for (double left = *options.trajectorySeconds; left > 0.0;) {
            mission::Phase leg = prototype;
            leg.duration = std::min(left, kMaxPhaseSeconds);
            leg.trajectory.loops = leg.duration * loopsPerSecond;
            legs.push_back(leg);
            left -= leg.duration;
        }
        const auto at = m.phases.erase(trajectory);
        m.phases.insert(at, legs.begin(), legs.end());
        m.name += QStringLiteral("-bench");
    }
    double planned = 0.0;
    for (const mission::Phase &p : m.phases)
        planned += p.duration;
    const double capacityScale = std::max(1.0, 2.0 * planned / kHoverEnduranceSeconds);
    for (mission::DroneEntry &d : m.drones)
        d.vehicleParameters.batteryCapacity *= capacityScale;
    if (Status valid = m.validate(m.name); !valid)
        return valid.error();
    return m;
}

/// Nearest-rank quantiles in bounded memory: 1 us bins up to 100 ms and an overflow bin, so a
/// day-long run (8.6 million ticks) costs the same 800 kB as a minute. The maximum is exact.
class BinnedQuantiles
{
public:
    void add(double seconds)
    {
        const double bin = std::floor(std::max(0.0, seconds) / kBinSeconds);
        ++m_counts[bin < static_cast<double>(kBins) ? static_cast<std::size_t>(bin) : kBins];
        ++m_total;
        m_max = std::max(m_max, seconds);
    }
    std::uint64_t count() const { return m_total; }
    double max() const { return m_max; }
    /// Number of values above `seconds` (to the bin: values in its bin count as not above).
    std::uint64_t countAbove(double seconds) const
    {
        const auto first = std::min(kBins, static_cast<std::size_t>(std::floor(seconds / kBinSeconds)) + 1);
        std::uint64_t above = 0;
        for (std::size_t i = first; i <= kBins; ++i)
            above += m_counts[i];
        return above;
    }
    /// The value at rank ceil(q N), 1-based, to the upper edge of its bin (the exact maximum if
    /// it is in the overflow bin or the last value).
    double nearestRank(double q) const
    {
        if (m_total == 0)
            return 0.0;
        const auto rank = std::clamp<std::uint64_t>(static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(m_total))), 1, m_total);
        std::uint64_t seen = 0;
        for (std::size_t i = 0; i < kBins; ++i) {
            seen += m_counts[i];
            if (seen >= rank)
                return std::min(m_max, static_cast<double>(i + 1) * kBinSeconds);
        }
        return m_max;
    }

private:
    static constexpr double kBinSeconds = 1e-6;
    static constexpr std::size_t kBins = 100000; // 100 ms
    std::vector<std::uint64_t> m_counts = std::vector<std::uint64_t>(kBins + 1, 0);
    std::uint64_t m_total = 0;
    double m_max = 0.0;
};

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

/// The real-time figures from the run's timing table (tick 0 has no period and is skipped),
/// streamed through bounded histograms.
Result<QJsonObject> loopFigures(const QString &db, qint64 runId, double period)
{
    auto reader = log::RunReader::open(db);
    if (!reader)
        return reader.error();
    BinnedQuantiles deviation, controller;
    qint64 ticks = 0, overruns = 0;
    const Status read = reader.value().forEachTiming(runId, [&](const log::TimingRecord &r) {
        ++ticks;
        if (r.tick == 0 || !(r.loopPeriodS > 0.0))
            return;
        deviation.add(std::abs(r.loopPeriodS - period));
        if (r.loopPeriodS > 2.0 * period)
            ++overruns;
        if (r.status != QLatin1String("idle"))
            controller.add(r.controllerS);
    });
    if (!read)
        return read.error();
    if (deviation.count() == 0)
        return makeError(db, QStringLiteral("run %1 has no loop periods in its timing table").arg(runId));
    return QJsonObject{
        {QStringLiteral("ticks"), static_cast<double>(ticks)},
        {QStringLiteral("periods"), static_cast<double>(deviation.count())},
        {QStringLiteral("period_deviation_median_ms"), deviation.nearestRank(0.5) * 1e3},
        {QStringLiteral("period_deviation_p99_ms"), deviation.nearestRank(0.99) * 1e3},
        {QStringLiteral("period_deviation_max_ms"), deviation.max() * 1e3},
        {QStringLiteral("periods_over_0_5_ms"), static_cast<double>(deviation.countAbove(0.0005))},
        {QStringLiteral("overruns"), overruns},
        {QStringLiteral("controller_median_ms"), controller.nearestRank(0.5) * 1e3},
        {QStringLiteral("controller_p99_ms"), controller.nearestRank(0.99) * 1e3},
    };
}

/// Safety events of the run ("safety.*": low battery, geofence, ...): a benchmark flight that
/// needed one did not fly as planned. Events are per state change, not per tick: few.
Result<int> safetyEvents(const QString &db, qint64 runId)
{
    auto reader = log::RunReader::open(db);
    if (!reader)
        return reader.error();
    auto events = reader.value().events(runId);
    if (!events)
        return events.error();
    return static_cast<int>(std::count_if(events.value().begin(), events.value().end(),
        [](const log::EventRecord &e) { return e.kind.startsWith(QLatin1String("safety.")); }));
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

    Result<int> safety = safetyEvents(db, r.runId);
    if (!safety)
        return safety.error();
    double planned = 0.0;
    for (const mission::Phase &p : mission.value().phases)
        planned += p.duration;
    // A soak is completed when its run finished (the script played to its end, every drone
    // landed) with no safety event on the way.
    const bool completed = r.finished && safety.value() == 0;
    QJsonObject result{
        {QStringLiteral("benchmark"), QStringLiteral("engine")},
        {QStringLiteral("mode"), options.realTime ? QStringLiteral("realtime") : QStringLiteral("virtual")},
        {QStringLiteral("mission"), mission.value().name},
        {QStringLiteral("drones"), static_cast<int>(mission.value().drones.size())},
        {QStringLiteral("completed"), completed},
        {QStringLiteral("status"), r.finished ? QStringLiteral("finished") : QStringLiteral("aborted")},
        {QStringLiteral("ended_early"), r.endedEarly},
        {QStringLiteral("safety_events"), safety.value()},
        {QStringLiteral("all_landed"), r.allLanded},
        {QStringLiteral("planned_seconds"), planned},
        {QStringLiteral("battery_capacity_ah"), mission.value().drones.front().vehicleParameters.batteryCapacity},
        {QStringLiteral("simulated_seconds"), r.runSeconds},
        {QStringLiteral("wall_seconds"), r.wallSeconds},
        {QStringLiteral("realtime_factor"), r.wallSeconds > 0.0 ? r.runSeconds / r.wallSeconds : 0.0},
        {QStringLiteral("wall_seconds_per_60_s"), r.runSeconds > 0.0 ? r.wallSeconds * 60.0 / r.runSeconds : 0.0},
        {QStringLiteral("cpu_seconds"), cpu},
        {QStringLiteral("realtime_factor_cpu"), cpu > 0.0 ? r.runSeconds / cpu : 0.0},
        {QStringLiteral("records_written"), static_cast<double>(r.storeStats.written)},
        {QStringLiteral("records_dropped"), static_cast<double>(r.storeStats.dropped)},
        {QStringLiteral("loadavg_1min_before"), loadBefore},
        {QStringLiteral("loadavg_1min_after"), loadAverage()},
    };
    if (!completed) {
        result[QStringLiteral("failure")] = !r.abortReason.isEmpty() ? r.abortReason
                                                                      : QStringLiteral("%1 safety event(s) during the flight").arg(safety.value());
    }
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

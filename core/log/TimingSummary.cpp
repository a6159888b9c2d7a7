#include "log/TimingSummary.h"

#include <sqlite3.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace swarm::log::metrics {

double nearestRank(const std::vector<double> &sorted, int percent)
{
    assert(!sorted.empty() && percent > 0 && percent <= 100);
    // ceil(p * N / 100) in integers: 0.99 * 1000 is not exactly 990 in binary floating point.
    const std::size_t n = sorted.size();
    const std::size_t p = static_cast<std::size_t>(percent);
    const std::size_t rank = (p * n + 99) / 100;
    return sorted[std::max<std::size_t>(rank, 1) - 1];
}

TimingStatistics summarize(std::vector<double> &values)
{
    TimingStatistics stats;
    if (values.empty())
        return stats;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    double sum = 0.0;
    for (double v : values)
        sum += v;
    stats.count = static_cast<qint64>(n);
    stats.mean = sum / static_cast<double>(n);
    stats.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    stats.p99 = nearestRank(values, 99);
    stats.max = values.back();
    return stats;
}

bool isSolverFailure(const QString &status)
{
    return !status.isEmpty() && status != QLatin1String("ok") && status != QLatin1String(kStatusIdle) &&
           status != QLatin1String("pid");
}

Result<ControlTimingMetrics> readControlTiming(SqliteConnection &db, qint64 runId, double nominalPeriod)
{
    const QString what = QStringLiteral("reading the timing of run %1").arg(runId);
    auto query = db.prepare("SELECT tick, loop_period_s, controller_s, latency_s, status FROM timing "
                            "WHERE run_id = ?1 ORDER BY t, tick",
                            what);
    if (!query)
        return query.error();
    SqliteStatement &st = query.value();
    st.bind(1, static_cast<std::int64_t>(runId));

    ControlTimingMetrics timing;
    std::vector<double> controller, period, jitter, latency;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        ++timing.ticks;
        if (!st.columnIsNull(1) && st.columnInt(0) != 0) {
            const double p = st.columnDouble(1);
            period.push_back(p);
            jitter.push_back(std::abs(p - nominalPeriod));
        }
        const QString status = st.columnText(4); // null QString for NULL
        const bool controllerRan = status != QLatin1String(kStatusIdle);
        if (!st.columnIsNull(2) && controllerRan)
            controller.push_back(st.columnDouble(2));
        if (!st.columnIsNull(3))
            latency.push_back(st.columnDouble(3));
        if (isSolverFailure(status))
            ++timing.solverNotOk;
    }
    if (rc != SQLITE_DONE)
        return db.lastError(what);
    timing.controller = summarize(controller);
    timing.loopPeriod = summarize(period);
    timing.jitter = summarize(jitter);
    timing.latency = summarize(latency);
    return timing;
}

} // namespace swarm::log::metrics

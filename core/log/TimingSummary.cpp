#include "log/TimingSummary.h"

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

Result<ControlTimingMetrics> readControlTiming(RunReader &reader, qint64 runId, double nominalPeriod)
{
    ControlTimingMetrics timing;
    std::vector<double> controller, period, jitter, latency;
    // A NULL cell reads as NaN (RunReader's policy) and is skipped.
    const Status read = reader.forEachTiming(runId, [&](const TimingRecord &r) {
        ++timing.ticks;
        if (!std::isnan(r.loopPeriodS) && r.tick != 0) {
            period.push_back(r.loopPeriodS);
            jitter.push_back(std::abs(r.loopPeriodS - nominalPeriod));
        }
        const bool controllerRan = r.status != QLatin1String(kStatusIdle);
        if (!std::isnan(r.controllerS) && controllerRan)
            controller.push_back(r.controllerS);
        if (!std::isnan(r.latencyS))
            latency.push_back(r.latencyS);
        if (isSolverFailure(r.status))
            ++timing.solverNotOk;
    });
    if (!read)
        return read.error();
    timing.controller = summarize(controller);
    timing.loopPeriod = summarize(period);
    timing.jitter = summarize(jitter);
    timing.latency = summarize(latency);
    return timing;
}

} // namespace swarm::log::metrics

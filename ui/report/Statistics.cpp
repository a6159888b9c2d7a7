#include "report/Statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace swarm::report {

namespace {

std::vector<double> finiteValues(const std::vector<double> &values)
{
    std::vector<double> out;
    out.reserve(values.size());
    std::copy_if(values.begin(), values.end(), std::back_inserter(out), [](double v) { return std::isfinite(v); });
    return out;
}

double sortedPercentile(const std::vector<double> &sorted, double p)
{
    if (sorted.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const double rank = std::clamp(p, 0.0, 1.0) * static_cast<double>(sorted.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(rank));
    const std::size_t above = std::min(below + 1, sorted.size() - 1);
    const double fraction = rank - static_cast<double>(below);
    return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

} // namespace

double percentile(std::vector<double> values, double p)
{
    values = finiteValues(values);
    std::sort(values.begin(), values.end());
    return sortedPercentile(values, p);
}

SampleStatistics summarize(const std::vector<double> &values)
{
    std::vector<double> sorted = finiteValues(values);
    SampleStatistics s;
    s.count = static_cast<qint64>(sorted.size());
    if (sorted.empty())
        return s;
    std::sort(sorted.begin(), sorted.end());
    const double n = static_cast<double>(sorted.size());
    s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / n;
    double squares = 0.0;
    for (double v : sorted)
        squares += (v - s.mean) * (v - s.mean);
    s.stddev = sorted.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
    s.min = sorted.front();
    s.max = sorted.back();
    s.median = sortedPercentile(sorted, 0.5);
    s.p99 = sortedPercentile(sorted, 0.99);
    return s;
}

Histogram makeHistogram(const std::vector<double> &values, double lower, double upper, int bins)
{
    Q_ASSERT(bins > 0);
    Histogram h;
    h.lower = lower;
    h.binWidth = upper > lower ? (upper - lower) / bins : 1.0;
    h.counts.assign(static_cast<std::size_t>(bins), 0.0);
    for (double v : values) {
        if (!std::isfinite(v))
            continue;
        const double position = std::floor((v - lower) / h.binWidth);
        const auto bin = static_cast<std::size_t>(std::clamp(position, 0.0, static_cast<double>(bins - 1)));
        h.counts[bin] += 1.0;
    }
    return h;
}

HistogramRange histogramRange(const std::vector<std::vector<double>> &series)
{
    double lower = std::numeric_limits<double>::infinity();
    double upper = -std::numeric_limits<double>::infinity();
    for (const std::vector<double> &values : series) {
        std::vector<double> sorted = finiteValues(values);
        if (sorted.empty())
            continue;
        std::sort(sorted.begin(), sorted.end());
        lower = std::min(lower, sorted.front());
        upper = std::max(upper, sortedPercentile(sorted, 0.999));
    }
    if (!std::isfinite(lower))
        return {};
    const double magnitude = std::max(std::abs(lower), std::abs(upper));
    if (upper - lower <= 1e-6 * magnitude) {
        // Equal up to rounding (a period on the virtual clock of a simulation): one bar with a
        // readable range around it, not 60 bins of floating-point noise labelled alike.
        const double half = std::max(magnitude * 0.05, 1e-9);
        const double centre = 0.5 * (lower + upper);
        return {centre - half, centre + half};
    }
    // Below 1e-4 of the magnitude, six significant digits would label every tick alike.
    const double span = std::max(upper - lower, 1e-4 * magnitude);
    const double centre = 0.5 * (lower + upper);
    const double margin = 0.02 * span;
    return {centre - 0.5 * span - margin, centre + 0.5 * span + margin};
}

} // namespace swarm::report

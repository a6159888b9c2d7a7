#pragma once

#include <QtGlobal>

#include <vector>

namespace swarm::report {

/// Order statistics of one quantity (whatever unit the values carry).
struct SampleStatistics
{
    qint64 count = 0;
    double mean = 0.0, stddev = 0.0, min = 0.0, median = 0.0, p99 = 0.0, max = 0.0;
};

/// Linear interpolation between closest ranks (numpy's default); `p` in [0, 1]. NaN if empty.
double percentile(std::vector<double> values, double p);

/// Statistics of the finite values; NaN and Inf are ignored. stddev is the sample one (n - 1).
SampleStatistics summarize(const std::vector<double> &values);

/// Fixed-width bins over [lower, upper]; values outside are counted in the first or last bin so
/// nothing disappears from a histogram whose range was cut at a high percentile.
struct Histogram
{
    double lower = 0.0;
    double binWidth = 1.0;
    std::vector<double> counts;

    double centre(std::size_t bin) const { return lower + (static_cast<double>(bin) + 0.5) * binWidth; }
};

Histogram makeHistogram(const std::vector<double> &values, double lower, double upper, int bins);

/// A histogram range shared by several series: from the smallest value to the 99.9th
/// percentile of each series (the largest of those), so one outlier does not squash the rest.
struct HistogramRange
{
    double lower = 0.0, upper = 1.0;
};
HistogramRange histogramRange(const std::vector<std::vector<double>> &series);

} // namespace swarm::report

#pragma once

// Internal to the formation metrics: the controller timing statistics of the timing table
// (docs/metrics.md, "Controller timing").

#include "log/FormationMetrics.h"
#include "log/SqliteConnection.h"

#include <vector>

namespace swarm::log::metrics {

/// Mean, median (mean of the two middle values for an even count), nearest-rank p99 and max.
/// Sorts `values`; all zero with count 0 when empty.
TimingStatistics summarize(std::vector<double> &values);

/// Nearest-rank percentile of ascending `sorted` (not empty), p in (0, 100]: the value at rank
/// ceil(p/100 * N), 1-based.
double nearestRank(const std::vector<double> &sorted, int percent);

/// Reads the timing table of `runId`. NULL cells are skipped; tick 0's period is skipped (no
/// previous tick); a present status other than "ok" counts as not ok (NULL or empty: no solver).
Result<ControlTimingMetrics> readControlTiming(SqliteConnection &db, qint64 runId, double nominalPeriod);

} // namespace swarm::log::metrics

#pragma once

// Internal to the formation metrics: the controller timing statistics of the timing table
// (docs/metrics.md, "Controller timing").

#include "log/FormationMetrics.h"
#include "log/RunReader.h"

#include <vector>

namespace swarm::log::metrics {

/// Mean, median (mean of the two middle values for an even count), nearest-rank p99 and max.
/// Sorts `values`; all zero with count 0 when empty.
TimingStatistics summarize(std::vector<double> &values);

/// Nearest-rank percentile of ascending `sorted` (not empty), p in (0, 100]: the value at rank
/// ceil(p/100 * N), 1-based.
double nearestRank(const std::vector<double> &sorted, int percent);

/// The engine's timing.status when no formation controller ran this tick (hovering, taking off):
/// its controller_s is 0 and says nothing about the controller (core/engine/SwarmEngine.cpp).
constexpr const char *kStatusIdle = "idle";

/// A status that says the solver failed: present and not "ok", "idle" (nothing ran) or "pid"
/// (the MPC is switched off and the per-drone PID ran); e.g. "rejected", "max_iter".
bool isSolverFailure(const QString &status);

/// Reads the timing table of `runId` (RunReader::forEachTiming). NULL cells are skipped; tick 0's period is skipped (no
/// previous tick); "idle" ticks are left out of the controller statistics.
Result<ControlTimingMetrics> readControlTiming(RunReader &reader, qint64 runId, double nominalPeriod);

} // namespace swarm::log::metrics

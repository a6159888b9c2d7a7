#pragma once

#include "report/ReportSection.h"
#include "report/RunData.h"

#include <vector>

namespace swarm::report {

/// Acceptance limits of the summary's pass/fail marks (defaults; thesis §6.2 criteria).
constexpr double kMaxTimeToFormation = 6.0;   ///< s
constexpr double kMaxMeanDeviation = 0.02;    ///< m
constexpr double kMinDistanceFactor = 0.9;    ///< x R_r

/// The sections of a one-run report (thesis §6.3–6.10), in order. Every section is present;
/// one without data says why in one line.
std::vector<ReportSection> runSections(const RunData &run);

ReportSection summarySection(const RunData &run);
ReportSection radioDelaySection(const RunData &run);
ReportSection mocapSection(const RunData &run);
ReportSection yawSection(const RunData &run);
ReportSection positionSection(const RunData &run);
ReportSection trajectorySection(const RunData &run);
ReportSection deviationSection(const RunData &run);
ReportSection speedReferenceSection(const RunData &run);
ReportSection timingSection(const RunData &run);
ReportSection operationsSection(const RunData &run);

/// Sections of a comparison report: the runs side by side, overlaid deviation, the speed
/// reference variants, overlaid timing. `runs` has at least two entries.
std::vector<ReportSection> comparisonSections(const std::vector<RunData> &runs);

/// Timing statistics of a run: the metrics' when they exist, else computed from the timing
/// table here (same definitions: docs/reports.md).
struct TimingSummary
{
    qint64 ticks = 0;
    log::TimingStatistics controller, loopPeriod, jitter, latency; ///< s
    qint64 solverNotOk = 0;
};
std::optional<TimingSummary> timingSummary(const RunData &run);

/// The run's name of the drone with this log index, "drone N" when the run lacks it. `colour`, when
/// given, gets the drone's position in run.drones (its series colour), else the index.
QString droneName(const RunData &run, int index, int *colour = nullptr);

/// pass/fail of a run's metrics against the limits above; none when it cannot be decided.
std::optional<bool> timeToFormationPass(std::optional<double> timeToFormation);
std::optional<bool> meanDeviationPass(double meanDeviation);
std::optional<bool> minDistancePass(const RunData &run);

} // namespace swarm::report

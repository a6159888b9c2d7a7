#pragma once

#include "log/RunReader.h"
#include "log/RunRecords.h"
#include "util/Result.h"

#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace swarm::log {

/// Thresholds and windows of the formation metrics (docs/metrics.md, thesis §6.2).
struct MetricsSettings
{
    double formationThreshold = 0.05; ///< m: a drone is "in formation" within this of its reference
    double deviationWindow = 10.0;    ///< s: mean deviation is averaged over [T_f, T_f + window]
    double nominalPeriod = 0.01;      ///< s: the control period, for loop jitter
};

/// Formation metrics of one drone within one formation episode.
struct DroneFormationMetrics
{
    int drone = 0;
    QString name;
    std::optional<double> timeToFormation; ///< s from the episode start; none if never within threshold
    // The three below use the episode's windows (its T_f), so the episode values aggregate them.
    double meanDeviation = 0.0;            ///< m, over the deviation window; NaN if no position
    double maxDeviation = 0.0;             ///< m, from the formation's T_f to the episode end
    double timeInFormationPercent = 0.0;   ///< % of ticks after T_f within the threshold
};

/// A stretch of the run during which every flying drone was in the 'formation' flight state:
/// from a go-to-formation (or change of formation) to the next phase that leaves it.
struct FormationEpisode
{
    double start = 0.0; ///< s since run start
    double end = 0.0;
    std::optional<double> timeToFormation; ///< s from start until every drone is within threshold
    double meanDeviation = 0.0;            ///< m, mean over drones and ticks of the deviation window
    double maxDeviation = 0.0;             ///< m, largest drone deviation after T_f
    double timeInFormationPercent = 0.0;   ///< % of ticks after T_f with every drone within threshold
    qint64 ticks = 0;                      ///< control ticks in the episode
    std::vector<DroneFormationMetrics> drones; ///< the drones in formation at some tick of it
};

/// Summary statistics of a per-tick quantity from the timing table.
struct TimingStatistics
{
    double mean = 0.0, median = 0.0, p99 = 0.0, max = 0.0; ///< s
    qint64 count = 0; ///< values the statistics are over (NULL cells skipped); all zero when 0
};

struct ControlTimingMetrics
{
    qint64 ticks = 0;
    TimingStatistics controller;  ///< controller step time, over the ticks a controller ran (not "idle")
    TimingStatistics loopPeriod;  ///< measured loop period
    TimingStatistics jitter;      ///< |loop period - nominal period|
    TimingStatistics latency;     ///< mocap frame arrival to setpoint send
    qint64 solverNotOk = 0;       ///< ticks whose solver status is a failure (not "ok", "idle" or "pid")
};

/// Everything docs/metrics.md defines for one run, computed from the run store alone, so it is
/// the same for simulated and real flights (docs/architecture.md, Contracts).
struct RunMetrics
{
    qint64 runId = 0;
    QString missionName;
    RunStatus status = RunStatus::Running;
    double duration = 0.0; ///< s, last sample time
    int droneCount = 0;
    std::vector<DroneInfo> drones; ///< the drones table, plus any drone found only in samples
    MetricsSettings settings;      ///< what the metrics were computed with
    std::vector<FormationEpisode> episodes;
    /// Closest approach of two airborne drones (both taking off, hovering, in formation or
    /// landing), from the estimated positions.
    std::optional<double> minInterDroneDistance; ///< m
    int closestPairA = -1, closestPairB = -1;
    double closestPairTime = 0.0; ///< s
    ControlTimingMetrics timing;
    int safetyEvents = 0;  ///< EventRecord::isSafety: safety rules, stops, supervisor locks, loop stalls
    bool allLanded = false; ///< every drone's last sample is landed (or idle/ready, never flew)

    QJsonObject toJson() const;
};

/// Reads run `runId` from `reader` and computes its metrics. Errors name the file and the run
/// (unknown run, no samples, unreadable rows).
Result<RunMetrics> computeRunMetrics(RunReader &reader, qint64 runId, const MetricsSettings &settings = {});

} // namespace swarm::log

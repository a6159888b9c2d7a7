#pragma once

#include "log/FormationMetrics.h"
#include "log/RunReader.h"
#include "log/StudyStore.h"
#include "util/Result.h"

#include <limits>
#include <optional>
#include <vector>

namespace swarm::log {

/// What the comparison study measures of one run (docs/study.md, "Metrics of a cell"), computed
/// from the run store alone: the formation metrics of docs/metrics.md, the closeness of the drones
/// against the mission's collision radius R_r, the control effort, the controller's compute time
/// and the shares the decentralized controller sent. The store holds the engine's estimated
/// positions, so distances and deviations are the estimate's.
struct StudyRunMetrics
{
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    /// A collision is two airborne drones closer than this share of R_r.
    static constexpr double collisionShare = 0.9;

    qint64 runId = 0;
    StudyCell cell;
    RunStatus status = RunStatus::Running;
    double collisionRadius = 0.0; ///< m, R_r: the mission's controller.problem.collisionRadius

    // The formation metrics over the run's episodes (docs/metrics.md, "Per episode").
    int episodes = 0;
    std::optional<double> timeToFormation; ///< s, T_f of the first episode; none if it never formed
    double meanDeviation = nan;            ///< m, the episodes' d̄ weighted by their ticks
    double maxDeviation = nan;             ///< m, the largest episode d_max
    double timeInFormationPercent = nan;   ///< %, the episodes' values weighted by their ticks

    std::optional<double> minInterDroneDistance; ///< m, closest approach of two airborne drones
    /// Times a pair of airborne drones came closer than collisionShare · R_r: a pair counts once
    /// per approach (again only after it was apart at or beyond that distance).
    int collisions = 0;

    /// Σ over the formation ticks and drones of roll² + pitch² (commanded, rad) plus the squared
    /// change of the commanded thrust from the drone's previous formation tick, normalised by the
    /// full scale 65535 (dimensionless).
    double controlEffort = 0.0;
    qint64 formationDroneTicks = 0; ///< the (drone, tick) terms of controlEffort

    TimingStatistics computePerTick;  ///< s, timing.controller_s of the ticks a controller ran
    TimingStatistics computePerDrone; ///< s, controller_s / the drones in formation at that tick

    /// Mean timing.share_messages over the ticks a controller ran; NaN when the store has none
    /// (a run written before schema version 5).
    double shareMessagesPerTick = nan;
    qint64 shareMessages = 0; ///< Σ share_messages of those ticks
    qint64 sharesLost = 0;    ///< Σ shares_lost of those ticks

    /// Per tick with a drone in formation: t (s) and the mean deviation of those drones (m). Kept
    /// only when asked (StudyMetricsOptions::keepSeries).
    std::vector<double> seriesT, seriesDeviation;
    /// Per tick with two airborne drones: the smallest distance between two of them (m). Kept
    /// only when asked.
    std::vector<double> tickMinDistance;

    /// %, sharesLost of shareMessages; NaN when nothing was shared.
    double shareLossPercent() const;
};

struct StudyMetricsOptions
{
    MetricsSettings formation;
    bool keepSeries = false;
};

/// Reads run `run.runId` from `reader`; errors name the file and the run (no such run, no
/// samples, a mission_json that is not a mission, a collision radius that is not positive).
Result<StudyRunMetrics> computeStudyRunMetrics(RunReader &reader, const StudyRun &run,
                                               const StudyMetricsOptions &options = {});

} // namespace swarm::log

#pragma once

#include "log/StudyRunMetrics.h"
#include "log/StudyStore.h"
#include "util/Result.h"

#include <QString>

#include <vector>

namespace swarm::log {

/// Mean and sample standard deviation (n - 1; 0 for one value) of a metric over the seeds of a
/// cell, over the runs that have it (count); NaN with count 0 when none has.
struct MeanStd
{
    double mean = StudyRunMetrics::nan;
    double std = StudyRunMetrics::nan;
    int count = 0;

    static MeanStd of(const std::vector<double> &values);
};

/// One (mission, controller, drones, faults) of a study, its seeds aggregated (docs/study.md).
struct StudyCellSummary
{
    QString mission;
    QString controller;
    int drones = 0;
    bool faults = false;
    std::vector<qint64> runIds; ///< its runs in the order the study added them
    int formed = 0;             ///< runs with a time to formation

    MeanStd timeToFormation, meanDeviation, maxDeviation, timeInFormationPercent;
    MeanStd minInterDroneDistance, collisions, controlEffort;
    MeanStd computePerDroneMedian, computePerDroneP99, computePerTickMedian, computePerTickP99;
    MeanStd shareMessagesPerTick, shareLossPercent;
};

/// Groups `runs` by cell without the seed, in the order each cell first appears.
std::vector<StudyCellSummary> summarizeCells(const std::vector<StudyRunMetrics> &runs);

/// A study read back from a run store with the metrics of its runs.
struct StudyMetrics
{
    StudyInfo study;
    std::vector<StudyRunMetrics> runs; ///< the runs whose metrics could be computed, in study order
    std::vector<Error> skipped;        ///< the others and why (no samples, aborted before flying, ...)
    std::vector<StudyCellSummary> cells;
};

/// Opens `dbPath` read-only, reads study `studyId` and computes the metrics of each of its runs.
/// Errors name the file and the study (no such file, no such study); a run whose metrics cannot be
/// computed is listed in `skipped`, not an error.
Result<StudyMetrics> computeStudyMetrics(const QString &dbPath, qint64 studyId, const StudyMetricsOptions &options = {});

} // namespace swarm::log

#pragma once

#include "log/FormationMetrics.h"
#include "log/RunRecords.h"

#include <QString>

#include <optional>
#include <vector>

class QTableWidget;

namespace swarm::ui {

/// One run of the side-by-side comparison: what the runs table lists and, once computed, its
/// metrics (or why there are none).
struct ComparedRun
{
    log::RunSummary summary;
    std::optional<log::RunMetrics> metrics;
    QString metricsError; ///< empty while not computed yet
};

/// Fills `table` with one column per run and one row per metric (docs/metrics.md); the best
/// value of each formation row is bold when there are several runs.
void showComparison(QTableWidget &table, const std::vector<ComparedRun> &runs);

} // namespace swarm::ui

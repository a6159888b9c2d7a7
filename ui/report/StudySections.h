#pragma once

// The sections of a study report (docs/reports.md, "Study reports"), from the study's metrics.

#include "log/StudySummary.h"
#include "report/ReportSection.h"

#include <vector>

namespace swarm::report {

/// The study, its tables per mission, and the three comparison figures.
std::vector<ReportSection> studySections(const log::StudyMetrics &study);

/// Compute time per drone (median, ms) against the drone count, log-log, one line per controller.
std::optional<Figure> computeScalingFigure(const log::StudyMetrics &study);

} // namespace swarm::report

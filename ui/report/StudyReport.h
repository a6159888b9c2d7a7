#pragma once

#include "util/Result.h"

#include <QString>

namespace swarm::report {

/**
 * Writes the report of comparison study `studyId` in the run store `dbPath` to `outPath`
 * (docs/reports.md, "Study reports"): HTML or PDF by the extension, like writeReport. A table per
 * mission of the cells (controller × drones × faults) with each metric as mean ± std over the
 * seeds, the compute time per drone against the drone count (log-log, one line per controller),
 * the deviation against time of one run per controller and the distribution of the smallest
 * inter-drone distance per controller. Shows the runs the store has; a run whose metrics cannot be
 * computed is listed with the reason.
 *
 * Needs a QApplication (the figures are drawn offscreen). Errors name the file and what failed
 * (bad extension, folder not writable, unreadable store, unknown study, write); the output folder
 * is checked before anything is read. Returns the absolute path written.
 */
Result<QString> writeStudyReport(const QString &dbPath, qint64 studyId, const QString &outPath);

} // namespace swarm::report

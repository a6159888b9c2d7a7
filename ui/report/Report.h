#pragma once

#include "util/Result.h"

#include <QString>

#include <vector>

namespace swarm::report {

enum class ReportFormat { Html, Pdf };

/// .html / .htm -> Html, .pdf -> Pdf (case-insensitive); anything else is an Error naming the
/// extension.
Result<ReportFormat> formatForPath(const QString &outPath);

/**
 * Writes the report of run `runId` in the run store `dbPath` to `outPath` (docs/reports.md):
 * HTML or PDF by the extension. With `compare` non-empty it is a comparison report of `runId`
 * and those runs instead (metrics side by side, overlaid deviation and timing).
 *
 * Needs a QApplication (the figures are QCustomPlot widgets rendered offscreen); without one
 * it returns an Error. Never fails because a run is partial: sections without data say so.
 * Errors name the file and what failed (bad extension, unreadable store, unknown run, write).
 * Returns the absolute path written.
 */
Result<QString> writeReport(const QString &dbPath, qint64 runId, const std::vector<qint64> &compare,
                            const QString &outPath);

} // namespace swarm::report

#pragma once

#include "util/Result.h"

#include <QString>

#include <vector>

namespace swarm::report {

enum class ReportFormat { Html, Pdf };

/// .html / .htm -> Html, .pdf -> Pdf (case-insensitive); anything else is an Error naming the
/// extension.
Result<ReportFormat> formatForPath(const QString &outPath);

/// Done when a report could be saved at `outPath`: its folder exists and accepts new files
/// (permission bits too, so root is not waved through: util/FolderAccess.h) and the path is not a
/// folder. Else an Error naming `outPath` and the folder. Cheap: callers ask before rendering.
Status checkReportWritable(const QString &outPath);

/**
 * Writes the report of run `runId` in the run store `dbPath` to `outPath` (docs/reports.md):
 * HTML or PDF by the extension. With `compare` non-empty it is a comparison report of `runId`
 * and those runs instead (metrics side by side, overlaid deviation and timing).
 *
 * Needs a QApplication (the figures are QCustomPlot widgets rendered offscreen); without one
 * it returns an Error. Never fails because a run is partial: sections without data say so.
 * Errors name the file and what failed (bad extension, folder not writable, unreadable store,
 * unknown run, write); the output folder is checked before anything is read or rendered.
 * Returns the absolute path written.
 */
Result<QString> writeReport(const QString &dbPath, qint64 runId, const std::vector<qint64> &compare,
                            const QString &outPath);

} // namespace swarm::report

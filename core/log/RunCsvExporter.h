#pragma once

#include "util/Result.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace swarm::log {

/// What one exported file holds.
struct ExportedFile
{
    QString fileName; ///< e.g. "samples.csv"
    QString table;    ///< e.g. "samples"
    qint64 rows = 0;
};

/// One run of a run store as CSV, one file per table of runTables() (RunTables.h) plus a
/// README.txt of every column with its unit: the columns in schema order, '.' decimals with the
/// shortest text that reads back the same double, NULL as an empty field, RFC 4180 quoting,
/// BLOBs in hex. The one exporter of the CLI's `export` and the GUI's runs browser.
///
/// A store of an older schema version exports the same files with the same header lines: a
/// table or column it does not have yet is written empty (telemetry before version 2,
/// telemetry.supervisor_known before version 4).
class RunCsvExporter
{
public:
    /// The file names exportRun writes, in its order: one per table, then README.txt. For the
    /// caller's overwrite question, which it asks before exporting (existing files are replaced).
    static QStringList fileNames();

    /// Writes into `directory` (created if needed); returns the CSV files written, in the order
    /// of fileNames() (README.txt is always written last). Errors name the file and the run.
    static Result<std::vector<ExportedFile>> exportRun(const QString &dbPath, qint64 runId, const QString &directory);
};

} // namespace swarm::log

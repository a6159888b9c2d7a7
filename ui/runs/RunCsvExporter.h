#pragma once

#include "util/Result.h"

#include <QString>
#include <QStringList>

namespace swarm::ui {

/// One run of a run store as CSV, one file per table (runs, drones, samples, timing, events,
/// radio_packets, telemetry) plus README.txt, in the format of `swarmstation-cli export`: the
/// columns of docs/run-store.md in schema order, '.' decimals with the shortest text that reads
/// back the same double, NULL as an empty field, RFC 4180 quoting, BLOBs in hex.
///
/// The CLI's exporter lives in app/cli, above the UI, and core/ has none, so this is a small
/// second one that takes the columns from the file (SELECT *) instead of a list of its own.
class RunCsvExporter
{
public:
    /// Writes into `directory` (created if needed); returns the files written. Existing files
    /// are replaced; the caller asks first.
    static Result<QStringList> exportRun(const QString &dbPath, qint64 runId, const QString &directory);
    /// The file names exportRun writes, for the overwrite question.
    static QStringList fileNames();
};

} // namespace swarm::ui

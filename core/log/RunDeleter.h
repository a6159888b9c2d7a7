#pragma once

#include "util/Result.h"

#include <QString>

namespace swarm::log {

/// Deletes one run from a run store: every row of the run in every table of runTables()
/// (RunTables.h), children first, in one IMMEDIATE transaction (all or nothing; it waits up to
/// 2 s for the logger's batch). RunReader is read-only by design and RunStore writes only from
/// its logger thread, so this is the one other writer. A run still 'running' is refused inside
/// that transaction, so a flight being recorded cannot lose its rows. The file does not shrink
/// (no VACUUM): SQLite reuses the pages. Used by the runs browser.
class RunDeleter
{
public:
    /// Returns the number of rows deleted. Errors name the file and the run.
    static Result<qint64> deleteRun(const QString &dbPath, qint64 runId);
};

} // namespace swarm::log

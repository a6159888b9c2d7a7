#pragma once

#include "util/Result.h"

#include <QString>

namespace swarm::ui {

/// Deletes one run from a run store. RunReader is read-only by design, so this is the one
/// writer outside the logger thread: every row of the run in every table of docs/run-store.md,
/// in one IMMEDIATE transaction (all or nothing; it waits up to 2 s for the logger's batch).
/// A run still 'running' is refused inside that transaction, so a flight being recorded cannot
/// lose its rows. The file does not shrink (no VACUUM): SQLite reuses the pages.
class RunDeleter
{
public:
    /// Returns the number of rows deleted. Errors name the file and the run.
    static Result<qint64> deleteRun(const QString &dbPath, qint64 runId);
};

} // namespace swarm::ui

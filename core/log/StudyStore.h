#pragma once

#include "log/SqliteConnection.h"
#include "util/Result.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace swarm::log {

/// One cell of a controller comparison study (docs/study.md): a mission flown by one controller
/// at one drone count and seed, with or without the study's faults.
struct StudyCell
{
    QString mission;    ///< the mission's name
    QString controller; ///< the controller kind's mission name, e.g. "decentralized_mpc"
    int drones = 0;
    std::uint64_t seed = 1;
    bool faults = false;

    bool operator==(const StudyCell &) const = default;
};

/// A study as stored (table `studies`).
struct StudyInfo
{
    qint64 id = 0;
    QString name;
    QString startedAt; ///< ISO-8601 UTC
    QString command;   ///< the command line that ran it
    QString status;    ///< "running", "finished" or "aborted"
    int runCount = 0;
};

/// A run of a study and the cell it flew (table `study_runs`).
struct StudyRun
{
    qint64 runId = 0;
    StudyCell cell;
};

/// The studies of a run store: which runs belong to which study and what cell each one flew. The
/// runs themselves are ordinary runs (RunStore, RunReader). A writable StudyStore migrates the file
/// to the current schema as RunStore does; any number of them may write one file at once (SQLite
/// WAL, busy timeout), as the study's parallel cells do. Errors name the file and what failed.
class StudyStore
{
public:
    static Result<StudyStore> open(const QString &path);
    /// Reading only (the report, the runs browser): never migrates or writes.
    static Result<StudyStore> openReadOnly(const QString &path);

    Result<qint64> createStudy(const QString &name, const QString &command);
    Status addRun(qint64 studyId, qint64 runId, const StudyCell &cell);
    Status finishStudy(qint64 studyId, bool complete);

    /// Newest first; empty for a file without the study tables (an older schema).
    Result<std::vector<StudyInfo>> studies();
    Result<StudyInfo> study(qint64 studyId);
    /// In the order they were added.
    Result<std::vector<StudyRun>> runs(qint64 studyId);

    const QString &path() const { return m_db.path(); }

    /// How long a write waits for another connection's lock (a RunStore's batch, another cell).
    static constexpr int busyTimeoutMs = 5000;

private:
    StudyStore(SqliteConnection db, int version) : m_db(std::move(db)), m_version(version) {}
    bool hasStudyTables() const;
    Result<std::vector<StudyInfo>> queryStudies(const char *sql, qint64 studyId, const QString &what);
    Status requireStudy(qint64 studyId, const QString &what);

    SqliteConnection m_db;
    int m_version = 0; ///< the file's schema version at open
};

} // namespace swarm::log

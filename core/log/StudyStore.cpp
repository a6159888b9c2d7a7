#include "log/StudyStore.h"

#include "log/Schema.h"

#include <QFileInfo>

#include <sqlite3.h>

#include <chrono>
#include <thread>

namespace swarm::log {

namespace {

/// [ms] between two attempts of the WAL switch while another connection holds the file.
constexpr int kModeRetryMs = 10;

/// The schema version that added the tables `studies` and `study_runs` (core/log/Schema.cpp).
constexpr int studyTablesVersion = 5;

constexpr const char *studyColumns = "SELECT id, name, started_at, command, status, "
                                     "(SELECT COUNT(*) FROM study_runs WHERE study_id = studies.id) FROM studies ";

/// The cell's fields as docs/study.md names them; the error says which one and what was expected.
Status validateCell(const QString &path, const StudyCell &cell)
{
    if (cell.mission.trimmed().isEmpty())
        return makeError(path, QStringLiteral("study cell: mission: empty (expected the mission's name)"));
    if (cell.controller.trimmed().isEmpty())
        return makeError(path,
                         QStringLiteral("study cell: controller: empty (expected a controller kind, "
                                        "e.g. decentralized_mpc)"));
    if (cell.drones < 1)
        return makeError(path, QStringLiteral("study cell: drones: %1 (expected at least 1)").arg(cell.drones));
    return Done{};
}

} // namespace

Result<StudyStore> StudyStore::open(const QString &path)
{
    auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadWriteCreate);
    if (!db)
        return db.error();
    SqliteConnection connection = std::move(db).value();
    if (connection.isReadOnly())
        return makeError(path, QStringLiteral("the run store is read-only (file or directory not writable)"));
    sqlite3_busy_timeout(connection.get(), busyTimeoutMs);
    // WAL as the RunStore writes (docs/run-store.md): the parallel cells of a study and their
    // study rows share one file, readers never block them.
    // Connections opening one fresh file at once can get SQLITE_BUSY from the mode switch without
    // the busy handler being called (SQLite returns it at once where waiting could deadlock), so
    // the switch is retried within the busy timeout.
    for (int waited = 0;; waited += kModeRetryMs) {
        auto mode = connection.prepare("PRAGMA journal_mode = WAL", QStringLiteral("switching to WAL mode"));
        if (!mode)
            return mode.error();
        const int stepped = mode.value().step();
        if (stepped == SQLITE_ROW && mode.value().columnText(0) == QStringLiteral("wal"))
            break;
        if (stepped != SQLITE_BUSY || waited >= busyTimeoutMs)
            return connection.lastError(QStringLiteral("switching to WAL mode"));
        std::this_thread::sleep_for(std::chrono::milliseconds(kModeRetryMs));
    }
    if (auto keys = connection.exec("PRAGMA foreign_keys = ON", QStringLiteral("enabling foreign keys")); !keys)
        return keys.error();
    if (auto migrated = migrate(connection); !migrated)
        return migrated.error();
    return StudyStore(std::move(connection), currentSchemaVersion());
}

Result<StudyStore> StudyStore::openReadOnly(const QString &path)
{
    if (!path.startsWith(QStringLiteral("file:")) && !QFileInfo::exists(path))
        return makeError(path, QStringLiteral("no such run store file"));
    auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadOnly);
    if (!db)
        return db.error();
    SqliteConnection connection = std::move(db).value();
    sqlite3_busy_timeout(connection.get(), busyTimeoutMs);
    auto version = schemaVersion(connection);
    if (!version)
        return version.error();
    if (version.value() < 1)
        return makeError(path, QStringLiteral("not a run store (no schema_version table)"));
    if (version.value() > currentSchemaVersion()) {
        return makeError(path,
                         QStringLiteral("schema version %1 is newer than this build knows (%2)")
                             .arg(version.value())
                             .arg(currentSchemaVersion()));
    }
    return StudyStore(std::move(connection), version.value());
}

bool StudyStore::hasStudyTables() const
{
    return m_version >= studyTablesVersion;
}

Result<qint64> StudyStore::createStudy(const QString &name, const QString &command)
{
    const QString what = QStringLiteral("creating study '%1'").arg(name);
    if (name.trimmed().isEmpty())
        return makeError(m_db.path(), QStringLiteral("study name: empty (expected a name for the study)"));
    auto insert = m_db.prepare("INSERT INTO studies (name, started_at, command, status) "
                               "VALUES (?1, strftime('%Y-%m-%dT%H:%M:%fZ', 'now'), ?2, 'running')",
                               what);
    if (!insert)
        return insert.error();
    insert.value().bind(1, name);
    insert.value().bind(2, command);
    if (insert.value().step() != SQLITE_DONE)
        return m_db.lastError(what);
    return static_cast<qint64>(sqlite3_last_insert_rowid(m_db.get()));
}

Status StudyStore::requireStudy(qint64 studyId, const QString &what)
{
    if (!hasStudyTables())
        return makeError(m_db.path(),
                         what
                             + QStringLiteral(": no study %1 in this store (schema version %2 has no "
                                              "studies)")
                                   .arg(studyId)
                                   .arg(m_version));
    auto query = m_db.prepare("SELECT 1 FROM studies WHERE id = ?1", what);
    if (!query)
        return query.error();
    query.value().bind(1, static_cast<std::int64_t>(studyId));
    const int rc = query.value().step();
    if (rc == SQLITE_DONE)
        return makeError(m_db.path(), what + QStringLiteral(": no study %1 in this store").arg(studyId));
    if (rc != SQLITE_ROW)
        return m_db.lastError(what);
    return Done{};
}

Status StudyStore::addRun(qint64 studyId, qint64 runId, const StudyCell &cell)
{
    const QString what = QStringLiteral("adding run %1 to study %2").arg(runId).arg(studyId);
    if (auto valid = validateCell(m_db.path(), cell); !valid)
        return valid;
    // One write transaction: the checks and the insert see the same file (a deleter may be at work).
    if (auto begun = m_db.exec("BEGIN IMMEDIATE", what); !begun)
        return begun;
    Status done = requireStudy(studyId, what);
    if (done) {
        auto run = m_db.prepare("SELECT (SELECT COUNT(*) FROM runs WHERE id = ?1), "
                                "(SELECT study_id FROM study_runs WHERE run_id = ?1)",
                                what);
        if (!run) {
            done = run.error();
        } else {
            run.value().bind(1, static_cast<std::int64_t>(runId));
            if (run.value().step() != SQLITE_ROW)
                done = m_db.lastError(what);
            else if (run.value().columnInt(0) == 0)
                done = makeError(m_db.path(), what + QStringLiteral(": no run %1 in this store").arg(runId));
            else if (!run.value().columnIsNull(1))
                done = makeError(m_db.path(),
                                 what
                                     + QStringLiteral(": run %1 already belongs to study %2")
                                           .arg(runId)
                                           .arg(run.value().columnInt(1)));
        }
    }
    if (done) {
        auto insert =
            m_db.prepare("INSERT INTO study_runs (study_id, run_id, mission, controller, drones, seed, faults) "
                         "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
                         what);
        if (!insert) {
            done = insert.error();
        } else {
            SqliteStatement &st = insert.value();
            st.bind(1, static_cast<std::int64_t>(studyId));
            st.bind(2, static_cast<std::int64_t>(runId));
            st.bind(3, cell.mission);
            st.bind(4, cell.controller);
            st.bind(5, cell.drones);
            // SQLite integers are signed 64-bit: the seed's bits are stored as they are.
            st.bind(6, static_cast<std::int64_t>(cell.seed));
            st.bind(7, cell.faults ? 1 : 0);
            if (st.step() != SQLITE_DONE)
                done = m_db.lastError(what);
        }
    }
    if (done)
        done = m_db.exec("COMMIT", what);
    if (!done)
        (void)m_db.exec("ROLLBACK", what);
    return done;
}

Status StudyStore::finishStudy(qint64 studyId, bool complete)
{
    const QString what = QStringLiteral("finishing study %1").arg(studyId);
    if (auto known = requireStudy(studyId, what); !known)
        return known;
    auto update = m_db.prepare("UPDATE studies SET status = ?2 WHERE id = ?1", what);
    if (!update)
        return update.error();
    update.value().bind(1, static_cast<std::int64_t>(studyId));
    update.value().bindText(2, complete ? "finished" : "aborted");
    if (update.value().step() != SQLITE_DONE)
        return m_db.lastError(what);
    return Done{};
}

Result<std::vector<StudyInfo>> StudyStore::queryStudies(const char *sql, qint64 studyId, const QString &what)
{
    auto query = m_db.prepare(sql, what);
    if (!query)
        return query.error();
    SqliteStatement &st = query.value();
    if (studyId > 0)
        st.bind(1, static_cast<std::int64_t>(studyId));
    std::vector<StudyInfo> out;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        StudyInfo info;
        info.id = st.columnInt(0);
        info.name = st.columnText(1);
        info.startedAt = st.columnText(2);
        info.command = st.columnText(3);
        info.status = st.columnText(4);
        info.runCount = static_cast<int>(st.columnInt(5));
        out.push_back(std::move(info));
    }
    if (rc != SQLITE_DONE)
        return m_db.lastError(what);
    return out;
}

Result<std::vector<StudyInfo>> StudyStore::studies()
{
    if (!hasStudyTables())
        return std::vector<StudyInfo>{};
    static const QByteArray sql = QByteArray(studyColumns) + "ORDER BY id DESC";
    return queryStudies(sql.constData(), 0, QStringLiteral("listing studies"));
}

Result<StudyInfo> StudyStore::study(qint64 studyId)
{
    const QString what = QStringLiteral("reading study %1").arg(studyId);
    if (auto known = requireStudy(studyId, what); !known)
        return known.error();
    static const QByteArray sql = QByteArray(studyColumns) + "WHERE id = ?1";
    auto found = queryStudies(sql.constData(), studyId, what);
    if (!found)
        return found.error();
    if (found.value().empty())
        return makeError(m_db.path(), what + QStringLiteral(": no study %1 in this store").arg(studyId));
    return found.value().front();
}

Result<std::vector<StudyRun>> StudyStore::runs(qint64 studyId)
{
    const QString what = QStringLiteral("reading the runs of study %1").arg(studyId);
    if (auto known = requireStudy(studyId, what); !known)
        return known.error();
    auto query = m_db.prepare("SELECT run_id, mission, controller, drones, seed, faults FROM study_runs "
                              "WHERE study_id = ?1 ORDER BY rowid",
                              what);
    if (!query)
        return query.error();
    SqliteStatement &st = query.value();
    st.bind(1, static_cast<std::int64_t>(studyId));
    std::vector<StudyRun> out;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        StudyRun run;
        run.runId = st.columnInt(0);
        run.cell.mission = st.columnText(1);
        run.cell.controller = st.columnText(2);
        run.cell.drones = static_cast<int>(st.columnInt(3));
        run.cell.seed = static_cast<std::uint64_t>(st.columnInt(4));
        run.cell.faults = st.columnInt(5) != 0;
        out.push_back(std::move(run));
    }
    if (rc != SQLITE_DONE)
        return m_db.lastError(what);
    return out;
}

} // namespace swarm::log

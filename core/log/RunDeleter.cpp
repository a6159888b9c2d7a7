#include "log/RunDeleter.h"

#include "log/RunTables.h"
#include "log/Schema.h"
#include "log/SqliteConnection.h"

#include <QFileInfo>

#include <sqlite3.h>

#include <span>

namespace swarm::log {

namespace {

constexpr int kDeleteBusyTimeoutMs = 2000; // longer than the logger's batch latency (250 ms)

Result<qint64> deleteRunRows(SqliteConnection &db, qint64 runId)
{
    const QString what = QStringLiteral("deleting run %1").arg(runId);
    auto version = schemaVersion(db);
    if (!version)
        return version.error();
    auto status = db.prepare("SELECT status FROM runs WHERE id = ?1", what);
    if (!status)
        return status.error();
    status.value().bind(1, static_cast<std::int64_t>(runId));
    const int rc = status.value().step();
    if (rc == SQLITE_DONE)
        return makeError(db.path(), QStringLiteral("no run %1 in this store").arg(runId));
    if (rc != SQLITE_ROW)
        return db.lastError(what);
    if (status.value().columnText(0) == QLatin1String("running"))
        return makeError(db.path(),
                         QStringLiteral("run %1 is still being recorded; delete it once it has finished").arg(runId));

    qint64 deleted = 0;
    // Children first, the runs row last, so a delete never leaves rows pointing at no run.
    // Reverse iterators, not std::views::reverse: clang 14 with libstdc++ 12 cannot take a reverse
    // view of a std::span (the sanitizer build compiles with clang).
    const std::span<const RunTable> tables = runTables();
    for (auto it = tables.rbegin(); it != tables.rend(); ++it) {
        const RunTable &table = *it;
        if (table.sinceVersion > version.value())
            continue; // an older file has no such table (telemetry before version 2)
        const QByteArray sql = QByteArray("DELETE FROM ") + table.name + " WHERE " + table.runColumn + " = ?1";
        auto statement = db.prepare(sql.constData(), what);
        if (!statement)
            return statement.error();
        statement.value().bind(1, static_cast<std::int64_t>(runId));
        if (statement.value().step() != SQLITE_DONE)
            return db.lastError(what);
        deleted += sqlite3_changes(db.get());
    }
    return deleted;
}

} // namespace

Result<qint64> RunDeleter::deleteRun(const QString &dbPath, qint64 runId)
{
    if (!QFileInfo::exists(dbPath))
        return makeError(dbPath, QStringLiteral("no run store here"));
    auto opened = SqliteConnection::open(dbPath, SqliteConnection::Mode::ReadWriteCreate);
    if (!opened)
        return opened.error();
    SqliteConnection &db = opened.value();
    sqlite3_busy_timeout(db.get(), kDeleteBusyTimeoutMs);
    const QString what = QStringLiteral("deleting run %1").arg(runId);
    // IMMEDIATE takes the write lock before the status check, so the check and the deletes see
    // the same file.
    if (Status begun = db.exec("BEGIN IMMEDIATE", what); !begun)
        return begun.error();
    Result<qint64> deleted = deleteRunRows(db, runId);
    if (!deleted) {
        (void)db.exec("ROLLBACK", what);
        return deleted;
    }
    if (Status committed = db.exec("COMMIT", what); !committed) {
        (void)db.exec("ROLLBACK", what);
        return committed.error();
    }
    return deleted;
}

} // namespace swarm::log

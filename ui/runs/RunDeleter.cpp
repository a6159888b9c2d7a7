#include "runs/RunDeleter.h"

#include "log/SqliteConnection.h"
#include "runs/RunStoreTables.h"

#include <QFileInfo>

#include <sqlite3.h>

namespace swarm::ui {

namespace {

constexpr int kBusyTimeoutMs = 2000; // longer than the logger's batch latency (250 ms)

bool tableExists(log::SqliteConnection &db, const char *table)
{
    auto query = db.prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?1", QString());
    if (!query)
        return false;
    query.value().bindText(1, table);
    return query.value().step() == SQLITE_ROW;
}

Result<qint64> deleteRows(log::SqliteConnection &db, qint64 runId)
{
    const QString what = QStringLiteral("deleting run %1").arg(runId);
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
        return makeError(db.path(), QStringLiteral("run %1 is still being recorded; delete it once it has finished").arg(runId));

    qint64 deleted = 0;
    for (const RunTable &table : kRunTables) {
        if (!tableExists(db, table.name))
            continue; // a schema v1 file has no telemetry table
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
    auto opened = log::SqliteConnection::open(dbPath, log::SqliteConnection::Mode::ReadWriteCreate);
    if (!opened)
        return opened.error();
    log::SqliteConnection &db = opened.value();
    sqlite3_busy_timeout(db.get(), kBusyTimeoutMs);
    const QString what = QStringLiteral("deleting run %1").arg(runId);
    // IMMEDIATE takes the write lock before the status check, so the check and the deletes see
    // the same file.
    if (Status begun = db.exec("BEGIN IMMEDIATE", what); !begun)
        return begun.error();
    Result<qint64> deleted = deleteRows(db, runId);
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

} // namespace swarm::ui

#pragma once

#include "util/Result.h"

#include <QByteArray>
#include <QString>

#include <cstdint>

struct sqlite3;
struct sqlite3_stmt;

namespace swarm::log {

/// RAII prepared statement. Reused across rows: bind, step, reset.
class SqliteStatement
{
public:
    SqliteStatement() = default;
    SqliteStatement(sqlite3 *db, const char *sql);
    ~SqliteStatement();
    SqliteStatement(SqliteStatement &&other) noexcept;
    SqliteStatement &operator=(SqliteStatement &&other) noexcept;
    SqliteStatement(const SqliteStatement &) = delete;
    SqliteStatement &operator=(const SqliteStatement &) = delete;

    bool valid() const { return m_stmt != nullptr; }
    sqlite3_stmt *get() const { return m_stmt; }

    void bind(int column, double value);
    void bind(int column, std::int64_t value);
    void bind(int column, int value) { bind(column, static_cast<std::int64_t>(value)); }
    void bind(int column, const QString &value);
    void bindText(int column, const char *value); ///< static string only
    void bindBlob(int column, const void *data, int size);
    void bindNull(int column);

    /// Returns the sqlite result code (SQLITE_ROW, SQLITE_DONE or an error).
    int step();
    void reset();

    double columnDouble(int column) const;
    std::int64_t columnInt(int column) const;
    bool columnIsNull(int column) const;
    QString columnText(int column) const;
    QByteArray columnBlob(int column) const;

private:
    sqlite3_stmt *m_stmt = nullptr;
};

/// RAII connection. Not thread-safe by design: one owner thread (docs/architecture.md, Threads).
class SqliteConnection
{
public:
    SqliteConnection() = default;
    ~SqliteConnection();
    SqliteConnection(SqliteConnection &&other) noexcept;
    SqliteConnection &operator=(SqliteConnection &&other) noexcept;
    SqliteConnection(const SqliteConnection &) = delete;
    SqliteConnection &operator=(const SqliteConnection &) = delete;

    /// ReadOnly is the reader's mode (docs/run-store.md, Reading a store read-only): the file is
    /// opened SQLITE_OPEN_READONLY and never written. When its folder is not writable and there is
    /// no -wal file (no writer can be at work), it is opened immutable, so SQLite creates no -wal or
    /// -shm there; otherwise a plain read-only open sees a writer's committed batches, and on close
    /// the -wal/-shm SQLite made for the reader are removed when no other connection uses them.
    /// A file: URI is opened as given, without either.
    enum class Mode { ReadWriteCreate, ReadOnly };
    /// Opens path (a file name or a file: URI). Errors name the file.
    static Result<SqliteConnection> open(const QString &path, Mode mode);

    sqlite3 *get() const { return m_db; }
    const QString &path() const { return m_path; }
    bool isReadOnly() const;
    /// Opened with immutable=1: SQLite takes no locks and reads no WAL (a read-only folder).
    bool isImmutable() const { return m_immutable; }
    /// A ReadOnly open of a file in a folder that is not writable: a failure there is most
    /// likely a -wal that a reader cannot use without writing (the caller explains).
    bool inReadOnlyFolder() const { return m_readOnlyFolder; }

    /// Runs SQL without results; the error names the file and `what`.
    Status exec(const char *sql, const QString &what);
    Result<SqliteStatement> prepare(const char *sql, const QString &what);
    /// Error for the last failed call, naming the file and `what` failed.
    Error lastError(const QString &what) const;
    int lastErrorCode() const;

private:
    void close();

    sqlite3 *m_db = nullptr;
    QString m_path;
    QString m_tidyOnClose; ///< file whose reader-made -wal/-shm close() removes; empty for none
    bool m_immutable = false;
    bool m_readOnlyFolder = false;
};

} // namespace swarm::log

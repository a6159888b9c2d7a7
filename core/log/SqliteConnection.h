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

/// RAII connection. Not thread-safe by design: one owner thread (design.md, Threads).
class SqliteConnection
{
public:
    SqliteConnection() = default;
    ~SqliteConnection();
    SqliteConnection(SqliteConnection &&other) noexcept;
    SqliteConnection &operator=(SqliteConnection &&other) noexcept;
    SqliteConnection(const SqliteConnection &) = delete;
    SqliteConnection &operator=(const SqliteConnection &) = delete;

    enum class Mode { ReadWriteCreate, ReadOnly };
    /// Opens path (a file name or a file: URI). Errors name the file.
    static Result<SqliteConnection> open(const QString &path, Mode mode);

    sqlite3 *get() const { return m_db; }
    const QString &path() const { return m_path; }
    bool isReadOnly() const;

    /// Runs SQL without results; the error names the file and `what`.
    Status exec(const char *sql, const QString &what);
    Result<SqliteStatement> prepare(const char *sql, const QString &what);
    /// Error for the last failed call, naming the file and `what` failed.
    Error lastError(const QString &what) const;
    int lastErrorCode() const;

private:
    sqlite3 *m_db = nullptr;
    QString m_path;
};

} // namespace swarm::log

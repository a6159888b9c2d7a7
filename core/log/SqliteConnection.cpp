#include "log/SqliteConnection.h"

#include <sqlite3.h>

#include <utility>

namespace swarm::log {

SqliteStatement::SqliteStatement(sqlite3 *db, const char *sql)
{
    // SQLITE_PREPARE_PERSISTENT: these statements live for the whole connection.
    if (sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, &m_stmt, nullptr) != SQLITE_OK) {
        sqlite3_finalize(m_stmt);
        m_stmt = nullptr;
    }
}

SqliteStatement::~SqliteStatement()
{
    sqlite3_finalize(m_stmt);
}

SqliteStatement::SqliteStatement(SqliteStatement &&other) noexcept : m_stmt(std::exchange(other.m_stmt, nullptr)) {}

SqliteStatement &SqliteStatement::operator=(SqliteStatement &&other) noexcept
{
    if (this != &other) {
        sqlite3_finalize(m_stmt);
        m_stmt = std::exchange(other.m_stmt, nullptr);
    }
    return *this;
}

void SqliteStatement::bind(int column, double value) { sqlite3_bind_double(m_stmt, column, value); }
void SqliteStatement::bind(int column, std::int64_t value) { sqlite3_bind_int64(m_stmt, column, value); }

void SqliteStatement::bind(int column, const QString &value)
{
    if (value.isNull()) {
        sqlite3_bind_null(m_stmt, column);
        return;
    }
    const QByteArray utf8 = value.toUtf8();
    sqlite3_bind_text(m_stmt, column, utf8.constData(), static_cast<int>(utf8.size()), SQLITE_TRANSIENT);
}

void SqliteStatement::bindText(int column, const char *value)
{
    sqlite3_bind_text(m_stmt, column, value, -1, SQLITE_STATIC);
}

void SqliteStatement::bindBlob(int column, const void *data, int size)
{
    sqlite3_bind_blob(m_stmt, column, data, size, SQLITE_TRANSIENT);
}

void SqliteStatement::bindNull(int column) { sqlite3_bind_null(m_stmt, column); }

int SqliteStatement::step() { return sqlite3_step(m_stmt); }

void SqliteStatement::reset()
{
    // No sqlite3_clear_bindings: every caller binds every parameter, and the hot path is ~200k rows/s.
    sqlite3_reset(m_stmt);
}

double SqliteStatement::columnDouble(int column) const { return sqlite3_column_double(m_stmt, column); }
std::int64_t SqliteStatement::columnInt(int column) const { return sqlite3_column_int64(m_stmt, column); }
bool SqliteStatement::columnIsNull(int column) const { return sqlite3_column_type(m_stmt, column) == SQLITE_NULL; }

QString SqliteStatement::columnText(int column) const
{
    if (columnIsNull(column))
        return {};
    const auto *text = reinterpret_cast<const char *>(sqlite3_column_text(m_stmt, column));
    return QString::fromUtf8(text, sqlite3_column_bytes(m_stmt, column));
}

QByteArray SqliteStatement::columnBlob(int column) const
{
    const void *data = sqlite3_column_blob(m_stmt, column);
    return QByteArray(static_cast<const char *>(data), sqlite3_column_bytes(m_stmt, column));
}

SqliteConnection::~SqliteConnection()
{
    // close_v2 defers the close until unfinalized statements are gone, so order does not matter.
    sqlite3_close_v2(m_db);
}

SqliteConnection::SqliteConnection(SqliteConnection &&other) noexcept
    : m_db(std::exchange(other.m_db, nullptr)), m_path(std::move(other.m_path))
{
}

SqliteConnection &SqliteConnection::operator=(SqliteConnection &&other) noexcept
{
    if (this != &other) {
        sqlite3_close_v2(m_db);
        m_db = std::exchange(other.m_db, nullptr);
        m_path = std::move(other.m_path);
    }
    return *this;
}

Result<SqliteConnection> SqliteConnection::open(const QString &path, Mode mode)
{
    SqliteConnection connection;
    connection.m_path = path;
    int flags = SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX;
    flags |= mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    const QByteArray name = path.toUtf8();
    const int rc = sqlite3_open_v2(name.constData(), &connection.m_db, flags, nullptr);
    if (rc != SQLITE_OK) {
        const QString reason = connection.m_db ? QString::fromUtf8(sqlite3_errmsg(connection.m_db))
                                               : QString::fromUtf8(sqlite3_errstr(rc));
        return makeError(path, QStringLiteral("cannot open the run store: ") + reason);
    }
    sqlite3_extended_result_codes(connection.m_db, 1);
    return connection;
}

bool SqliteConnection::isReadOnly() const { return sqlite3_db_readonly(m_db, "main") == 1; }

Status SqliteConnection::exec(const char *sql, const QString &what)
{
    if (sqlite3_exec(m_db, sql, nullptr, nullptr, nullptr) != SQLITE_OK)
        return lastError(what);
    return Done{};
}

Result<SqliteStatement> SqliteConnection::prepare(const char *sql, const QString &what)
{
    SqliteStatement statement(m_db, sql);
    if (!statement.valid())
        return lastError(what);
    return statement;
}

Error SqliteConnection::lastError(const QString &what) const
{
    return makeError(m_path, what + QStringLiteral(" failed: ") + QString::fromUtf8(sqlite3_errmsg(m_db)) +
                                 QStringLiteral(" (sqlite code %1)").arg(sqlite3_extended_errcode(m_db)));
}

int SqliteConnection::lastErrorCode() const { return sqlite3_extended_errcode(m_db); }

} // namespace swarm::log

#include "log/SqliteConnection.h"

#include "util/FolderAccess.h"

#include <QFile>
#include <QFileInfo>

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

namespace sqlite_reader_detail {

/// "file:/abs/path?immutable=1" (sqlite.org/uri.html: '?', '#' and '%' in the path must be
/// %-escaped; sqlite decodes %HH back to the UTF-8 bytes a plain open would get).
QByteArray immutableUri(const QString &path)
{
    const QByteArray local = QFileInfo(path).absoluteFilePath().toUtf8();
    return QByteArrayLiteral("file:") + local.toPercentEncoding("/") + QByteArrayLiteral("?immutable=1");
}

qint64 walSize(const QString &path)
{
    const QFileInfo wal(path + QStringLiteral("-wal"));
    return wal.exists() ? wal.size() : -1;
}

/// A read-only connection cannot remove the -wal/-shm it made: SQLite deletes them only when the
/// last connection to close takes an EXCLUSIVE lock on the database, checkpoints and finds
/// nothing left, and a read-only file descriptor cannot take that lock (measured with SQLite
/// 3.40: after a read-only open and clean close both files stay, the -wal empty). So a brief
/// read-write connection does that close for the reader, through SQLite's own protocol: if any
/// other connection (a writer, another reader, in any process) still has the file open, the lock
/// fails and both files stay. Only an empty -wal is tidied: with nothing to checkpoint the close
/// writes nothing into the store (measured: same bytes and mtime); a -wal with frames is a
/// writer's, left for its next open.
void tidyReaderLeftovers(const QString &path)
{
    if (walSize(path) != 0)
        return;
    sqlite3 *db = nullptr;
    const QByteArray name = path.toUtf8();
    if (sqlite3_open_v2(name.constData(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX, nullptr) == SQLITE_OK
        && sqlite3_db_readonly(db, "main") == 0) {
        // The -wal is opened by the first read; close() only handles an open one.
        sqlite3_exec(db, "SELECT 1 FROM sqlite_master LIMIT 1", nullptr, nullptr, nullptr);
        // A writer may have committed and closed since the check above: then the frames are its,
        // and this connection must not checkpoint them into the store.
        if (walSize(path) != 0)
            sqlite3_db_config(db, SQLITE_DBCONFIG_NO_CKPT_ON_CLOSE, 1, nullptr);
    }
    sqlite3_close(db);
}

} // namespace sqlite_reader_detail

SqliteConnection::~SqliteConnection()
{
    close();
}

SqliteConnection::SqliteConnection(SqliteConnection &&other) noexcept
    : m_db(std::exchange(other.m_db, nullptr)), m_path(std::move(other.m_path)),
      m_tidyOnClose(std::exchange(other.m_tidyOnClose, QString())), m_immutable(other.m_immutable),
      m_readOnlyFolder(other.m_readOnlyFolder)
{
}

SqliteConnection &SqliteConnection::operator=(SqliteConnection &&other) noexcept
{
    if (this != &other) {
        close();
        m_db = std::exchange(other.m_db, nullptr);
        m_path = std::move(other.m_path);
        m_tidyOnClose = std::exchange(other.m_tidyOnClose, QString());
        m_immutable = other.m_immutable;
        m_readOnlyFolder = other.m_readOnlyFolder;
    }
    return *this;
}

void SqliteConnection::close()
{
    if (!m_db)
        return;
    // A statement still alive keeps the connection (and its lock) open: let close_v2 defer the
    // close, and skip the tidy, whose lock would fail anyway.
    if (sqlite3_close(m_db) != SQLITE_OK) {
        sqlite3_close_v2(m_db);
        m_tidyOnClose.clear();
    }
    m_db = nullptr;
    if (!m_tidyOnClose.isEmpty())
        sqlite_reader_detail::tidyReaderLeftovers(std::exchange(m_tidyOnClose, QString()));
}

Result<SqliteConnection> SqliteConnection::open(const QString &path, Mode mode)
{
    SqliteConnection connection;
    connection.m_path = path;
    int flags = SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX;
    flags |= mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    QByteArray name = path.toUtf8();
    if (mode == Mode::ReadOnly && !path.startsWith(QStringLiteral("file:"))) {
        connection.m_readOnlyFolder = !checkFolderWritable(QFileInfo(path).absolutePath()).ok();
        if (connection.m_readOnlyFolder && sqlite_reader_detail::walSize(path) < 0) {
            // sqlite.org/wal.html, Read-Only Databases: without a -wal nobody is writing, and a
            // reader that cannot create -wal/-shm here (or must not: root) reads it immutable.
            name = sqlite_reader_detail::immutableUri(path);
            connection.m_immutable = true;
        } else if (!connection.m_readOnlyFolder) {
            connection.m_tidyOnClose = QFileInfo(path).absoluteFilePath();
        }
        // Read-only folder with a -wal: a writer may be at work; SQLite reads its WAL through a
        // read-only -shm (3.22+), so the reader sees its batches.
    }
    const int rc = sqlite3_open_v2(name.constData(), &connection.m_db, flags, nullptr);
    if (rc != SQLITE_OK) {
        const QString reason = connection.m_db ? QString::fromUtf8(sqlite3_errmsg(connection.m_db))
                                               : QString::fromUtf8(sqlite3_errstr(rc));
        connection.m_tidyOnClose.clear();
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

#include "runs/RunCsvExporter.h"

#include "log/SqliteConnection.h"
#include "runs/RunStoreTables.h"

#include <QDir>
#include <QLocale>
#include <QSaveFile>

#include <sqlite3.h>

namespace swarm::ui {

namespace {

/// RFC 4180: quote a field holding a separator, a quote or a line break; double the quotes.
void appendText(QByteArray &line, const QByteArray &utf8)
{
    if (!utf8.contains(',') && !utf8.contains('"') && !utf8.contains('\n') && !utf8.contains('\r')) {
        line += utf8;
        return;
    }
    line += '"';
    for (const char c : utf8) {
        if (c == '"')
            line += '"';
        line += c;
    }
    line += '"';
}

void appendCell(QByteArray &line, sqlite3_stmt *st, int column)
{
    switch (sqlite3_column_type(st, column)) {
    case SQLITE_NULL:
        return;
    case SQLITE_INTEGER:
        line += QByteArray::number(static_cast<qint64>(sqlite3_column_int64(st, column)));
        return;
    case SQLITE_FLOAT:
        line += QByteArray::number(sqlite3_column_double(st, column), 'g', QLocale::FloatingPointShortest);
        return;
    case SQLITE_BLOB: {
        const auto *data = static_cast<const char *>(sqlite3_column_blob(st, column));
        line += QByteArray(data, sqlite3_column_bytes(st, column)).toHex();
        return;
    }
    default: {
        const auto *text = reinterpret_cast<const char *>(sqlite3_column_text(st, column));
        appendText(line, QByteArray(text, sqlite3_column_bytes(st, column)));
        return;
    }
    }
}

Result<qint64> exportTable(log::SqliteConnection &db, const RunTable &table, qint64 runId, const QString &path)
{
    const QByteArray sql = QByteArray("SELECT * FROM ") + table.name + " WHERE " + table.runColumn + " = ?1 ORDER BY "
                           + table.orderBy;
    const QString what = QStringLiteral("reading the %1 of run %2").arg(QLatin1String(table.name)).arg(runId);
    auto query = db.prepare(sql.constData(), what);
    if (!query)
        return query.error();
    log::SqliteStatement &st = query.value();
    st.bind(1, static_cast<std::int64_t>(runId));

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return makeError(path, QStringLiteral("cannot write: ") + file.errorString());
    const int columns = sqlite3_column_count(st.get());
    QByteArray line;
    for (int c = 0; c < columns; ++c) {
        if (c > 0)
            line += ',';
        line += sqlite3_column_name(st.get(), c);
    }
    file.write(line + '\n');
    qint64 rows = 0;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        line.clear();
        for (int c = 0; c < columns; ++c) {
            if (c > 0)
                line += ',';
            appendCell(line, st.get(), c);
        }
        line += '\n';
        file.write(line);
        ++rows;
    }
    if (rc != SQLITE_DONE)
        return db.lastError(what);
    if (!file.commit())
        return makeError(path, QStringLiteral("cannot write: ") + file.errorString());
    return rows;
}

QByteArray readme(qint64 runId, const QString &dbPath)
{
    return QStringLiteral(
               "Run %1 of the SwarmStation run store %2, one CSV file per table.\n"
               "The tables, columns, units and conventions are those of docs/run-store.md.\n\n"
               "Format: comma-separated, UTF-8, one header line with the column names, '.' as decimal\n"
               "separator, numbers with enough digits to read back the stored double exactly; an empty\n"
               "field is NULL (no value). Text with commas, quotes or line breaks is in double quotes,\n"
               "quotes doubled (RFC 4180); radio packet bytes are hexadecimal. Times t are s since the\n"
               "run start; the world frame is right-handed, z up, in metres; SI units except the cmd_*\n"
               "columns, which are as sent to the Crazyflie (degrees, deg/s, 16-bit thrust).\n\n"
               "  pandas:  pd.read_csv(\"samples.csv\")\n"
               "  Matlab:  readtable(\"samples.csv\")\n")
        .arg(runId)
        .arg(dbPath)
        .toUtf8();
}

} // namespace

QStringList RunCsvExporter::fileNames()
{
    QStringList names;
    // In the order of docs/run-store.md, the runs row first.
    for (auto it = kRunTables.rbegin(); it != kRunTables.rend(); ++it)
        names << QLatin1String(it->name) + QStringLiteral(".csv");
    names << QStringLiteral("README.txt");
    return names;
}

Result<QStringList> RunCsvExporter::exportRun(const QString &dbPath, qint64 runId, const QString &directory)
{
    auto opened = log::SqliteConnection::open(dbPath, log::SqliteConnection::Mode::ReadOnly);
    if (!opened)
        return opened.error();
    log::SqliteConnection &db = opened.value();
    auto exists = db.prepare("SELECT 1 FROM runs WHERE id = ?1", QStringLiteral("finding run %1").arg(runId));
    if (!exists)
        return exists.error();
    exists.value().bind(1, static_cast<std::int64_t>(runId));
    if (exists.value().step() != SQLITE_ROW)
        return makeError(dbPath, QStringLiteral("no run %1 in this store").arg(runId));
    const QDir dir(directory);
    if (!QDir().mkpath(dir.path()))
        return makeError(directory, QStringLiteral("cannot create the directory"));

    QStringList written;
    for (auto it = kRunTables.rbegin(); it != kRunTables.rend(); ++it) {
        auto table = db.prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?1", QString());
        if (!table)
            return table.error();
        table.value().bindText(1, it->name);
        if (table.value().step() != SQLITE_ROW)
            continue; // a schema v1 file has no telemetry table
        const QString path = dir.filePath(QLatin1String(it->name) + QStringLiteral(".csv"));
        if (auto rows = exportTable(db, *it, runId, path); !rows)
            return rows.error();
        written << path;
    }
    QSaveFile notes(dir.filePath(QStringLiteral("README.txt")));
    if (!notes.open(QIODevice::WriteOnly) || notes.write(readme(runId, dbPath)) < 0 || !notes.commit())
        return makeError(notes.fileName(), QStringLiteral("cannot write: ") + notes.errorString());
    written << notes.fileName();
    return written;
}

} // namespace swarm::ui

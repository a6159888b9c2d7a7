#include "log/RunCsvExporter.h"

#include "log/RunRecords.h"
#include "log/RunTables.h"
#include "log/Schema.h"
#include "log/SqliteConnection.h"

#include <QDir>
#include <QLocale>
#include <QSaveFile>

#include <sqlite3.h>

namespace swarm::log {

namespace {

const QString kReadme = QStringLiteral("README.txt");

QString csvFileName(const RunTable &table)
{
    return QLatin1String(table.name) + QStringLiteral(".csv");
}

/// RFC 4180: quote a field holding a separator, a quote or a line break; double the quotes.
void appendCsvText(QByteArray &line, const QByteArray &utf8)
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

void appendCsvCell(QByteArray &line, const SqliteStatement &st, int column, ColumnKind kind)
{
    if (st.columnIsNull(column))
        return; // NULL: an empty field
    switch (kind) {
    case ColumnKind::Real:
        // Shortest text that reads back to the same double ('.' decimal, any locale).
        line += QByteArray::number(st.columnDouble(column), 'g', QLocale::FloatingPointShortest);
        return;
    case ColumnKind::Integer: line += QByteArray::number(static_cast<qint64>(st.columnInt(column))); return;
    case ColumnKind::Text: appendCsvText(line, st.columnText(column).toUtf8()); return;
    case ColumnKind::Blob: line += st.columnBlob(column).toHex(); return;
    }
}

/// The SELECT of one table's run rows; a column newer than the file reads as NULL.
QByteArray selectOf(const RunTable &table, int fileVersion)
{
    QByteArray sql = "SELECT ";
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
        if (i > 0)
            sql += ',';
        sql += table.columns[i].sinceVersion <= fileVersion ? QByteArray(table.columns[i].name) : QByteArray("NULL");
    }
    return sql + " FROM " + table.name + " WHERE " + table.runColumn + " = ?1 ORDER BY " + table.orderBy;
}

/// Writes one table of the run to `path`; returns its row count.
Result<qint64> exportCsvTable(SqliteConnection &db, int fileVersion, const RunTable &table, qint64 runId,
                              const QString &path)
{
    QByteArray header;
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
        if (i > 0)
            header += ',';
        header += table.columns[i].name;
    }
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return makeError(path, QStringLiteral("cannot write: ") + file.errorString());
    file.write(header + '\n');

    qint64 rows = 0;
    if (table.sinceVersion <= fileVersion) {
        const QString what = QStringLiteral("reading the %1 of run %2").arg(QLatin1String(table.name)).arg(runId);
        auto query = db.prepare(selectOf(table, fileVersion).constData(), what);
        if (!query)
            return query.error();
        SqliteStatement &st = query.value();
        st.bind(1, static_cast<std::int64_t>(runId));
        QByteArray line;
        int rc = SQLITE_ROW;
        while ((rc = st.step()) == SQLITE_ROW) {
            line.clear();
            for (std::size_t i = 0; i < table.columns.size(); ++i) {
                if (i > 0)
                    line += ',';
                appendCsvCell(line, st, static_cast<int>(i), table.columns[i].kind);
            }
            line += '\n';
            file.write(line);
            ++rows;
        }
        if (rc != SQLITE_DONE)
            return db.lastError(what);
    }
    if (!file.commit())
        return makeError(path, QStringLiteral("cannot write: ") + file.errorString());
    return rows;
}

QByteArray readme(qint64 runId, const QString &dbPath)
{
    QString text =
        QStringLiteral("Run %1 of the SwarmStation run store %2, one CSV file per table.\n"
                       "The tables, units and conventions are those of docs/run-store.md.\n\n"
                       "Format: comma-separated, UTF-8, one header line with the column names, '.' as decimal\n"
                       "separator, numbers with enough digits to read back the stored double exactly; an empty\n"
                       "field is NULL (no value). Text with commas, quotes or line breaks is in double quotes,\n"
                       "quotes doubled (RFC 4180). Times t are s since the run start (virtual time in\n"
                       "simulation); the world frame is right-handed, z up, in metres; SI units except the\n"
                       "cmd_* columns, which are as sent to the Crazyflie.\n\n"
                       "  pandas:  pd.read_csv(\"samples.csv\")\n"
                       "  Matlab:  readtable(\"samples.csv\")\n")
            .arg(runId)
            .arg(dbPath);
    for (const RunTable &table : runTables()) {
        text += QStringLiteral("\n%1: %2\n").arg(csvFileName(table), QLatin1String(table.about));
        for (const RunColumn &c : table.columns) {
            const QString meaning = QLatin1String(c.meaning);
            text += meaning.isEmpty() ? QStringLiteral("  %1\n").arg(QLatin1String(c.name))
                                      : QStringLiteral("  %1: %2\n").arg(QLatin1String(c.name), -17).arg(meaning);
        }
    }
    text += QStringLiteral("\nFlight state codes (samples.flight_state):\n");
    for (const FlightState state : flightStatesByCode())
        text += QStringLiteral("  %1 %2\n").arg(flightStateCode(state), 2).arg(QLatin1String(flightStateName(state)));
    return text.toUtf8();
}

} // namespace

QStringList RunCsvExporter::fileNames()
{
    QStringList names;
    for (const RunTable &table : runTables())
        names << csvFileName(table);
    names << kReadme;
    return names;
}

Result<std::vector<ExportedFile>> RunCsvExporter::exportRun(const QString &dbPath, qint64 runId,
                                                            const QString &directory)
{
    auto opened = SqliteConnection::open(dbPath, SqliteConnection::Mode::ReadOnly);
    if (!opened)
        return opened.error();
    SqliteConnection &db = opened.value();
    sqlite3_busy_timeout(db.get(), 1000); // as RunReader: a writer's batch commit is brief
    auto version = schemaVersion(db);
    if (!version)
        return version.error();
    if (version.value() < 1 || version.value() > currentSchemaVersion())
        return makeError(dbPath,
                         QStringLiteral("schema version %1 is not one this build can export").arg(version.value()));
    auto exists = db.prepare("SELECT 1 FROM runs WHERE id = ?1", QStringLiteral("finding run %1").arg(runId));
    if (!exists)
        return exists.error();
    exists.value().bind(1, static_cast<std::int64_t>(runId));
    if (exists.value().step() != SQLITE_ROW)
        return makeError(dbPath, QStringLiteral("no run %1 in this store").arg(runId));
    const QDir dir(directory);
    if (!QDir().mkpath(dir.path()))
        return makeError(directory, QStringLiteral("cannot create the directory"));

    std::vector<ExportedFile> written;
    for (const RunTable &table : runTables()) {
        const QString name = csvFileName(table);
        auto rows = exportCsvTable(db, version.value(), table, runId, dir.filePath(name));
        if (!rows)
            return rows.error();
        written.push_back({name, QLatin1String(table.name), rows.value()});
    }
    QSaveFile notes(dir.filePath(kReadme));
    if (!notes.open(QIODevice::WriteOnly) || notes.write(readme(runId, dbPath)) < 0 || !notes.commit())
        return makeError(notes.fileName(), QStringLiteral("cannot write: ") + notes.errorString());
    return written;
}

} // namespace swarm::log

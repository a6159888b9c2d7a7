#include "ExportCommand.h"

#include "CliSupport.h"
#include "RunStoreArguments.h"

#include "log/SqliteConnection.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QSaveFile>
#include <QTextStream>

#include <sqlite3.h>

#include <vector>

namespace swarm::cli {

namespace {

// The tables and columns of docs/run-store.md (schema version 2), in its order and with its
// units. The CSV header is the column names; README.txt is written from the units.
enum class Cell { Real, Integer, Text, Hex };

struct Column
{
    const char *name;
    Cell cell;
    const char *meaning;
};

struct Table
{
    const char *name;
    const char *where; ///< selects the run, parameter ?1
    const char *orderBy;
    const char *about;
    std::vector<Column> columns;
};

const std::vector<Table> &tables()
{
    static const std::vector<Table> all = {
        {"runs", "id = ?1", "id", "the run itself (one row)",
         {{"id", Cell::Integer, "run id"},
          {"started_at", Cell::Text, "ISO-8601 UTC wall-clock start"},
          {"mission_name", Cell::Text, ""},
          {"mission_json", Cell::Text, "the mission file as flown (JSON)"},
          {"controller", Cell::Text, "e.g. cgmres-mpc"},
          {"parameters_json", Cell::Text, "controller and engine parameters (JSON)"},
          {"software_version", Cell::Text, "SwarmStation version that wrote the run"},
          {"status", Cell::Text, "running, finished or aborted"},
          {"ended_at", Cell::Text, "ISO-8601 UTC; empty while running"}}},
        {"drones", "run_id = ?1", "drone", "the drones of the run",
         {{"run_id", Cell::Integer, ""},
          {"drone", Cell::Integer, "0-based index used by every other file"},
          {"name", Cell::Text, "e.g. cf0"},
          {"uri", Cell::Text, "radio URI"},
          {"rigid_body_id", Cell::Integer, "motion-capture rigid body id; empty if none"}}},
        {"samples", "run_id = ?1", "t, drone", "one row per drone per control tick",
         {{"run_id", Cell::Integer, ""},
          {"drone", Cell::Integer, ""},
          {"t", Cell::Real, "s since run start"},
          {"x", Cell::Real, "estimated position, m (world frame, z up)"},
          {"y", Cell::Real, "m"},
          {"z", Cell::Real, "m"},
          {"vx", Cell::Real, "estimated velocity, m/s"},
          {"vy", Cell::Real, "m/s"},
          {"vz", Cell::Real, "m/s"},
          {"yaw", Cell::Real, "rad"},
          {"ref_x", Cell::Real, "reference position, m"},
          {"ref_y", Cell::Real, "m"},
          {"ref_z", Cell::Real, "m"},
          {"ref_vx", Cell::Real, "reference velocity, m/s"},
          {"ref_vy", Cell::Real, "m/s"},
          {"ref_vz", Cell::Real, "m/s"},
          {"cmd_roll_deg", Cell::Real, "commanded roll, degrees (as sent over CRTP)"},
          {"cmd_pitch_deg", Cell::Real, "commanded pitch, degrees"},
          {"cmd_yaw_rate_dps", Cell::Real, "commanded yaw rate, deg/s"},
          {"cmd_thrust", Cell::Integer, "commanded thrust, 0..65535 (16-bit CRTP)"},
          {"flight_state", Cell::Integer,
           "0 idle, 1 ready, 2 taking_off, 3 hovering, 4 formation, 5 landing, 6 landed, 7 emergency, "
           "8 connecting, 9 lost"}}},
        {"timing", "run_id = ?1", "t, tick", "one row per control tick",
         {{"run_id", Cell::Integer, ""},
          {"tick", Cell::Integer, "tick number from 0"},
          {"t", Cell::Real, "s since run start"},
          {"loop_period_s", Cell::Real, "measured period since the previous tick, s"},
          {"controller_s", Cell::Real, "controller step time, s"},
          {"latency_s", Cell::Real, "age of the mocap frame when the setpoints left, s"},
          {"residual", Cell::Real, "solver optimality residual, dimensionless"},
          {"status", Cell::Text, "solver status, e.g. ok"}}},
        {"events", "run_id = ?1", "t, id", "what happened, as it happened",
         {{"id", Cell::Integer, "insertion order"},
          {"run_id", Cell::Integer, ""},
          {"t", Cell::Real, "s since run start"},
          {"drone", Cell::Integer, "empty for swarm-wide events"},
          {"kind", Cell::Text, "dotted category: mission.*, safety.*, run.aborted, log.*"},
          {"message", Cell::Text, "human-readable detail"}}},
        {"radio_packets", "run_id = ?1", "t, rowid", "raw radio packets",
         {{"run_id", Cell::Integer, ""},
          {"drone", Cell::Integer, ""},
          {"t", Cell::Real, "s since run start"},
          {"direction", Cell::Text, "up (PC to drone) or down (ack payload, drone to PC)"},
          {"bytes", Cell::Hex, "the CRTP packet including its header byte, hexadecimal (2 digits a byte)"}}},
        {"telemetry", "run_id = ?1", "t, drone", "onboard telemetry per drone",
         {{"run_id", Cell::Integer, ""},
          {"drone", Cell::Integer, ""},
          {"t", Cell::Real, "s since run start"},
          {"battery_v", Cell::Real, "pm.vbat, V; empty until the log block streams"},
          {"link_quality_pct", Cell::Real, "acked share of the recent packets, %"},
          {"supervisor_state", Cell::Integer, "supervisor.info code; empty when unknown"}}},
    };
    return all;
}

QString fileNameOf(const Table &table) { return QLatin1String(table.name) + QStringLiteral(".csv"); }

/// RFC 4180: quote a field holding a separator, a quote or a line break; double the quotes.
void appendText(QByteArray &line, const QString &text)
{
    const QByteArray utf8 = text.toUtf8();
    if (!utf8.contains(',') && !utf8.contains('"') && !utf8.contains('\n') && !utf8.contains('\r')) {
        line += utf8;
        return;
    }
    line += '"';
    for (char c : utf8) {
        if (c == '"')
            line += '"';
        line += c;
    }
    line += '"';
}

void appendCell(QByteArray &line, const log::SqliteStatement &st, int column, Cell cell)
{
    if (st.columnIsNull(column))
        return; // NULL: an empty field
    switch (cell) {
    case Cell::Real:
        // Shortest text that reads back to the same double ('.' decimal, any locale).
        line += QByteArray::number(st.columnDouble(column), 'g', QLocale::FloatingPointShortest);
        return;
    case Cell::Integer:
        line += QByteArray::number(static_cast<qint64>(st.columnInt(column)));
        return;
    case Cell::Text:
        appendText(line, st.columnText(column));
        return;
    case Cell::Hex:
        line += st.columnBlob(column).toHex();
        return;
    }
}

/// Writes one table of the run to `path`; returns its row count.
Result<qint64> exportTable(log::SqliteConnection &db, const Table &table, qint64 runId, const QString &path)
{
    QByteArray header, sql = "SELECT ";
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
        const char *separator = i == 0 ? "" : ",";
        header += separator;
        header += table.columns[i].name;
        sql += separator;
        sql += table.columns[i].name;
    }
    sql += QByteArray(" FROM ") + table.name + " WHERE " + table.where + " ORDER BY " + table.orderBy;
    const QString what = QStringLiteral("reading the %1 of run %2").arg(QLatin1String(table.name)).arg(runId);
    auto query = db.prepare(sql.constData(), what);
    if (!query)
        return query.error();
    log::SqliteStatement &st = query.value();
    st.bind(1, static_cast<std::int64_t>(runId));

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return makeError(path, QStringLiteral("cannot write: ") + file.errorString());
    file.write(header + '\n');
    qint64 rows = 0;
    QByteArray line;
    int rc = SQLITE_ROW;
    while ((rc = st.step()) == SQLITE_ROW) {
        line.clear();
        for (std::size_t i = 0; i < table.columns.size(); ++i) {
            if (i > 0)
                line += ',';
            appendCell(line, st, static_cast<int>(i), table.columns[i].cell);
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
    QString text = QStringLiteral(
        "Run %1 of the SwarmStation run store %2, one CSV file per table.\n"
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
    for (const Table &table : tables()) {
        text += QStringLiteral("\n%1: %2\n").arg(fileNameOf(table), QLatin1String(table.about));
        for (const Column &c : table.columns) {
            const QString meaning = QLatin1String(c.meaning);
            text += meaning.isEmpty() ? QStringLiteral("  %1\n").arg(QLatin1String(c.name))
                                      : QStringLiteral("  %1: %2\n").arg(QLatin1String(c.name), -17).arg(meaning);
        }
    }
    return text.toUtf8();
}

} // namespace

int runExport(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Exports one run as CSV files, one per table (runs, drones, samples, timing, events, "
        "radio_packets, telemetry), with a README.txt of the columns and units. Refuses to "
        "overwrite files unless --force."));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption db = runStoreOption();
    const QCommandLineOption run = runIdOption();
    const QCommandLineOption csv(QStringLiteral("csv"), QStringLiteral("Directory to write the CSV files to (created if needed)."),
                                 QStringLiteral("DIR"));
    const QCommandLineOption force(QStringLiteral("force"), QStringLiteral("Overwrite existing files."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print what was written as one JSON object."));
    parser.addOptions({db, run, csv, force, json});
    if (auto exit = parseArguments(parser, help, arguments))
        return *exit;

    auto runId = parseRunId(parser, run);
    if (!runId)
        return fail(runId.error().toString());
    if (!parser.isSet(csv) || parser.value(csv).isEmpty())
        return fail(QStringLiteral("--csv: missing; give the directory to write to"));
    auto reader = openRunStore(parser.value(db));
    if (!reader)
        return fail(reader.error().toString());
    if (auto found = findRun(reader.value(), runId.value()); !found)
        return fail(found.error().toString());
    auto connection = log::SqliteConnection::open(reader.value().path(), log::SqliteConnection::Mode::ReadOnly);
    if (!connection)
        return fail(connection.error().toString());

    // Check everything before writing anything: no half-overwritten export.
    const QDir dir(parser.value(csv));
    QStringList files;
    for (const Table &table : tables())
        files << fileNameOf(table);
    files << QStringLiteral("README.txt");
    if (!parser.isSet(force)) {
        for (const QString &name : files) {
            if (QFileInfo::exists(dir.filePath(name)))
                return fail(QStringLiteral("%1: exists; use --force to overwrite").arg(dir.filePath(name)));
        }
    }
    if (!QDir().mkpath(dir.path()))
        return fail(QStringLiteral("%1: cannot create the directory").arg(dir.path()));

    QJsonArray written;
    for (const Table &table : tables()) {
        const QString path = dir.filePath(fileNameOf(table));
        auto rows = exportTable(connection.value(), table, runId.value(), path);
        if (!rows)
            return fail(rows.error().toString());
        written.append(QJsonObject{{QStringLiteral("file"), fileNameOf(table)},
                                   {QStringLiteral("table"), QLatin1String(table.name)},
                                   {QStringLiteral("rows"), rows.value()}});
    }
    QSaveFile notes(dir.filePath(QStringLiteral("README.txt")));
    if (!notes.open(QIODevice::WriteOnly) || notes.write(readme(runId.value(), reader.value().path())) < 0 || !notes.commit())
        return fail(QStringLiteral("%1: cannot write: %2").arg(notes.fileName(), notes.errorString()));

    if (parser.isSet(json)) {
        const QJsonObject result{{QStringLiteral("run_id"), runId.value()},
                                 {QStringLiteral("dir"), QDir(dir).absolutePath()},
                                 {QStringLiteral("files"), written}};
        QTextStream(stdout) << QJsonDocument(result).toJson(QJsonDocument::Compact) << '\n';
        return 0;
    }
    QTextStream out(stdout);
    out << QStringLiteral("Exported run %1 to %2:\n").arg(runId.value()).arg(QDir(dir).absolutePath());
    for (const QJsonValue &f : written) {
        const qint64 rows = f[QStringLiteral("rows")].toInteger();
        out << QStringLiteral("  %1 %2 %3\n")
                   .arg(f[QStringLiteral("file")].toString(), -18)
                   .arg(rows)
                   .arg(rows == 1 ? QStringLiteral("row") : QStringLiteral("rows"));
    }
    out << "  README.txt         columns and units\n";
    return 0;
}

} // namespace swarm::cli

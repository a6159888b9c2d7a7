#include "ExportCommand.h"

#include "CliSupport.h"
#include "RunStoreArguments.h"

#include "log/RunCsvExporter.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

namespace swarm::cli {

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

    // Check everything before writing anything: no half-overwritten export.
    const QDir dir(parser.value(csv));
    const QStringList files = log::RunCsvExporter::fileNames();
    if (!parser.isSet(force)) {
        for (const QString &name : files) {
            if (QFileInfo::exists(dir.filePath(name)))
                return fail(QStringLiteral("%1: exists; use --force to overwrite").arg(dir.filePath(name)));
        }
    }
    auto exported = log::RunCsvExporter::exportRun(reader.value().path(), runId.value(), dir.path());
    if (!exported)
        return fail(exported.error().toString());
    QJsonArray written;
    for (const log::ExportedFile &f : exported.value()) {
        written.append(QJsonObject{{QStringLiteral("file"), f.fileName},
                                   {QStringLiteral("table"), f.table},
                                   {QStringLiteral("rows"), f.rows}});
    }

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

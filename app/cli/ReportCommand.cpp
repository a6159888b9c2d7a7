#include "ReportCommand.h"

#include "CliSupport.h"
#include "RunStoreArguments.h"

#include "report/Report.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTextStream>

#include <unistd.h>

namespace swarm::cli {

namespace {

/// --compare takes one id per occurrence or a comma-separated list ("--compare 4,5").
Result<std::vector<qint64>> parseCompareIds(const QStringList &values)
{
    std::vector<qint64> ids;
    for (const QString &value : values) {
        for (const QString &part : value.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            bool ok = false;
            const qint64 id = part.trimmed().toLongLong(&ok);
            if (!ok || id < 1)
                return makeError(QStringLiteral("--compare"),
                                 QStringLiteral("expected run ids (whole numbers >= 1), got \"%1\"").arg(part));
            ids.push_back(id);
        }
    }
    return ids;
}

/// Outside a login session (CI, containers, ssh as root) XDG_RUNTIME_DIR is unset and Qt's GUI
/// start-up warns on stderr before falling back to a private directory in /tmp. Using that
/// directory ourselves keeps the command's stderr to its one line; if it cannot be made private,
/// Qt decides (and warns) as before.
void provideRuntimeDirectory()
{
    if (!qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR"))
        return;
    const QString path = QDir::tempPath() + QStringLiteral("/runtime-%1").arg(getuid());
    if (!QDir().mkpath(path))
        return;
    const QFileInfo info(path);
    if (info.ownerId() != getuid()
        || !QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner))
        return;
    qputenv("XDG_RUNTIME_DIR", QFile::encodeName(path));
}

} // namespace

std::unique_ptr<QCoreApplication> makeReportApplication(int &argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")
        && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    provideRuntimeDirectory();
    return std::make_unique<QApplication>(argc, argv);
}

int runReport(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Writes the report of one run (thesis §6.3-6.10: metrics, radio delay, motion capture, yaw, position, "
        "trajectory, formation deviation, speed reference, loop timing, battery, link and events), or with "
        "--compare a comparison of runs, as self-contained HTML or as an A4 PDF, chosen by the extension of "
        "--out. Prints the path written."));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption db = runStoreOption();
    const QCommandLineOption run = runIdOption();
    const QCommandLineOption compare(QStringLiteral("compare"),
                                     QStringLiteral("Compare with this run (repeat, or a comma-separated list): "
                                                    "metrics side by side, overlaid deviation and timing."),
                                     QStringLiteral("ID"));
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Report file to write: .html, .htm or .pdf."),
                                 QStringLiteral("FILE"));
    parser.addOptions({db, run, compare, out});
    if (const std::optional<int> exit = parseArguments(parser, help, arguments))
        return *exit;

    const auto runId = parseRunId(parser, run);
    if (!runId)
        return fail(runId.error().toString());
    const auto compareIds = parseCompareIds(parser.values(compare));
    if (!compareIds)
        return fail(compareIds.error().toString());
    if (!parser.isSet(out) || parser.value(out).isEmpty())
        return fail(QStringLiteral("--out: missing; give the report file to write (.html, .htm or .pdf)"));
    if (const auto format = report::formatForPath(parser.value(out)); !format)
        return fail(format.error().toString());
    // Rendering takes seconds; find out first whether the report could be saved at all.
    if (const Status writable = report::checkReportWritable(parser.value(out)); !writable)
        return fail(writable.error().toString());
    if (auto reader = openRunStore(parser.value(db)); !reader)
        return fail(reader.error().toString());

    const auto written = report::writeReport(parser.value(db), runId.value(), compareIds.value(), parser.value(out));
    if (!written)
        return fail(written.error().toString());
    QTextStream(stdout) << written.value() << '\n';
    return 0;
}

} // namespace swarm::cli

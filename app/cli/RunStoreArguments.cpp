#include "RunStoreArguments.h"

#include "CliSupport.h"
#include "session/RunStoreLocation.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QTextStream>

namespace swarm::cli {

QString defaultRunStorePath()
{
    return session::defaultRunStorePath();
}

QCommandLineOption runStoreOption()
{
    const QString path = defaultRunStorePath();
    return QCommandLineOption(QStringLiteral("db"),
                              QStringLiteral("Run store file to read. Default: %1 (shared with the GUI; "
                                             "$XDG_DATA_HOME moves it), where `simulate` records its runs.")
                                  .arg(path),
                              QStringLiteral("FILE"), path);
}

Result<QString> runStoreToRecordInto(const QString &path)
{
    if (path.isEmpty())
        return makeError(QStringLiteral("--db"), QStringLiteral("expected a file name"));
    const QString folder = QFileInfo(path).absolutePath();
    if (!QDir().mkpath(folder))
        return makeError(folder, QStringLiteral("cannot create the run store's folder"));
    return QFileInfo(path).absoluteFilePath();
}

QCommandLineOption runIdOption()
{
    return QCommandLineOption(QStringLiteral("run"), QStringLiteral("Run id, as `swarmstation-cli runs` lists them."),
                              QStringLiteral("ID"));
}

std::optional<int> parseArguments(QCommandLineParser &parser, const QCommandLineOption &help,
                                  const QStringList &arguments, qsizetype positionals)
{
    if (!parser.parse(arguments))
        return fail(parser.errorText());
    if (parser.isSet(help) || parser.isSet(QStringLiteral("help-all"))) {
        // helpText() names the bare executable; show the subcommand too.
        QString text = parser.helpText();
        const QString executable = QCoreApplication::arguments().value(0);
        const qsizetype at = executable.isEmpty() ? -1 : text.indexOf(executable);
        if (at >= 0)
            text.replace(at, executable.size(), arguments.value(0));
        QTextStream(stdout) << text;
        return 0;
    }
    if (parser.positionalArguments().size() > positionals)
        return fail(QStringLiteral("unexpected argument \"%1\"; try --help").arg(parser.positionalArguments().at(positionals)));
    return std::nullopt;
}

Result<log::RunReader> openRunStore(const QString &path)
{
    // RunReader::open refuses a missing file too; say here what the user can do about it.
    if (!QFileInfo(path).isFile())
        return makeError(path, QStringLiteral("no such run store file (give one with --db)"));
    return log::RunReader::open(path);
}

Result<qint64> parseRunId(const QCommandLineParser &parser, const QCommandLineOption &run)
{
    if (!parser.isSet(run))
        return makeError(QStringLiteral("--run"), QStringLiteral("missing; give a run id (see `swarmstation-cli runs`)"));
    bool ok = false;
    const QString text = parser.value(run);
    const qint64 id = text.toLongLong(&ok);
    if (!ok || id < 1)
        return makeError(QStringLiteral("--run"), QStringLiteral("expected a run id (a whole number >= 1), got \"%1\"").arg(text));
    return id;
}

Result<log::RunSummary> findRun(log::RunReader &reader, qint64 runId)
{
    auto runs = reader.listRuns();
    if (!runs)
        return runs.error();
    for (const log::RunSummary &run : runs.value()) {
        if (run.id == runId)
            return run;
    }
    return makeError(reader.path(), QStringLiteral("no run %1 in this store").arg(runId));
}

} // namespace swarm::cli

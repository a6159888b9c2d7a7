// swarmstation-cli: the headless face of SwarmStation (docs/architecture.md, Contracts). Each
// subcommand lives in its own file; this main only dispatches.

#include "CliSupport.h"
#include "ExportCommand.h"
#include "FlyCommand.h"
#include "ImportCrazyswarmCommand.h"
#include "MetricsCommand.h"
#include "MocapCommand.h"
#include "RadiosCommand.h"
#include "ReportCommand.h"
#include "RunsCommand.h"
#include "SimulateCommand.h"
#include "StudyCommand.h"

#include <QCoreApplication>
#include <QTextStream>

#include <functional>
#include <memory>

namespace {

struct Command
{
    const char *name;
    const char *summary;
    std::function<int(const QStringList &)> run;
};

const Command kCommands[] = {
    {"simulate", "fly the built-in simulated swarm headless", swarm::cli::runSimulate},
    {"study", "controller comparison: missions x controllers x sizes x seeds (docs/study.md)", swarm::cli::runStudy},
    {"fly", "pre-flight, authorise and fly a mission on Crazyflies (or --simulate)",
     [](const QStringList &a) { return swarm::cli::runFly(a); }},
    {"runs", "list the runs of a run store", swarm::cli::runRuns},
    {"metrics", "formation metrics of one run (docs/metrics.md)", swarm::cli::runMetrics},
    {"export", "export one run as CSV files, one per table", swarm::cli::runExport},
    {"report", "HTML or PDF report of a run or a comparison of runs", swarm::cli::runReport},
    {"mocap", "listen to an OptiTrack Motive server (docs/mocap.md)", swarm::cli::runMocap},
    {"radios", "list the Crazyradio dongles on this machine (docs/radio.md)", swarm::cli::runRadios},
    {"import-crazyswarm", "a Crazyswarm2 crazyflies.yaml into a mission file (docs/missions.md)",
     swarm::cli::runImportCrazyswarm},
};

QString usage()
{
    QString text = QStringLiteral("usage: swarmstation-cli <command> [--help]\ncommands:\n");
    for (const Command &c : kCommands)
        text += QStringLiteral("  %1 %2\n").arg(QLatin1String(c.name), -17).arg(QLatin1String(c.summary));
    return text;
}

} // namespace

int main(int argc, char *argv[])
{
    // Only the reports draw (QCustomPlot widgets, offscreen): only report and study (--out) get a
    // QApplication.
    const bool draws = argc > 1 && (qstrcmp(argv[1], "report") == 0 || qstrcmp(argv[1], "study") == 0);
    const auto app =
        draws ? swarm::cli::makeReportApplication(argc, argv) : std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("swarmstation-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(SWARM_VERSION));
    QStringList arguments = QCoreApplication::arguments();
    if (arguments.size() < 2 || arguments.at(1) == QStringLiteral("--help")
        || arguments.at(1) == QStringLiteral("-h")) {
        QTextStream(arguments.size() < 2 ? stderr : stdout) << usage();
        return arguments.size() < 2 ? swarm::cli::kExitFailure : 0;
    }
    if (arguments.at(1) == QStringLiteral("--version")) {
        QTextStream(stdout) << "swarmstation-cli " << SWARM_VERSION << '\n';
        return 0;
    }
    const QString name = arguments.takeAt(1);
    for (const Command &c : kCommands) {
        if (name == QLatin1String(c.name)) {
            arguments[0] += QLatin1Char(' ') + name; // "swarmstation-cli simulate" in --help
            return c.run(arguments);
        }
    }
    return swarm::cli::fail(QStringLiteral("unknown command \"%1\"; try --help").arg(name));
}

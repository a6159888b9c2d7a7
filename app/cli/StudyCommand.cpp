// swarmstation-cli study: the controller comparison (docs/study.md). The cells are planned and
// flown by core/study (StudyPlan, StudyRunner); this file reads the options, draws the progress,
// and prints the table.

#include "StudyCommand.h"

#include "CliSupport.h"
#include "ProgressReporter.h"
#include "RunStoreArguments.h"

#include "report/Report.h"
#include "report/StudyReport.h"
#include "study/StudyRunner.h"

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLoggingCategory>
#include <QTextStream>

#include <cmath>

#include <unistd.h>

namespace swarm::cli {

namespace {

QString cellName(const log::StudyCell &c)
{
    return QStringLiteral("%1 / %2 / %3 drones / seed %4%5")
        .arg(c.mission, c.controller)
        .arg(c.drones)
        .arg(c.seed)
        .arg(c.faults ? QStringLiteral(" / faults") : QString());
}

QString duration(double seconds)
{
    const int s = static_cast<int>(std::lround(seconds));
    return s >= 60 ? QStringLiteral("%1 min %2 s").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'))
                   : QStringLiteral("%1 s").arg(s);
}

QString secondsOrDash(const std::optional<double> &s)
{
    return s ? QStringLiteral("%1").arg(*s, 0, 'f', 2) : QStringLiteral("-");
}

/// The time left from the work done so far (StudyRunner::cost): elapsed x left / done.
class TimeLeft
{
public:
    explicit TimeLeft(double total) : m_total(total) { m_clock.start(); }
    void done(double cost) { m_done += cost; }
    QString text() const
    {
        if (m_done <= 0.0)
            return QStringLiteral("time left: estimating");
        const double elapsed = static_cast<double>(m_clock.elapsed()) / 1000.0;
        return QStringLiteral("about %1 left").arg(duration(elapsed * (m_total - m_done) / m_done));
    }
    double fraction() const { return m_total > 0.0 ? m_done / m_total : 1.0; }

private:
    QElapsedTimer m_clock;
    double m_total;
    double m_done = 0.0;
};

void printTable(QTextStream &out, const study::StudyPlan &plan, const std::vector<study::CellOutcome> &outcomes)
{
    out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9 %10 %11 %12 %13 %14\n")
               .arg(QStringLiteral("mission"), -22)
               .arg(QStringLiteral("controller"), -18)
               .arg(QStringLiteral("drones"), 6)
               .arg(QStringLiteral("seed"), 4)
               .arg(QStringLiteral("faults"), -6)
               .arg(QStringLiteral("status"), -8)
               .arg(QStringLiteral("run"), 5)
               .arg(QStringLiteral("T_f s"), 6)
               .arg(QStringLiteral("mean dev"), 9)
               .arg(QStringLiteral("max dev"), 9)
               .arg(QStringLiteral("min dist"), 9)
               .arg(QStringLiteral("ctrl ms"), 8)
               .arg(QStringLiteral("p99 ms"), 8)
               .arg(QStringLiteral("wall s"), 6);
    for (std::size_t i = 0; i < outcomes.size(); ++i) {
        const log::StudyCell &c = plan.cells()[i].cell;
        const study::CellOutcome &o = outcomes[i];
        QString line = QStringLiteral("%1 %2 %3 %4 %5 %6 ")
                           .arg(c.mission, -22)
                           .arg(c.controller, -18)
                           .arg(c.drones, 6)
                           .arg(c.seed, 4)
                           .arg(c.faults ? QStringLiteral("yes") : QStringLiteral("no"), -6)
                           .arg(study::cellOutcomeName(o.kind), -8);
        if (o.metrics) {
            const log::RunMetrics &m = *o.metrics;
            const log::FormationEpisode *e = m.episodes.empty() ? nullptr : &m.episodes.front();
            const log::TimingStatistics &t = m.timing.controller;
            line += QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8")
                        .arg(o.runId, 5)
                        .arg(e ? secondsOrDash(e->timeToFormation) : QStringLiteral("never"), 6)
                        .arg(e ? millimetres(e->meanDeviation) : QStringLiteral("-"), 9)
                        .arg(e ? millimetres(e->maxDeviation) : QStringLiteral("-"), 9)
                        .arg(m.minInterDroneDistance ? millimetres(*m.minInterDroneDistance) : QStringLiteral("-"), 9)
                        .arg(t.count ? QString::number(t.median * 1000.0, 'f', 3) : QStringLiteral("-"), 8)
                        .arg(t.count ? QString::number(t.p99 * 1000.0, 'f', 3) : QStringLiteral("-"), 8)
                        .arg(o.wallSeconds, 6, 'f', 1);
        } else if (o.runId) {
            line += QStringLiteral("%1 (no metrics)").arg(o.runId, 5);
        }
        if (!o.reason.isEmpty())
            line += QStringLiteral("  %1").arg(o.reason);
        out << line.trimmed() << '\n';
    }
}

QJsonObject cellJson(const log::StudyCell &c, const study::CellOutcome &o)
{
    QJsonObject j{{QStringLiteral("mission"), c.mission},
                  {QStringLiteral("controller"), c.controller},
                  {QStringLiteral("drones"), c.drones},
                  {QStringLiteral("seed"), static_cast<double>(c.seed)},
                  {QStringLiteral("faults"), c.faults},
                  {QStringLiteral("status"), study::cellOutcomeName(o.kind)},
                  {QStringLiteral("reason"), o.reason.isEmpty() ? QJsonValue() : QJsonValue(o.reason)},
                  {QStringLiteral("run_id"), o.runId ? QJsonValue(static_cast<double>(o.runId)) : QJsonValue()},
                  {QStringLiteral("simulated_s"), o.simulatedSeconds},
                  {QStringLiteral("wall_s"), o.wallSeconds}};
    j.insert(QStringLiteral("metrics"), o.metrics ? QJsonValue(o.metrics->toJson()) : QJsonValue());
    return j;
}

struct Summary
{
    int finished = 0, notFinished = 0, skipped = 0;
};

Summary summarise(const std::vector<study::CellOutcome> &outcomes)
{
    Summary s;
    for (const study::CellOutcome &o : outcomes) {
        if (o.kind == study::CellOutcome::Kind::Finished)
            ++s.finished;
        else if (o.kind == study::CellOutcome::Kind::Skipped)
            ++s.skipped;
        else
            ++s.notFinished;
    }
    return s;
}

} // namespace

int runStudy(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Runs a controller comparison study (docs/study.md): every mission x controller x drone count x seed "
        "(and, with --faults, each also with a mocap loss and a radio blackout), flown in virtual time on parallel "
        "worker threads, each cell a run in the run store tagged with the study. Prints one line per cell "
        "(skipped cells with the reason), the study id, and with --out writes the comparison report. "
        "Exit code 0 when every cell that could fly finished, 1 when some did not, 2 on bad input."));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption missionsOption(
        QStringLiteral("missions"),
        QStringLiteral(
            "Mission files with a study block (docs/missions.md, \"Study\"), separated by commas; may be repeated."),
        QStringLiteral("F,..."));
    const QCommandLineOption controllersOption(
        QStringLiteral("controllers"),
        QStringLiteral("Controller kinds (controller.kind: centralized_mpc, hover_pid, decentralized_mpc, "
                       "potential_field, consensus), separated by commas."),
        QStringLiteral("K,..."));
    const QCommandLineOption dronesOption(QStringLiteral("drones"), QStringLiteral("Drone counts, e.g. 4,9,16,25,50."),
                                          QStringLiteral("N,..."));
    const QCommandLineOption seedsOption(QStringLiteral("seeds"),
                                         QStringLiteral("Number of seeds: each cell flies with seeds 1..N."),
                                         QStringLiteral("N"));
    const QCommandLineOption faultsOption(
        QStringLiteral("faults"),
        QStringLiteral("Every cell also with the study's faults (docs/study.md, \"Faults\")."));
    const QCommandLineOption dbOption(
        QStringLiteral("db"),
        QStringLiteral("Run store file to record into, created if missing. Default: %1.").arg(defaultRunStorePath()),
        QStringLiteral("FILE"), defaultRunStorePath());
    const QCommandLineOption outOption(
        QStringLiteral("out"),
        QStringLiteral("Write the study's comparison report to FILE: .html or .pdf (docs/reports.md, Study reports)."),
        QStringLiteral("FILE"));
    const QCommandLineOption threadsOption(
        QStringLiteral("threads"), QStringLiteral("Cells flown at once; default: the machine's hardware threads."),
        QStringLiteral("N"));
    const QCommandLineOption nameOption(QStringLiteral("name"),
                                        QStringLiteral("The study's name in the run store. Default: \"study\"."),
                                        QStringLiteral("NAME"), QStringLiteral("study"));
    const QCommandLineOption jsonOption(
        QStringLiteral("json"),
        QStringLiteral("Print one JSON object {\"study\", \"db\", \"cells\"}; no progress bar."));
    parser.addOptions({missionsOption, controllersOption, dronesOption, seedsOption, faultsOption, dbOption, outOption,
                       threadsOption, nameOption, jsonOption});
    if (auto exit = parseArguments(parser, help, arguments))
        return *exit;

    for (const QCommandLineOption *required : {&missionsOption, &controllersOption, &dronesOption, &seedsOption}) {
        if (!parser.isSet(*required))
            return fail(QStringLiteral("--%1: missing; see --help").arg(required->names().constFirst()));
    }
    study::StudyRequest request;
    request.missions = parser.values(missionsOption);
    request.controllers = parser.values(controllersOption);
    request.drones = parser.values(dronesOption);
    request.seeds = parser.value(seedsOption);
    request.faults = parser.isSet(faultsOption);
    study::StudyRunner::Options options;
    if (parser.isSet(threadsOption)) {
        bool ok = false;
        options.threads = parser.value(threadsOption).toInt(&ok);
        if (!ok || options.threads < 1 || options.threads > 256)
            return fail(QStringLiteral("--threads: expected a whole number in [1, 256], got \"%1\"")
                            .arg(parser.value(threadsOption)));
    }
    // A report that cannot be written is bad input, found before the cells fly, not after.
    const QString outPath = parser.value(outOption);
    if (!outPath.isEmpty()) {
        if (auto format = report::formatForPath(outPath); !format)
            return fail(QStringLiteral("--out: ") + format.error().toString());
        if (Status writable = report::checkReportWritable(outPath); !writable)
            return fail(QStringLiteral("--out: ") + writable.error().toString());
    }
    Result<study::StudyPlan> planned = study::StudyPlan::fromRequest(request);
    if (!planned)
        return fail(planned.error().toString());
    const study::StudyPlan &plan = planned.value();
    Result<QString> db = runStoreToRecordInto(parser.value(dbOption));
    if (!db)
        return fail(db.error().toString());
    options.databasePath = db.value();
    options.name = parser.value(nameOption);
    options.command = arguments.join(QLatin1Char(' '));
    const bool json = parser.isSet(jsonOption);

    // The engines' debug lines go into the run store anyway (as in simulate).
    QLoggingCategory::setFilterRules(QStringLiteral("swarm.*.debug=false\nswarm.*.info=false"));
    study::StudyRunner runner(plan, options);
    double total = 0.0;
    for (const study::PlannedCell &c : plan.cells())
        total += study::StudyRunner::cost(c);
    TimeLeft left(total);
    QElapsedTimer wall;
    wall.start();
    Result<study::StudyRunResult> ran = [&] {
        ProgressReporter reporter(!json && isatty(STDERR_FILENO), false);
        QString flying;
        auto result = runner.run(
            [&](std::size_t i) {
                flying = cellName(plan.cells()[i].cell);
                reporter.setLabel(QStringLiteral("%1  (%2)").arg(flying, left.text()));
            },
            [&](std::size_t i, const study::CellOutcome &) {
                left.done(study::StudyRunner::cost(plan.cells()[i]));
                reporter.set(left.fraction());
                reporter.setLabel(QStringLiteral("%1  (%2)").arg(flying, left.text()));
            });
        reporter.finish();
        return result;
    }();
    if (!ran)
        return fail(ran.error().toString());
    const std::vector<study::CellOutcome> &outcomes = ran.value().outcomes;
    const qint64 studyId = ran.value().studyId;
    const Summary summary = summarise(outcomes);
    const double wallSeconds = static_cast<double>(wall.elapsed()) / 1000.0;

    QTextStream out(stdout);
    if (json) {
        QJsonArray cells;
        for (std::size_t i = 0; i < outcomes.size(); ++i)
            cells.append(cellJson(plan.cells()[i].cell, outcomes[i]));
        out << QJsonDocument(QJsonObject{{QStringLiteral("study"), static_cast<double>(studyId)},
                                         {QStringLiteral("db"), options.databasePath},
                                         {QStringLiteral("cells"), cells},
                                         {QStringLiteral("threads"), runner.threads()},
                                         {QStringLiteral("wall_s"), wallSeconds}})
                   .toJson(QJsonDocument::Compact)
            << '\n';
    } else {
        printTable(out, plan, outcomes);
        out << QStringLiteral("Study %1: %2 cells: %3 finished, %4 did not finish, %5 skipped; %6 of wall time on %7 "
                              "threads; run store %8\n")
                   .arg(studyId)
                   .arg(outcomes.size())
                   .arg(summary.finished)
                   .arg(summary.notFinished)
                   .arg(summary.skipped)
                   .arg(duration(wallSeconds))
                   .arg(runner.threads())
                   .arg(options.databasePath);
    }
    if (!outPath.isEmpty()) {
        Result<QString> written = report::writeStudyReport(options.databasePath, studyId, outPath);
        if (!written)
            return fail(written.error().toString());
        if (!json)
            out << QStringLiteral("Report: %1\n").arg(written.value());
    }
    return summary.notFinished > 0 ? 1 : 0;
}

} // namespace swarm::cli

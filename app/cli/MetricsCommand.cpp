#include "MetricsCommand.h"

#include "CliSupport.h"
#include "RunStoreArguments.h"

#include "log/FormationMetrics.h"

#include <QJsonDocument>
#include <QTextStream>

#include <cmath>

namespace swarm::cli {

namespace {

using log::RunMetrics;

QString droneName(const RunMetrics &m, int index)
{
    for (const log::DroneInfo &d : m.drones) {
        if (d.index == index && !d.name.isEmpty())
            return d.name;
    }
    return QStringLiteral("drone %1").arg(index);
}

QString seconds(const std::optional<double> &s)
{
    return s ? QStringLiteral("%1 s").arg(*s, 0, 'f', 2) : QStringLiteral("never");
}

QString percent(double p) { return QStringLiteral("%1 %").arg(p, 0, 'f', 1); }

QString milliseconds(double s) { return QStringLiteral("%1 ms").arg(s * 1000.0, 0, 'f', 3); }

void printEpisode(QTextStream &out, const log::FormationEpisode &e, int number)
{
    out << QStringLiteral("Formation episode %1: t = %2 s to %3 s (%4 s, %5 ticks)\n")
               .arg(number)
               .arg(e.start, 0, 'f', 2)
               .arg(e.end, 0, 'f', 2)
               .arg(e.end - e.start, 0, 'f', 2)
               .arg(e.ticks);
    out << QStringLiteral("  %1 %2 %3 %4 %5\n")
               .arg(QStringLiteral(""), -10)
               .arg(QStringLiteral("T_f"), 9)
               .arg(QStringLiteral("mean dev"), 10)
               .arg(QStringLiteral("max dev"), 10)
               .arg(QStringLiteral("in formation"), 13);
    const auto row = [&](const QString &name, const std::optional<double> &tf, double mean, double max, double pct) {
        out << QStringLiteral("  %1 %2 %3 %4 %5\n")
                   .arg(name, -10)
                   .arg(seconds(tf), 9)
                   .arg(millimetres(mean), 10)
                   .arg(millimetres(max), 10)
                   .arg(percent(pct), 13);
    };
    row(QStringLiteral("formation"), e.timeToFormation, e.meanDeviation, e.maxDeviation, e.timeInFormationPercent);
    for (const log::DroneFormationMetrics &d : e.drones) {
        row(d.name.isEmpty() ? QStringLiteral("drone %1").arg(d.drone) : d.name, d.timeToFormation, d.meanDeviation,
            d.maxDeviation, d.timeInFormationPercent);
    }
}

void printTiming(QTextStream &out, const log::ControlTimingMetrics &t)
{
    out << QStringLiteral("Controller timing: %1 ticks, %2 with a solver status other than ok\n")
               .arg(t.ticks)
               .arg(t.solverNotOk);
    if (t.ticks == 0)
        return;
    out << QStringLiteral("  %1 %2 %3 %4 %5\n")
               .arg(QStringLiteral(""), -12)
               .arg(QStringLiteral("mean"), 11)
               .arg(QStringLiteral("median"), 11)
               .arg(QStringLiteral("p99"), 11)
               .arg(QStringLiteral("max"), 11);
    const auto row = [&](const char *name, const log::TimingStatistics &s) {
        if (s.count == 0) {
            out << QStringLiteral("  %1 %2\n").arg(QLatin1String(name), -12).arg(QStringLiteral("(no values)"), 11);
            return;
        }
        out << QStringLiteral("  %1 %2 %3 %4 %5\n")
                   .arg(QLatin1String(name), -12)
                   .arg(milliseconds(s.mean), 11)
                   .arg(milliseconds(s.median), 11)
                   .arg(milliseconds(s.p99), 11)
                   .arg(milliseconds(s.max), 11);
    };
    row("controller", t.controller);
    row("loop period", t.loopPeriod);
    row("jitter", t.jitter);
    row("latency", t.latency);
}

void printMetrics(const RunMetrics &m)
{
    QTextStream out(stdout);
    out << QStringLiteral("Run %1 \"%2\" (%3): %4 s, %5 drones; threshold %6 cm, deviation window %7 s\n")
               .arg(m.runId)
               .arg(m.missionName, QLatin1String(log::runStatusName(m.status)))
               .arg(m.duration, 0, 'f', 2)
               .arg(m.droneCount)
               .arg(m.settings.formationThreshold * 100.0, 0, 'g', 3)
               .arg(m.settings.deviationWindow, 0, 'g', 3);
    if (m.episodes.empty())
        out << "No formation episode (no stretch with every airborne drone in the formation state).\n";
    for (std::size_t i = 0; i < m.episodes.size(); ++i)
        printEpisode(out, m.episodes[i], static_cast<int>(i) + 1);
    if (m.minInterDroneDistance) {
        out << QStringLiteral("Closest approach: %1 m, %2 and %3 at t = %4 s\n")
                   .arg(*m.minInterDroneDistance, 0, 'f', 3)
                   .arg(droneName(m, m.closestPairA), droneName(m, m.closestPairB))
                   .arg(m.closestPairTime, 0, 'f', 2);
    } else {
        out << "Closest approach: never two drones airborne at once.\n";
    }
    printTiming(out, m.timing);
    out << QStringLiteral("Safety events: %1. All drones landed: %2.\n")
               .arg(m.safetyEvents)
               .arg(m.allLanded ? QStringLiteral("yes") : QStringLiteral("NO"));
}

/// A number option in (0, max] (or [0, max] when zero is allowed).
Result<double> parseNumber(const QCommandLineParser &parser, const QCommandLineOption &option, bool zeroAllowed,
                           double max, const char *unit)
{
    bool ok = false;
    const QString text = parser.value(option);
    const double value = text.toDouble(&ok);
    const bool inRange = ok && std::isfinite(value) && (zeroAllowed ? value >= 0.0 : value > 0.0) && value <= max;
    if (!inRange) {
        return makeError(QStringLiteral("--") + option.names().constFirst(),
                         QStringLiteral("expected a number in %1%2, %3] %4, got \"%5\"")
                             .arg(zeroAllowed ? QStringLiteral("[") : QStringLiteral("("))
                             .arg(0)
                             .arg(max)
                             .arg(QLatin1String(unit), text));
    }
    return value;
}

} // namespace

int runMetrics(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Computes the formation metrics of one run (docs/metrics.md, thesis 6.2): per formation "
        "episode and drone the time to formation, mean and max deviation and time in formation; "
        "the closest approach of two drones; controller timing; safety events."));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption db = runStoreOption();
    const QCommandLineOption run = runIdOption();
    const QCommandLineOption threshold(QStringLiteral("threshold"),
                                       QStringLiteral("Formation threshold in m: a drone is in formation closer than this to its reference (default: 0.05)."),
                                       QStringLiteral("M"), QString::number(log::MetricsSettings{}.formationThreshold));
    const QCommandLineOption window(QStringLiteral("window"),
                                    QStringLiteral("Deviation window in s: the mean deviation is over [T_f, T_f + window] (default: 10)."),
                                    QStringLiteral("S"), QString::number(log::MetricsSettings{}.deviationWindow));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the metrics as one JSON object."));
    parser.addOptions({db, run, threshold, window, json});
    if (auto exit = parseArguments(parser, help, arguments))
        return *exit;

    auto runId = parseRunId(parser, run);
    if (!runId)
        return fail(runId.error().toString());
    log::MetricsSettings settings;
    auto thresholdValue = parseNumber(parser, threshold, false, 10.0, "m");
    if (!thresholdValue)
        return fail(thresholdValue.error().toString());
    settings.formationThreshold = thresholdValue.value();
    auto windowValue = parseNumber(parser, window, true, 3600.0, "s");
    if (!windowValue)
        return fail(windowValue.error().toString());
    settings.deviationWindow = windowValue.value();

    auto reader = openRunStore(parser.value(db));
    if (!reader)
        return fail(reader.error().toString());
    auto metrics = log::computeRunMetrics(reader.value(), runId.value(), settings);
    if (!metrics)
        return fail(metrics.error().toString());
    if (parser.isSet(json))
        QTextStream(stdout) << QJsonDocument(metrics.value().toJson()).toJson(QJsonDocument::Compact) << '\n';
    else
        printMetrics(metrics.value());
    return 0;
}

} // namespace swarm::cli

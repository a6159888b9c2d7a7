#include "FlightReport.h"

#include "CliSupport.h"

#include "log/FormationMetrics.h"
#include "log/RunReader.h"

#include <QJsonDocument>

#include <optional>

namespace swarm::cli {

namespace {

QString milliseconds(const log::TimingStatistics &s, double value)
{
    return s.count > 0 ? QStringLiteral("%1 ms").arg(value * 1000.0, 0, 'f', 3) : QStringLiteral("-");
}

void printEpisodes(QTextStream &out, const log::RunMetrics &m)
{
    if (m.episodes.empty()) {
        out << "Formation: no episode (never every airborne drone in formation)\n";
        return;
    }
    out << QStringLiteral("Formation %1 %2 %3 %4 %5 %6\n")
               .arg(QStringLiteral("episode"), -8)
               .arg(QStringLiteral("from"), 9)
               .arg(QStringLiteral("T_f"), 8)
               .arg(QStringLiteral("mean dev"), 9)
               .arg(QStringLiteral("max dev"), 9)
               .arg(QStringLiteral("in formation"), 13);
    for (std::size_t i = 0; i < m.episodes.size(); ++i) {
        const log::FormationEpisode &e = m.episodes[i];
        out << QStringLiteral("          %1 %2 %3 %4 %5 %6\n")
                   .arg(static_cast<int>(i) + 1, -8)
                   .arg(QStringLiteral("%1 s").arg(e.start, 0, 'f', 1), 9)
                   .arg(e.timeToFormation ? QStringLiteral("%1 s").arg(*e.timeToFormation, 0, 'f', 2) : QStringLiteral("never"), 8)
                   .arg(millimetres(e.meanDeviation), 9)
                   .arg(millimetres(e.maxDeviation), 9)
                   .arg(QStringLiteral("%1 %").arg(e.timeInFormationPercent, 0, 'f', 1), 13);
    }
}

void printMetrics(QTextStream &out, const mission::Mission &mission, const log::RunMetrics &m)
{
    printEpisodes(out, m);
    if (m.minInterDroneDistance) {
        out << QStringLiteral("Closest approach: %1 m (%2 and %3 at t = %4 s)\n")
                   .arg(*m.minInterDroneDistance, 0, 'f', 3)
                   .arg(droneName(mission, static_cast<std::size_t>(std::max(0, m.closestPairA))),
                        droneName(mission, static_cast<std::size_t>(std::max(0, m.closestPairB))))
                   .arg(m.closestPairTime, 0, 'f', 2);
    } else {
        out << "Closest approach: never two drones airborne at once\n";
    }
    const log::ControlTimingMetrics &t = m.timing;
    out << QStringLiteral("Controller step: median %1, p99 %2 (%3 ticks, %4 not ok)\n")
               .arg(milliseconds(t.controller, t.controller.median), milliseconds(t.controller, t.controller.p99))
               .arg(t.ticks)
               .arg(t.solverNotOk);
    out << QStringLiteral("Loop period: p99 jitter %1, max %2 (|period - %3 ms|)\n")
               .arg(milliseconds(t.jitter, t.jitter.p99), milliseconds(t.jitter, t.jitter.max))
               .arg(m.settings.nominalPeriod * 1000.0, 0, 'g', 3);
    out << QStringLiteral("Safety events: %1\n").arg(m.safetyEvents);
}

void printSummary(QTextStream &out, const mission::Mission &mission, const session::SessionResult &r,
                  const std::optional<log::RunMetrics> &metrics, const FlightOutput &output)
{
    for (const QString &line : output.headline)
        out << line << '\n';
    out << QStringLiteral("Recorded as run %1 in %2\n").arg(r.runId).arg(output.databasePath);
    QStringList states;
    for (std::size_t i = 0; i < r.finalStates.size(); ++i)
        states << droneName(mission, i) + QLatin1Char(' ') + QLatin1String(engine::toString(r.finalStates[i]));
    out << QStringLiteral("Final states: %1\n").arg(states.join(QStringLiteral(", ")));
    if (metrics)
        printMetrics(out, mission, *metrics);
    out << (r.allLanded ? "Every drone landed.\n" : "NOT every drone landed.\n");
    out << (r.finished ? QStringLiteral("Run %1 finished.\n").arg(r.runId)
                       : QStringLiteral("Run %1 aborted: %2\n").arg(r.runId).arg(r.abortReason));
}

} // namespace

QString droneName(const mission::Mission &mission, std::size_t index)
{
    return index < mission.drones.size() ? mission.drones[index].name : QStringLiteral("drone %1").arg(index);
}

int reportFlight(const mission::Mission &mission, const session::SessionResult &result, const FlightOutput &output,
                 QTextStream &out, QTextStream &err)
{
    log::MetricsSettings settings;
    settings.nominalPeriod = output.nominalPeriod;
    std::optional<log::RunMetrics> metrics;
    QString metricsError;
    auto reader = log::RunReader::open(output.databasePath);
    if (!reader) {
        metricsError = reader.error().toString();
    } else if (auto computed = log::computeRunMetrics(reader.value(), result.runId, settings)) {
        metrics = std::move(computed).value();
    } else {
        metricsError = computed.error().toString();
    }

    if (output.json) {
        QJsonObject object = output.extra;
        object.insert(QStringLiteral("session"), result.toJson());
        object.insert(QStringLiteral("metrics"), metrics ? QJsonValue(metrics->toJson()) : QJsonValue());
        object.insert(QStringLiteral("db"), output.databasePath);
        out << QJsonDocument(object).toJson(QJsonDocument::Compact) << '\n';
    } else {
        printSummary(out, mission, result, metrics, output);
    }
    out.flush();
    if (!metrics) {
        err << "swarmstation-cli: " << QStringLiteral("metrics of run %1: %2").arg(result.runId).arg(metricsError) << '\n';
        return kExitFailure;
    }
    if (result.finished)
        return 0;
    err << "swarmstation-cli: " << (result.flew ? QString() : QStringLiteral("nothing flew: "))
        << (output.reason.isEmpty() ? result.abortReason : output.reason) << '\n';
    return result.exitCode();
}

} // namespace swarm::cli

// Section 1: what was flown, whether it completed, and the formation metrics with pass/fail.

#include "report/Html.h"
#include "report/RunSections.h"

namespace swarm::report {

namespace {

using html::escaped;

QString timestamp(const QDateTime &t)
{
    return t.isValid() ? t.toUTC().toString(Qt::ISODateWithMs) : QStringLiteral("–");
}

QString statusNote(const RunData &run)
{
    switch (run.run.status) {
    case log::RunStatus::Finished:
        return {};
    case log::RunStatus::Aborted:
        return QStringLiteral(
                   "<p style=\"background-color:#fff3cd; padding:4px\"><b>This run was aborted</b> "
                   "(runs.status = aborted): its recording stopped at t = %1 s, before the flight was finished "
                   "(a crash, a kill or a power loss of the recording process, or an operator abort). The "
                   "sections below show what was recorded; those whose data is missing say so.</p>\n")
            .arg(run.duration, 0, 'f', 2);
    case log::RunStatus::Running:
        return QStringLiteral(
            "<p style=\"background-color:#fff3cd; padding:4px\"><b>This run is still marked running</b>: "
            "either it is being recorded now (the report shows what was committed so far) or the recording "
            "process died and no store has reopened the file since.</p>\n");
    }
    return {};
}

QString runInfoTable(const RunData &run)
{
    const log::RunInfo &info = run.run.info;
    html::Table t({QStringLiteral("field"), QStringLiteral("value")});
    auto add = [&t](const QString &k, const QString &v) { t.addRow({escaped(k), v}); };
    add(QStringLiteral("run id"), QString::number(run.run.id));
    add(QStringLiteral("mission"), escaped(info.missionName));
    add(QStringLiteral("controller"), escaped(info.controller));
    add(QStringLiteral("started (UTC)"), timestamp(info.startedAt));
    add(QStringLiteral("ended (UTC)"), timestamp(run.run.endedAt));
    add(QStringLiteral("status"), escaped(QString::fromLatin1(log::runStatusName(run.run.status))));
    add(QStringLiteral("recorded duration"), html::quantity(run.duration, 1.0, 2, QStringLiteral("s")));
    QStringList names;
    for (const DroneSeries &d : run.drones)
        names << QStringLiteral("%1 (%2)").arg(d.info.name, d.info.uri.isEmpty() ? QStringLiteral("no URI") : d.info.uri);
    add(QStringLiteral("drones"), QStringLiteral("%1: %2").arg(run.drones.size()).arg(escaped(names.join(QStringLiteral(", ")))));
    add(QStringLiteral("rows"), QStringLiteral("%1 samples, %2 timing, %3 events, %4 radio packets, %5 telemetry")
                                    .arg(run.sampleCount())
                                    .arg(run.timing.size())
                                    .arg(run.events.size())
                                    .arg(run.radioPackets.size())
                                    .arg(run.telemetry.size()));
    add(QStringLiteral("speed reference"), escaped(speedReferenceVariant(run.parameters.speedReference)));
    add(QStringLiteral("collision radius R_r"),
        run.parameters.collisionRadius ? html::quantity(run.parameters.collisionRadius->value, 1.0, 3, QStringLiteral("m"))
                                             + escaped(QStringLiteral(" (%1)").arg(run.parameters.collisionRadius->path))
                                       : QStringLiteral("not in parameters_json"));
    add(QStringLiteral("nominal period"),
        html::quantity(run.nominalPeriod(), 1000.0, 2, QStringLiteral("ms"))
            + escaped(run.parameters.nominalPeriod ? QStringLiteral(" (%1)").arg(run.parameters.nominalPeriod->path)
                                                   : QStringLiteral(" (default; not in parameters_json)")));
    if (!run.parameters.parseError.isEmpty())
        add(QStringLiteral("parameters_json"), escaped(run.parameters.parseError));
    add(QStringLiteral("software"), escaped(info.softwareVersion));
    return t.toHtml();
}

QString runMetricsTable(const RunData &run)
{
    const log::RunMetrics &m = *run.metrics;
    html::Table t({QStringLiteral("metric"), QStringLiteral("value"), QStringLiteral("limit"), QStringLiteral("check")});
    t.addRow({QStringLiteral("formation episodes"), QString::number(m.episodes.size()), QString(), QString()});
    QString distance = html::quantity(m.minInterDroneDistance, 1.0, 3, QStringLiteral("m"));
    if (m.minInterDroneDistance && m.closestPairA >= 0) {
        distance += escaped(QStringLiteral(" (%1 and %2 at t = %3 s)")
                                .arg(droneName(run, m.closestPairA), droneName(run, m.closestPairB))
                                .arg(m.closestPairTime, 0, 'f', 2));
    }
    const QString distanceLimit = run.parameters.collisionRadius
        ? QStringLiteral("≥ %1 m (0.9 R<sub>r</sub>)").arg(kMinDistanceFactor * run.parameters.collisionRadius->value, 0, 'f', 3)
        : QStringLiteral("R<sub>r</sub> not in parameters_json");
    t.addRow({QStringLiteral("minimum inter-drone distance (airborne)"), distance, distanceLimit, html::passMark(minDistancePass(run))});
    t.addRow({QStringLiteral("safety events"), QString::number(m.safetyEvents), QString(), QString()});
    t.addRow({QStringLiteral("every drone landed"), m.allLanded ? QStringLiteral("yes") : QStringLiteral("<b>no</b>"), QString(),
              html::passMark(m.allLanded)});
    t.addRow({QStringLiteral("solver status not ok"), QStringLiteral("%1 of %2 ticks").arg(m.timing.solverNotOk).arg(m.timing.ticks),
              QString(), QString()});
    return t.toHtml();
}

QString episodeTable(const log::RunMetrics &m)
{
    html::Table t({QStringLiteral("episode"), QStringLiteral("from – to [s]"), QStringLiteral("T<sub>f</sub> [s]"),
                   QStringLiteral("≤ 6 s"), QStringLiteral("mean dev. [cm]"), QStringLiteral("&lt; 2 cm"),
                   QStringLiteral("max dev. [cm]"), QStringLiteral("in formation [%]")});
    int n = 0;
    for (const log::FormationEpisode &e : m.episodes) {
        t.addRow({QString::number(++n), QStringLiteral("%1 – %2").arg(e.start, 0, 'f', 2).arg(e.end, 0, 'f', 2),
                  e.timeToFormation ? html::number(*e.timeToFormation, 2) : QStringLiteral("never"),
                  html::passMark(timeToFormationPass(e.timeToFormation)), html::number(e.meanDeviation * 100.0, 2),
                  html::passMark(meanDeviationPass(e.meanDeviation)), html::number(e.maxDeviation * 100.0, 2),
                  html::number(e.timeInFormationPercent, 1)});
    }
    return t.toHtml();
}

QString droneTable(const log::RunMetrics &m)
{
    html::Table t({QStringLiteral("episode"), QStringLiteral("drone"), QStringLiteral("T<sub>f</sub> [s]"),
                   QStringLiteral("≤ 6 s"), QStringLiteral("mean dev. [cm]"), QStringLiteral("&lt; 2 cm"),
                   QStringLiteral("max dev. [cm]"), QStringLiteral("in formation [%]")});
    int n = 0;
    for (const log::FormationEpisode &e : m.episodes) {
        ++n;
        for (const log::DroneFormationMetrics &d : e.drones) {
            t.addRow({QString::number(n), escaped(d.name.isEmpty() ? QStringLiteral("drone %1").arg(d.drone) : d.name),
                      d.timeToFormation ? html::number(*d.timeToFormation, 2) : QStringLiteral("never"),
                      html::passMark(timeToFormationPass(d.timeToFormation)), html::number(d.meanDeviation * 100.0, 2),
                      html::passMark(meanDeviationPass(d.meanDeviation)), html::number(d.maxDeviation * 100.0, 2),
                      html::number(d.timeInFormationPercent, 1)});
        }
    }
    return t.toHtml();
}

} // namespace

ReportSection summarySection(const RunData &run)
{
    ReportSection s{QStringLiteral("summary"), QStringLiteral("1. Summary"), {}};
    s.addHtml(statusNote(run));
    s.addHtml(runInfoTable(run));
    s.addHtml(QStringLiteral("<h3>Formation metrics</h3>\n"));
    if (!run.metrics) {
        s.addHtml(html::unavailable(QStringLiteral("the metrics could not be computed (%1)").arg(run.metricsError)));
        return s;
    }
    s.addHtml(html::paragraph(QStringLiteral(
        "Computed from the run store alone (thesis §6.2; docs/metrics.md): T_f is the time from an episode's start "
        "until every drone is within %1 cm of its reference, the mean deviation is averaged over the %2 s after "
        "T_f, the maximum is taken from T_f to the episode's end, the time in formation is the share of ticks "
        "after T_f with every drone within the threshold. Marks compare with the default acceptance limits: "
        "T_f ≤ %3 s, mean deviation < %4 cm, minimum distance ≥ %5 R_r.")
                                  .arg(run.settings.formationThreshold * 100.0, 0, 'g', 3)
                                  .arg(run.settings.deviationWindow, 0, 'g', 3)
                                  .arg(kMaxTimeToFormation, 0, 'g', 3)
                                  .arg(kMaxMeanDeviation * 100.0, 0, 'g', 3)
                                  .arg(kMinDistanceFactor, 0, 'g', 3)));
    s.addHtml(runMetricsTable(run));
    if (run.metrics->episodes.empty()) {
        s.addHtml(html::unavailable(QStringLiteral("no formation episode (no stretch with every flying drone in the "
                                                   "formation state), so no T_f or deviation metrics")));
        return s;
    }
    s.addHtml(QStringLiteral("<h3>Per episode</h3>\n") + episodeTable(*run.metrics));
    s.addHtml(QStringLiteral("<h3>Per drone</h3>\n") + droneTable(*run.metrics));
    return s;
}

} // namespace swarm::report

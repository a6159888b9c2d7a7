// Section 10: flight-state timeline, battery and link (telemetry) and the event log.

#include "report/Figures.h"
#include "report/Html.h"
#include "report/RunSections.h"

#include <cmath>
#include <limits>
#include <map>

namespace swarm::report {

namespace {

constexpr int kMaxEventRows = 200;

QString telemetryTable(const RunData &run)
{
    struct PerDrone
    {
        double firstV = std::numeric_limits<double>::quiet_NaN(), lastV = firstV, minV = firstV;
        double linkSum = 0.0, minLink = std::numeric_limits<double>::infinity();
        int n = 0;
    };
    std::map<int, PerDrone> stats;
    for (const log::TelemetryRecord &r : run.telemetry) {
        PerDrone &d = stats[r.drone];
        if (std::isfinite(r.batteryVoltage)) {
            if (!std::isfinite(d.firstV))
                d.firstV = r.batteryVoltage;
            d.lastV = r.batteryVoltage;
            d.minV = std::isfinite(d.minV) ? std::min(d.minV, r.batteryVoltage) : r.batteryVoltage;
        }
        d.linkSum += r.linkQuality;
        d.minLink = std::min(d.minLink, r.linkQuality);
        ++d.n;
    }
    html::Table t({QStringLiteral("drone"), QStringLiteral("battery first [V]"), QStringLiteral("last [V]"),
                   QStringLiteral("min [V]"), QStringLiteral("link mean [%]"), QStringLiteral("link min [%]")});
    for (const auto &[drone, d] : stats) {
        QString name = QStringLiteral("drone %1").arg(drone);
        for (const DroneSeries &series : run.drones) {
            if (series.info.index == drone)
                name = series.info.name;
        }
        t.addRow({html::escaped(name), html::number(d.firstV, 2), html::number(d.lastV, 2), html::number(d.minV, 2),
                  html::number(d.n > 0 ? d.linkSum / d.n : std::nan(""), 1), html::number(d.minLink, 1)});
    }
    return t.toHtml();
}

QString droneName(const RunData &run, const log::EventRecord &e)
{
    if (!e.drone)
        return QStringLiteral("swarm");
    for (const DroneSeries &d : run.drones) {
        if (d.info.index == *e.drone)
            return d.info.name;
    }
    return QStringLiteral("drone %1").arg(*e.drone);
}

// Every change of supervisor.info the engine saw, with the flags decoded (docs/engine.md, "The
// firmware supervisor").
QString supervisorTable(const RunData &run)
{
    html::Table t({QStringLiteral("t [s]"), QStringLiteral("drone"), QStringLiteral("kind"), QStringLiteral("change")});
    int rows = 0;
    for (const log::EventRecord &e : run.events) {
        if (!e.isSupervisor())
            continue;
        t.addRow({html::number(e.t, 3), html::escaped(droneName(run, e)), html::escaped(e.kind), html::escaped(e.message)},
                 e.isSafety() ? QStringLiteral("#fde2e2") : QString());
        ++rows;
    }
    if (rows == 0)
        return html::paragraph(QStringLiteral("No change of supervisor.info among this run's events: its firmware does not "
                                              "log the field, or the run was recorded before SwarmStation read it."));
    return html::paragraph(QStringLiteral("%1 changes of the drones' supervisor state (supervisor.info).").arg(rows)) + t.toHtml();
}

QString eventTable(const RunData &run, int *shown)
{
    int safety = 0;
    for (const log::EventRecord &e : run.events)
        safety += e.isSafety() ? 1 : 0;
    // Every safety event is listed; the others fill the table up to kMaxEventRows in time order.
    int budget = std::max(kMaxEventRows - safety, 0);
    html::Table t({QStringLiteral("t [s]"), QStringLiteral("drone"), QStringLiteral("kind"), QStringLiteral("message")});
    *shown = 0;
    for (const log::EventRecord &e : run.events) {
        const bool isSafety = e.isSafety();
        if (!isSafety) {
            if (budget == 0)
                continue;
            --budget;
        }
        const QString drone = droneName(run, e);
        const QString kind = isSafety ? QStringLiteral("<b>%1</b>").arg(html::escaped(e.kind)) : html::escaped(e.kind);
        t.addRow({html::number(e.t, 3), html::escaped(drone), kind, html::escaped(e.message)},
                 isSafety ? QStringLiteral("#fde2e2") : QString());
        ++*shown;
    }
    return t.toHtml();
}

} // namespace

ReportSection operationsSection(const RunData &run)
{
    ReportSection s{QStringLiteral("operations"), QStringLiteral("10. Flight states, battery, link and events"), {}};
    // The timeline first: right under the section's page break it always fits with its heading.
    if (auto figure = flightStateFigure(run)) {
        figure->heading = QStringLiteral("Flight-state timeline");
        s.addFigure(*figure);
    } else {
        s.addHtml(QStringLiteral("<h3>Flight-state timeline</h3>\n"));
        s.addHtml(html::unavailable(QStringLiteral("the samples table has no rows for this run")));
    }

    s.addHtml(QStringLiteral("<h3>Battery and link</h3>\n"));
    if (auto figure = telemetryFigure(run)) {
        s.addHtml(telemetryTable(run));
        s.addFigure(*figure);
    } else {
        s.addHtml(html::unavailable(QStringLiteral("the telemetry table has no rows for this run (schema v1 file, or "
                                                   "no drone's log block streamed)")));
    }

    s.addHtml(QStringLiteral("<h3>Event log</h3>\n"));
    if (run.events.empty()) {
        s.addHtml(html::unavailable(QStringLiteral("the events table has no rows for this run")));
        return s;
    }
    int shown = 0;
    const QString table = eventTable(run, &shown);
    int safety = 0;
    for (const log::EventRecord &e : run.events)
        safety += e.isSafety() ? 1 : 0;
    s.addHtml(html::paragraph(QStringLiteral("%1 events, %2 of them safety events (safety rules and watchdogs, emergency "
                                             "stops and stops, supervisor locks, tumbles and crashes, loop stalls; "
                                             "highlighted)%3.")
                                  .arg(run.events.size())
                                  .arg(safety)
                                  .arg(shown < static_cast<int>(run.events.size())
                                           ? QStringLiteral("; %1 shown, every safety event among them; the rest are in "
                                                            "the events table").arg(shown)
                                           : QString())));
    s.addHtml(table);
    s.addHtml(QStringLiteral("<h3>Firmware supervisor</h3>\n"));
    s.addHtml(supervisorTable(run));
    return s;
}

} // namespace swarm::report

// Timing series (§6.10), battery and link, flight-state timeline.

#include "report/Figures.h"
#include "report/Html.h"
#include "report/ReportPlot.h"
#include "style/DroneStyle.h"

#include <cmath>
#include <map>
#include <set>

namespace swarm::report {

std::optional<Figure> timingSeriesFigure(const RunData &run)
{
    if (run.timing.empty())
        return std::nullopt;
    std::vector<double> t, controller, period, latency;
    for (const log::TimingRecord &r : run.timing) {
        t.push_back(r.t);
        controller.push_back(r.controllerS * kMs);
        // The first tick has no previous one; its period is meaningless (often 0).
        period.push_back(r.tick == 0 ? std::nan("") : r.loopPeriodS * kMs);
        latency.push_back(r.latencyS * kMs);
    }
    ReportPlot plot(style::kStacked3);
    const QColor c = ui::droneColor(0);
    QCPAxisRect *a = plot.addRect(QString(), QStringLiteral("controller [ms]"));
    QCPAxisRect *b = plot.addRect(QString(), QStringLiteral("loop period [ms]"));
    QCPAxisRect *l = plot.addRect(QStringLiteral("t [s]"), QStringLiteral("frame age [ms]"));
    plot.addLine(a, QString(), solidPen(c, 1.0), t, controller);
    plot.addLine(b, QString(), solidPen(c, 1.0), t, period);
    plot.addLine(l, QString(), solidPen(c, 1.0), t, latency);
    const QPen nominalPen = dashedPen(style::alertColor(), 1.6);
    plot.horizontalLine(b, run.nominalPeriod() * kMs, nominalPen);
    plot.horizontalLine(a, run.nominalPeriod() * kMs, nominalPen);
    plot.addLegendLine(QStringLiteral("nominal period %1 ms").arg(run.nominalPeriod() * kMs, 0, 'g', 3), nominalPen);
    plot.fitToData(a, true);
    plot.fitToData(b); // around the data: the jitter is a small fraction of the period
    plot.fitToData(l, true);
    // Keep the nominal line in view even when every value is far from it.
    for (QCPAxisRect *rect : {a, b}) {
        QCPAxis *y = rect->axis(QCPAxis::atLeft);
        const double nominal = run.nominalPeriod() * kMs;
        const double margin = 0.05 * std::max(y->range().size(), 0.01);
        y->setRange(std::min(y->range().lower, nominal - margin), std::max(y->range().upper, nominal + margin));
    }
    plot.shareKeyRange();
    return plot.render(QStringLiteral(
        "Per control tick (timing table): the controller step's wall time (controller_s), the measured "
        "period since the previous tick (loop_period_s) and the age of the motion-capture frame when the "
        "setpoints left (latency_s). The red dashed line is the nominal period of %1 ms: a controller step "
        "above it cannot keep the loop's rate.").arg(run.nominalPeriod() * kMs, 0, 'g', 3));
}

std::optional<Figure> telemetryFigure(const RunData &run)
{
    if (run.telemetry.empty())
        return std::nullopt;
    std::map<int, std::vector<const log::TelemetryRecord *>> byDrone;
    for (const log::TelemetryRecord &r : run.telemetry)
        byDrone[r.drone].push_back(&r);
    ReportPlot plot(style::kStacked2);
    QCPAxisRect *battery = plot.addRect(QString(), QStringLiteral("battery [V]"));
    QCPAxisRect *link = plot.addRect(QStringLiteral("t [s]"), QStringLiteral("link quality [%]"));
    for (const auto &[drone, records] : byDrone) {
        QString name = QStringLiteral("drone %1").arg(drone);
        int colour = drone;
        for (std::size_t i = 0; i < run.drones.size(); ++i) {
            if (run.drones[i].info.index == drone) {
                name = run.drones[i].info.name;
                colour = static_cast<int>(i);
            }
        }
        const QColor c = ui::droneColor(colour);
        std::vector<double> bt, bv, lt, lv;
        for (const log::TelemetryRecord *r : records) {
            if (std::isfinite(r->batteryVoltage)) { // NULL until the log block streams
                bt.push_back(r->t);
                bv.push_back(r->batteryVoltage);
            }
            lt.push_back(r->t);
            lv.push_back(r->linkQuality);
        }
        plot.addLine(battery, name, solidPen(c), bt, bv);
        plot.addLine(link, QString(), solidPen(c), lt, lv);
    }
    plot.fitToData(battery);
    plot.fitToData(link);
    QCPAxis *linkAxis = link->axis(QCPAxis::atLeft);
    linkAxis->setRange(std::min(linkAxis->range().lower, 90.0), 102.0);
    for (QCPAxisRect *rect : {battery, link}) // the run's time span, like the other time plots
        rect->axis(QCPAxis::atBottom)->setRange(0.0, std::max(run.duration, 1e-3));
    return plot.render(QStringLiteral(
        "Top: battery voltage pm.vbat of each drone as its log block reports it (telemetry.battery_v; gaps "
        "until the block streams). Bottom: link quality, the acknowledged share of the recent packets to "
        "the drone (telemetry.link_quality_pct)."));
}

std::optional<Figure> flightStateFigure(const RunData &run)
{
    std::vector<const DroneSeries *> drones;
    for (const DroneSeries &d : run.drones) {
        if (!d.samples.empty())
            drones.push_back(&d);
    }
    if (drones.empty())
        return std::nullopt;
    const int rows = static_cast<int>(drones.size());
    ReportPlot plot(QSize(style::kFigureWidth, std::min(150 + 34 * rows, 700)));
    QCPAxisRect *rect = plot.addRect(QStringLiteral("t [s]"), QString());
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    std::set<int> present;
    std::map<int, int> rowOf;
    for (int row = 0; row < rows; ++row) {
        const DroneSeries &d = *drones[static_cast<std::size_t>(row)];
        ticker->addTick(row, d.info.name);
        rowOf[d.info.index] = row;
        const std::vector<log::SampleRecord> &s = d.samples;
        std::size_t begin = 0;
        for (std::size_t i = 1; i <= s.size(); ++i) {
            if (i < s.size() && s[i].flightState == s[begin].flightState)
                continue;
            const double end = i < s.size() ? s[i].t : s.back().t;
            plot.shadeRect(rect, s[begin].t, row - 0.35, std::max(end, s[begin].t + 1e-3), row + 0.35,
                           ui::flightStateColor(s[begin].flightState));
            present.insert(static_cast<int>(s[begin].flightState));
            begin = i;
        }
    }
    for (int state : present) {
        const auto fs = static_cast<log::FlightState>(state);
        plot.addLegendSwatch(QString::fromLatin1(log::flightStateName(fs)).replace(QLatin1Char('_'), QLatin1Char(' ')),
                             ui::flightStateColor(fs));
    }
    // Safety events: a marker on the drone's row, or a line across all rows for the swarm.
    std::vector<double> ex, ey;
    bool swarmWide = false;
    for (const log::EventRecord &e : run.events) {
        if (!e.isSafety())
            continue;
        if (e.drone && rowOf.count(*e.drone)) {
            ex.push_back(e.t);
            ey.push_back(rowOf[*e.drone]);
        } else {
            plot.verticalLine(rect, e.t, dashedPen(style::alertColor(), 1.4));
            swarmWide = true;
        }
    }
    if (!ex.empty())
        plot.addMarkers(rect, QStringLiteral("safety event"), style::alertColor(), QCPScatterStyle::ssTriangleInverted, ex, ey);
    else if (swarmWide)
        plot.addLegendLine(QStringLiteral("safety event"), dashedPen(style::alertColor(), 1.4));

    QCPAxis *y = rect->axis(QCPAxis::atLeft);
    y->setTicker(ticker);
    y->setSubTicks(false);
    y->grid()->setVisible(false);
    y->setRange(-0.6, rows - 0.4);
    y->setRangeReversed(true);
    rect->axis(QCPAxis::atRight)->setTicks(false);
    rect->axis(QCPAxis::atBottom)->setRange(0.0, std::max(run.duration, 1e-3));
    return plot.render(QStringLiteral(
        "Flight state of each drone (samples.flight_state) against time since the run start%1.")
                           .arg(ex.empty() && !swarmWide ? QString()
                                                         : QStringLiteral("; red marks: safety events (safety rules, "
                                                                          "stops, supervisor locks, loop stalls), on the "
                                                                          "drone's row or, for the whole swarm, as a "
                                                                          "dashed line")));
}

} // namespace swarm::report

// Section 9: control-loop timing (§6.10).

#include "report/Figures.h"
#include "report/Html.h"
#include "report/RunSections.h"
#include "report/Statistics.h"
#include "style/DroneStyle.h"

#include <cmath>

namespace swarm::report {

namespace {

log::TimingStatistics toTiming(const SampleStatistics &s) { return {s.mean, s.median, s.p99, s.max}; }

} // namespace

std::optional<TimingSummary> timingSummary(const RunData &run)
{
    if (run.timing.empty())
        return std::nullopt;
    if (run.metrics && run.metrics->timing.ticks > 0) {
        const log::ControlTimingMetrics &m = run.metrics->timing;
        return TimingSummary{m.ticks, m.controller, m.loopPeriod, m.jitter, m.latency, m.solverNotOk};
    }
    std::vector<double> controller, period, jitter, latency;
    qint64 notOk = 0;
    for (const log::TimingRecord &r : run.timing) {
        controller.push_back(r.controllerS);
        latency.push_back(r.latencyS);
        if (r.tick > 0) {
            period.push_back(r.loopPeriodS);
            jitter.push_back(std::abs(r.loopPeriodS - run.nominalPeriod()));
        }
        notOk += r.status == QStringLiteral("ok") ? 0 : 1;
    }
    return TimingSummary{static_cast<qint64>(run.timing.size()), toTiming(summarize(controller)),
                         toTiming(summarize(period)), toTiming(summarize(jitter)), toTiming(summarize(latency)), notOk};
}

ReportSection timingSection(const RunData &run)
{
    ReportSection s{QStringLiteral("timing"), QStringLiteral("9. Control-loop timing (§6.10)"), {}};
    const std::optional<TimingSummary> summary = timingSummary(run);
    if (!summary) {
        s.addHtml(html::unavailable(QStringLiteral("the timing table has no rows for this run (no control tick was "
                                                   "logged)")));
        return s;
    }
    html::Table table({QStringLiteral("per tick"), QStringLiteral("mean [ms]"), QStringLiteral("median [ms]"),
                       QStringLiteral("p99 [ms]"), QStringLiteral("max [ms]")});
    auto row = [&table](const QString &name, const log::TimingStatistics &t) {
        table.addRow({name, html::number(t.mean * kMs, 3), html::number(t.median * kMs, 3), html::number(t.p99 * kMs, 3),
                      html::number(t.max * kMs, 3)});
    };
    row(QStringLiteral("controller step"), summary->controller);
    row(QStringLiteral("loop period"), summary->loopPeriod);
    row(QStringLiteral("jitter |period − nominal|"), summary->jitter);
    row(QStringLiteral("mocap frame age"), summary->latency);
    s.addHtml(table.toHtml());
    s.addHtml(html::paragraph(QStringLiteral("%1 ticks, nominal period %2 ms; %3 ticks with a solver status other than "
                                             "\"ok\". Statistics from %4.")
                                  .arg(summary->ticks)
                                  .arg(run.nominalPeriod() * kMs, 0, 'g', 3)
                                  .arg(summary->solverNotOk)
                                  .arg(run.metrics && run.metrics->timing.ticks > 0
                                           ? QStringLiteral("the formation metrics (computeRunMetrics)")
                                           : QStringLiteral("the timing table (the metrics were not available)"))));

    if (run.parameters.realTime && !run.parameters.realTime->value) {
        s.addHtml(html::paragraph(QStringLiteral(
            "This run was simulated faster than real time (parameters_json %1 = false): loop periods and frame "
            "ages are on the simulation's virtual clock, so they show the schedule, not the machine; the "
            "controller step is measured on the wall clock.").arg(run.parameters.realTime->path)));
    }

    HistogramSpec controller;
    controller.xLabel = QStringLiteral("controller step time [ms]");
    HistogramSpec period;
    period.xLabel = QStringLiteral("loop period [ms]");
    period.nominal = run.nominalPeriod() * kMs;
    period.nominalName = QStringLiteral("nominal %1 ms").arg(run.nominalPeriod() * kMs, 0, 'g', 3);
    std::vector<double> c, p;
    for (const log::TimingRecord &r : run.timing) {
        c.push_back(r.controllerS * kMs);
        if (r.tick > 0)
            p.push_back(r.loopPeriodS * kMs);
    }
    controller.series.push_back({QStringLiteral("controller step"), ui::droneColor(0), c});
    period.series.push_back({QStringLiteral("loop period"), ui::droneColor(0), p});
    if (auto f = histogramFigure(controller, QStringLiteral(
            "Wall time of the controller step of every tick (timing.controller_s): state estimate to setpoints, "
            "the centralized MPC update included. Values beyond the right edge (99.9th percentile) are in the last bin.")))
        s.addFigure(*f);
    if (auto f = histogramFigure(period, QStringLiteral(
            "Measured period between consecutive ticks (timing.loop_period_s; the first tick has none) against "
            "the nominal period (red dashed). Spread around it is the loop's jitter; values beyond the right edge "
            "(99.9th percentile) are in the last bin.")))
        s.addFigure(*f);
    if (auto f = timingSeriesFigure(run))
        s.addFigure(*f);
    return s;
}

} // namespace swarm::report

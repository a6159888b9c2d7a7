// The comparison report: runs side by side, overlaid deviation, speed reference, timing.

#include "report/Figures.h"
#include "report/Html.h"
#include "report/RunSections.h"
#include "style/DroneStyle.h"

#include <algorithm>
#include <functional>
#include <set>

namespace swarm::report {

namespace {

using html::escaped;

/// Worst episode values: the largest T_f (none if any episode never formed), largest mean and
/// maximum deviation, smallest time in formation.
struct WorstEpisode
{
    bool any = false;
    std::optional<double> timeToFormation;
    bool neverFormed = false;
    double meanDeviation = 0.0, maxDeviation = 0.0, timeInFormation = 100.0;
};

WorstEpisode worst(const RunData &run)
{
    WorstEpisode w;
    if (!run.metrics)
        return w;
    for (const log::FormationEpisode &e : run.metrics->episodes) {
        w.any = true;
        if (!e.timeToFormation)
            w.neverFormed = true;
        else
            w.timeToFormation = std::max(w.timeToFormation.value_or(0.0), *e.timeToFormation);
        w.meanDeviation = std::max(w.meanDeviation, e.meanDeviation);
        w.maxDeviation = std::max(w.maxDeviation, e.maxDeviation);
        w.timeInFormation = std::min(w.timeInFormation, e.timeInFormationPercent);
    }
    return w;
}

QString legendName(const RunData &run)
{
    return QStringLiteral("run %1: %2").arg(run.run.id).arg(run.run.info.missionName.isEmpty() ? QStringLiteral("?")
                                                                                              : run.run.info.missionName);
}

ReportSection runsSection(const std::vector<RunData> &runs)
{
    ReportSection s{QStringLiteral("runs"), QStringLiteral("1. Runs compared"), {}};
    QStringList header{QStringLiteral("")};
    for (const RunData &r : runs)
        header << QStringLiteral("run %1").arg(r.run.id);
    html::Table table(header);
    auto row = [&](const QString &name, const std::function<QString(const RunData &)> &cell) {
        QStringList cells{name};
        for (const RunData &r : runs)
            cells << cell(r);
        table.addRow(cells);
    };
    row(QStringLiteral("mission"), [](const RunData &r) { return escaped(r.run.info.missionName); });
    row(QStringLiteral("controller"), [](const RunData &r) { return escaped(r.run.info.controller); });
    row(QStringLiteral("started (UTC)"), [](const RunData &r) {
        return r.run.info.startedAt.isValid() ? r.run.info.startedAt.toUTC().toString(Qt::ISODate) : QStringLiteral("–");
    });
    row(QStringLiteral("status"), [](const RunData &r) {
        const QString name = QString::fromLatin1(log::runStatusName(r.run.status));
        return r.run.status == log::RunStatus::Finished ? name : QStringLiteral("<b>%1</b>").arg(name);
    });
    row(QStringLiteral("recorded duration"), [](const RunData &r) { return html::quantity(r.duration, 1.0, 1, QStringLiteral("s")); });
    row(QStringLiteral("drones"), [](const RunData &r) { return QString::number(r.drones.size()); });
    row(QStringLiteral("speed reference"), [](const RunData &r) { return escaped(speedReferenceVariant(r.parameters.speedReference)); });
    row(QStringLiteral("R<sub>r</sub>"), [](const RunData &r) {
        return r.parameters.collisionRadius ? html::quantity(r.parameters.collisionRadius->value, 1.0, 3, QStringLiteral("m"))
                                            : QStringLiteral("–");
    });
    row(QStringLiteral("formation episodes"), [](const RunData &r) {
        return r.metrics ? QString::number(r.metrics->episodes.size()) : QStringLiteral("no metrics");
    });
    row(QStringLiteral("T<sub>f</sub>, worst episode (≤ 6 s)"), [](const RunData &r) {
        const WorstEpisode w = worst(r);
        if (!w.any)
            return QStringLiteral("–");
        if (w.neverFormed)
            return QStringLiteral("never ") + html::passMark(false);
        return html::quantity(w.timeToFormation, 1.0, 2, QStringLiteral("s")) + QLatin1Char(' ')
            + html::passMark(timeToFormationPass(w.timeToFormation));
    });
    row(QStringLiteral("mean deviation, worst episode (&lt; 2 cm)"), [](const RunData &r) {
        const WorstEpisode w = worst(r);
        return w.any ? html::quantity(w.meanDeviation, 100.0, 2, QStringLiteral("cm")) + QLatin1Char(' ')
                           + html::passMark(meanDeviationPass(w.meanDeviation))
                     : QStringLiteral("–");
    });
    row(QStringLiteral("max deviation, worst episode"), [](const RunData &r) {
        const WorstEpisode w = worst(r);
        return w.any ? html::quantity(w.maxDeviation, 100.0, 2, QStringLiteral("cm")) : QStringLiteral("–");
    });
    row(QStringLiteral("time in formation, worst episode"), [](const RunData &r) {
        const WorstEpisode w = worst(r);
        return w.any ? html::quantity(w.timeInFormation, 1.0, 1, QStringLiteral("%")) : QStringLiteral("–");
    });
    row(QStringLiteral("min inter-drone distance (≥ 0.9 R<sub>r</sub>)"), [](const RunData &r) {
        if (!r.metrics)
            return QStringLiteral("–");
        return html::quantity(r.metrics->minInterDroneDistance, 1.0, 3, QStringLiteral("m")) + QLatin1Char(' ')
            + html::passMark(minDistancePass(r));
    });
    row(QStringLiteral("controller step median / p99"), [](const RunData &r) {
        const auto t = timingSummary(r);
        return t ? QStringLiteral("%1 / %2 ms").arg(t->controller.median * kMs, 0, 'f', 3).arg(t->controller.p99 * kMs, 0, 'f', 3)
                 : QStringLiteral("–");
    });
    row(QStringLiteral("loop period p99 / max"), [](const RunData &r) {
        const auto t = timingSummary(r);
        return t ? QStringLiteral("%1 / %2 ms").arg(t->loopPeriod.p99 * kMs, 0, 'f', 3).arg(t->loopPeriod.max * kMs, 0, 'f', 3)
                 : QStringLiteral("–");
    });
    row(QStringLiteral("mocap frame age median / p99"), [](const RunData &r) {
        const auto t = timingSummary(r);
        return t ? QStringLiteral("%1 / %2 ms").arg(t->latency.median * kMs, 0, 'f', 2).arg(t->latency.p99 * kMs, 0, 'f', 2)
                 : QStringLiteral("–");
    });
    row(QStringLiteral("safety events"), [](const RunData &r) {
        return r.metrics ? QString::number(r.metrics->safetyEvents) : QStringLiteral("–");
    });
    row(QStringLiteral("every drone landed"), [](const RunData &r) {
        return r.metrics ? html::passMark(r.metrics->allLanded) : QStringLiteral("–");
    });
    s.addHtml(table.toHtml());
    for (const RunData &r : runs) {
        if (!r.metrics)
            s.addHtml(html::unavailable(QStringLiteral("metrics could not be computed (%1)").arg(r.metricsError),
                                        QStringLiteral("run %1").arg(r.run.id)));
    }
    s.addHtml(html::paragraph(QStringLiteral("Metrics as in the one-run report (thesis §6.2); for runs with several "
                                             "formation episodes the worst episode is shown. Per-episode and per-drone "
                                             "tables are in each run's own report.")));
    return s;
}

/// Time origin of each run in the overlays: the start of its first formation episode when
/// every run has one, else the run start.
bool alignOnFormation(const std::vector<const RunData *> &runs)
{
    return std::all_of(runs.begin(), runs.end(),
                       [](const RunData *r) { return r->metrics && !r->metrics->episodes.empty(); });
}

std::optional<Figure> overlay(const std::vector<const RunData *> &runs, const std::vector<int> &colours,
                              const std::function<QString(const RunData &)> &name, const QString &captionStart)
{
    const bool aligned = alignOnFormation(runs);
    std::vector<DeviationOverlay> series;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const RunData &r = *runs[i];
        Series s = meanDeviation(r);
        const double origin = aligned ? r.metrics->episodes.front().start : 0.0;
        for (double &t : s.t)
            t -= origin;
        series.push_back({name(r), ui::droneColor(colours[i]), std::move(s)});
    }
    const QString xLabel = aligned ? QStringLiteral("t − start of first formation episode [s]") : QStringLiteral("t [s]");
    const QString caption = captionStart
        + (aligned ? QStringLiteral(" Time is measured from each run's first formation episode, so the approach to the "
                                    "formation lines up.")
                   : QStringLiteral(" Time since each run's start (not every run has a formation episode to align on)."))
        + QStringLiteral(" Red dashed: the formation threshold.");
    return deviationOverlayFigure(series, runs.front()->settings.formationThreshold, xLabel, caption);
}

ReportSection deviationCompareSection(const std::vector<RunData> &runs)
{
    ReportSection s{QStringLiteral("deviation"), QStringLiteral("2. Formation deviation"), {}};
    std::vector<const RunData *> all;
    std::vector<int> colours;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        all.push_back(&runs[i]);
        colours.push_back(static_cast<int>(i));
    }
    auto figure = overlay(all, colours, legendName, QStringLiteral(
        "Mean over the airborne drones of the distance ‖p − p<sub>ref</sub>‖ to their references at each tick, "
        "one colour per run."));
    if (figure)
        s.addFigure(*figure);
    else
        s.addHtml(html::unavailable(QStringLiteral("no run has an airborne drone"), QStringLiteral("this comparison")));
    return s;
}

ReportSection speedCompareSection(const std::vector<RunData> &runs)
{
    ReportSection s{QStringLiteral("speed-reference"), QStringLiteral("3. Speed reference (§6.8, §6.9)"), {}};
    std::vector<const RunData *> known;
    std::vector<int> colours;
    std::set<bool> variants;
    QStringList unknown;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        if (runs[i].parameters.speedReference) {
            known.push_back(&runs[i]);
            colours.push_back(static_cast<int>(i));
            variants.insert(runs[i].parameters.speedReference->value);
        } else {
            unknown << QString::number(runs[i].run.id);
        }
    }
    if (variants.size() < 2) {
        QString why = known.empty() ? QStringLiteral("no run's parameters_json names a speed-reference setting")
                                    : QStringLiteral("every run with a known setting flew %1")
                                          .arg(speedReferenceVariant(known.front()->parameters.speedReference));
        if (!unknown.isEmpty() && !known.empty())
            why += QStringLiteral(" (unknown for run %1)").arg(unknown.join(QStringLiteral(", ")));
        s.addHtml(html::unavailable(why, QStringLiteral("this comparison")));
        return s;
    }
    auto figure = overlay(known, colours,
                          [](const RunData &r) {
                              return legendName(r) + QStringLiteral(", ")
                                  + (r.parameters.speedReference->value ? QStringLiteral("with") : QStringLiteral("without"))
                                  + QStringLiteral(" speed ref.");
                          },
                          QStringLiteral("Mean formation deviation of the runs without speed reference (thesis §6.8: "
                                         "position and yaw tracked, velocity driven to zero) against those with it "
                                         "(§6.9: the velocity reference tracked and the position reference moved "
                                         "along it over the horizon); the colours are those of section 2."));
    if (figure)
        s.addFigure(*figure);
    else
        s.addHtml(html::unavailable(QStringLiteral("no run has an airborne drone"), QStringLiteral("this comparison")));
    if (!unknown.isEmpty())
        s.addHtml(html::paragraph(QStringLiteral("Left out (speed reference unknown): run %1.").arg(unknown.join(QStringLiteral(", ")))));
    return s;
}

ReportSection timingCompareSection(const std::vector<RunData> &runs)
{
    ReportSection s{QStringLiteral("timing"), QStringLiteral("4. Control-loop timing (§6.10)"), {}};
    HistogramSpec controller, period, latency;
    controller.xLabel = QStringLiteral("controller step time [ms]");
    period.xLabel = QStringLiteral("loop period [ms]");
    latency.xLabel = QStringLiteral("mocap frame age at setpoint send [ms]");
    controller.percent = period.percent = latency.percent = true;
    QStringList without;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const RunData &r = runs[i];
        if (r.timing.empty()) {
            without << QString::number(r.run.id);
            continue;
        }
        std::vector<double> c, p, l;
        for (const log::TimingRecord &t : r.timing) {
            c.push_back(t.controllerS * kMs);
            l.push_back(t.latencyS * kMs);
            if (t.tick > 0)
                p.push_back(t.loopPeriodS * kMs);
        }
        const QColor colour = ui::droneColor(static_cast<int>(i));
        controller.series.push_back({legendName(r), colour, std::move(c)});
        period.series.push_back({legendName(r), colour, std::move(p)});
        latency.series.push_back({legendName(r), colour, std::move(l)});
    }
    if (controller.series.empty()) {
        s.addHtml(html::unavailable(QStringLiteral("no run has rows in the timing table"), QStringLiteral("this comparison")));
        return s;
    }
    period.nominal = runs.front().nominalPeriod() * kMs;
    period.nominalName = QStringLiteral("nominal %1 ms").arg(*period.nominal, 0, 'g', 3);
    const QString share = QStringLiteral(" Each run's histogram is its share of ticks per bin, so runs of different "
                                         "lengths compare; values beyond the right edge are in the last bin.");
    if (auto f = histogramFigure(controller, QStringLiteral("Controller step time per tick (timing.controller_s), one colour per run.") + share))
        s.addFigure(*f);
    if (auto f = histogramFigure(period, QStringLiteral("Measured loop period (timing.loop_period_s) against the nominal "
                                                        "period of run %1 (red dashed).").arg(runs.front().run.id) + share))
        s.addFigure(*f);
    if (auto f = histogramFigure(latency, QStringLiteral("Mocap frame age when the setpoints left (timing.latency_s).") + share))
        s.addFigure(*f);
    if (!without.isEmpty())
        s.addHtml(html::paragraph(QStringLiteral("No timing rows (left out): run %1.").arg(without.join(QStringLiteral(", ")))));
    return s;
}

} // namespace

std::vector<ReportSection> comparisonSections(const std::vector<RunData> &runs)
{
    Q_ASSERT(runs.size() >= 2);
    return {runsSection(runs), deviationCompareSection(runs), speedCompareSection(runs), timingCompareSection(runs)};
}

} // namespace swarm::report

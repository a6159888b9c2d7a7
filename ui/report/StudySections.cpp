#include "report/StudySections.h"

#include "report/Figures.h"
#include "report/Html.h"
#include "style/DroneStyle.h"

#include <QStringList>

#include <algorithm>
#include <cmath>

namespace swarm::report {

namespace {

using html::escaped;
using log::MeanStd;
using log::StudyCellSummary;
using log::StudyMetrics;
using log::StudyRunMetrics;

constexpr double kStudyCm = 100.0;

/// "mean ± std", scaled; "(k of n)" when only k of the cell's n seeds have the value.
QString meanStd(const MeanStd &v, int seeds, double scale, int decimals)
{
    if (v.count == 0)
        return QStringLiteral("–");
    QString text =
        html::number(v.mean * scale, decimals) + QStringLiteral(" ± ") + html::number(v.std * scale, decimals);
    if (v.count < seeds)
        text += QStringLiteral(" (%1 of %2)").arg(v.count).arg(seeds);
    return text;
}

/// The controllers in the order the study first flew them: one colour each through the report.
QStringList controllersOf(const StudyMetrics &study)
{
    QStringList controllers;
    for (const StudyRunMetrics &run : study.runs) {
        if (!controllers.contains(run.cell.controller))
            controllers << run.cell.controller;
    }
    return controllers;
}

QStringList missionsOf(const StudyMetrics &study)
{
    QStringList missions;
    for (const StudyCellSummary &cell : study.cells) {
        if (!missions.contains(cell.mission))
            missions << cell.mission;
    }
    return missions;
}

ReportSection overviewSection(const StudyMetrics &study)
{
    ReportSection s{QStringLiteral("study"), QStringLiteral("1. Study"), {}};
    const log::StudyInfo &info = study.study;
    html::Table table({QStringLiteral("Item"), QStringLiteral("Value")});
    table.addRow({QStringLiteral("study"), QStringLiteral("%1 (id %2)").arg(escaped(info.name)).arg(info.id)});
    table.addRow({QStringLiteral("status"), escaped(info.status)});
    table.addRow({QStringLiteral("started"), escaped(info.startedAt)});
    table.addRow(
        {QStringLiteral("command"),
         info.command.isEmpty() ? QStringLiteral("–") : QStringLiteral("<code>%1</code>").arg(escaped(info.command))});
    table.addRow({QStringLiteral("runs"),
                  QStringLiteral("%1 in the store, %2 with metrics").arg(info.runCount).arg(study.runs.size())});
    table.addRow({QStringLiteral("cells"), QString::number(study.cells.size())});
    s.addHtml(table.toHtml());
    s.addHtml(html::paragraph(QStringLiteral(
        "A cell is one mission flown by one controller at one drone count, with or without the study's faults; "
        "its seeds are aggregated as mean ± sample standard deviation. The metrics are computed from the run store "
        "alone (docs/study.md, \"Metrics of a cell\"), from the engine's estimated positions.")));
    if (!study.skipped.empty()) {
        html::Table skipped({QStringLiteral("Store"), QStringLiteral("Run left out, and why")});
        for (const Error &e : study.skipped)
            skipped.addRow({escaped(e.where), escaped(e.what)});
        s.addHtml(html::paragraph(QStringLiteral("Runs of the study whose metrics could not be computed:")));
        s.addHtml(skipped.toHtml());
    }
    return s;
}

ReportSection missionSection(const StudyMetrics &study, const QString &mission, int number)
{
    ReportSection s{
        QStringLiteral("mission-%1").arg(number), QStringLiteral("%1. Mission %2").arg(number).arg(mission), {}};
    const QStringList controllers = controllersOf(study);
    std::vector<const StudyCellSummary *> cells;
    bool anyFaults = false;
    for (const StudyCellSummary &cell : study.cells) {
        if (cell.mission != mission)
            continue;
        cells.push_back(&cell);
        anyFaults = anyFaults || cell.faults;
    }
    std::stable_sort(cells.begin(), cells.end(), [&controllers](const StudyCellSummary *a, const StudyCellSummary *b) {
        const auto ca = controllers.indexOf(a->controller), cb = controllers.indexOf(b->controller);
        if (ca != cb)
            return ca < cb;
        if (a->drones != b->drones)
            return a->drones < b->drones;
        return a->faults < b->faults;
    });
    QStringList header{QStringLiteral("Controller"), QStringLiteral("Drones")};
    if (anyFaults)
        header << QStringLiteral("Faults");
    header << QStringLiteral("Seeds") << QStringLiteral("Formed") << QStringLiteral("T<sub>f</sub> [s]")
           << QStringLiteral("Mean dev. [cm]") << QStringLiteral("Max dev. [cm]") << QStringLiteral("In formation [%]")
           << QStringLiteral("Min. distance [m]") << QStringLiteral("Collisions") << QStringLiteral("Control effort")
           << QStringLiteral("Compute / drone, median [ms]") << QStringLiteral("Compute / drone, p99 [ms]")
           << QStringLiteral("Compute / tick, median [ms]") << QStringLiteral("Compute / tick, p99 [ms]")
           << QStringLiteral("Shares / tick") << QStringLiteral("Shares lost [%]");
    html::Table table(header);
    for (const StudyCellSummary *c : cells) {
        const int n = static_cast<int>(c->runIds.size());
        QStringList row{escaped(c->controller), QString::number(c->drones)};
        if (anyFaults)
            row << (c->faults ? QStringLiteral("with") : QStringLiteral("without"));
        row << QString::number(n) << QStringLiteral("%1 of %2").arg(c->formed).arg(n)
            << meanStd(c->timeToFormation, n, 1.0, 2) << meanStd(c->meanDeviation, n, kStudyCm, 2)
            << meanStd(c->maxDeviation, n, kStudyCm, 2) << meanStd(c->timeInFormationPercent, n, 1.0, 1)
            << meanStd(c->minInterDroneDistance, n, 1.0, 3) << meanStd(c->collisions, n, 1.0, 1)
            << meanStd(c->controlEffort, n, 1.0, 3) << meanStd(c->computePerDroneMedian, n, kMs, 4)
            << meanStd(c->computePerDroneP99, n, kMs, 4) << meanStd(c->computePerTickMedian, n, kMs, 3)
            << meanStd(c->computePerTickP99, n, kMs, 3) << meanStd(c->shareMessagesPerTick, n, 1.0, 1)
            << meanStd(c->shareLossPercent, n, 1.0, 2);
        table.addRow(row);
    }
    s.addHtml(table.toHtml());
    s.addHtml(html::paragraph(QStringLiteral(
        "Formed: seeds with a time to formation (T_f of the first formation episode). Deviations and time in "
        "formation: over the formation episodes, weighted by their ticks (docs/metrics.md). Collisions: approaches "
        "of two airborne drones closer than 0.9 R_r. Control effort: Σ over formation ticks and drones of the "
        "squared commanded roll and pitch [rad²] plus the squared thrust change between ticks as a share of full "
        "scale. Compute: the controller's step time of the ticks it ran, per drone divided by the drones in "
        "formation. Shares: the decentralized controller's state messages per tick and the share of them lost "
        "(– where nothing was shared).")));
    // Deviation against time: one run per controller, the first one the study flew without faults.
    std::vector<DeviationOverlay> overlays;
    QStringList picked;
    for (int i = 0; i < controllers.size(); ++i) {
        const StudyRunMetrics *chosen = nullptr;
        for (const StudyRunMetrics &run : study.runs) {
            if (run.cell.mission != mission || run.cell.controller != controllers[i] || run.seriesT.empty())
                continue;
            if (!chosen || (chosen->cell.faults && !run.cell.faults))
                chosen = &run;
        }
        if (!chosen)
            continue;
        // From the run's first tick in formation, so the approaches line up.
        std::vector<double> t = chosen->seriesT;
        const double origin = t.front();
        for (double &v : t)
            v -= origin;
        const QString name = QStringLiteral("%1 (run %2, %3 drones, seed %4%5)")
                                 .arg(controllers[i])
                                 .arg(chosen->runId)
                                 .arg(chosen->cell.drones)
                                 .arg(chosen->cell.seed)
                                 .arg(chosen->cell.faults ? QStringLiteral(", faults") : QString());
        overlays.push_back({name, ui::droneColor(i), Series{std::move(t), chosen->seriesDeviation}});
        picked << escaped(name);
    }
    const double threshold = log::MetricsSettings{}.formationThreshold;
    const std::optional<Figure> deviation = deviationOverlayFigure(
        overlays, threshold, QStringLiteral("t since the first formation tick [s]"),
        QStringLiteral(
            "Mean deviation ‖p − p<sub>ref</sub>‖ of the drones in formation per tick, one run per controller "
            "(the first the study flew of this mission, without faults when it has one): %1.")
            .arg(picked.join(QStringLiteral("; "))));
    if (deviation) {
        Figure f = *deviation;
        f.heading = QStringLiteral("Deviation against time");
        s.addFigure(std::move(f));
    } else {
        s.addHtml(html::unavailable(QStringLiteral("no run of this mission has a tick in formation"),
                                    QStringLiteral("this study")));
    }
    return s;
}

ReportSection scalingSection(const StudyMetrics &study, int number)
{
    ReportSection s{
        QStringLiteral("compute-scaling"), QStringLiteral("%1. Compute time against drone count").arg(number), {}};
    if (std::optional<Figure> figure = computeScalingFigure(study))
        s.addFigure(std::move(*figure));
    else
        s.addHtml(html::unavailable(QStringLiteral("no cell has controller timing"), QStringLiteral("this study")));
    return s;
}

ReportSection distanceSection(const StudyMetrics &study, int number)
{
    ReportSection s{QStringLiteral("min-distance"), QStringLiteral("%1. Inter-drone distance").arg(number), {}};
    const QStringList controllers = controllersOf(study);
    HistogramSpec spec;
    spec.xLabel = QStringLiteral("smallest distance between two airborne drones [m]");
    spec.percent = true;
    std::vector<double> radii;
    for (int i = 0; i < controllers.size(); ++i) {
        HistogramSeries series{controllers[i], ui::droneColor(i), {}};
        for (const StudyRunMetrics &run : study.runs) {
            if (run.cell.controller != controllers[i])
                continue;
            series.values.insert(series.values.end(), run.tickMinDistance.begin(), run.tickMinDistance.end());
            if (std::find(radii.begin(), radii.end(), run.collisionRadius) == radii.end())
                radii.push_back(run.collisionRadius);
        }
        spec.series.push_back(std::move(series));
    }
    QString caption = QStringLiteral(
        "Per tick with two airborne drones, the smallest distance between any two of them, over every run of each "
        "controller (all missions, drone counts and seeds), as the share of that controller's ticks.");
    if (radii.size() == 1) {
        spec.nominal = log::StudyRunMetrics::collisionShare * radii.front();
        spec.nominalName = QStringLiteral("0.9 R_r = %1 m").arg(*spec.nominal, 0, 'g', 3); // a legend is plain text
        caption += QStringLiteral(" Red dashed: 0.9 R<sub>r</sub>, below which two drones count as colliding.");
    } else if (radii.size() > 1) {
        caption += QStringLiteral(
            " The missions have different collision radii R<sub>r</sub>, so no one collision line is drawn.");
    }
    if (std::optional<Figure> figure = histogramFigure(spec, caption))
        s.addFigure(std::move(*figure));
    else
        s.addHtml(html::unavailable(QStringLiteral("no run has two airborne drones"), QStringLiteral("this study")));
    return s;
}

} // namespace

std::vector<ReportSection> studySections(const StudyMetrics &study)
{
    std::vector<ReportSection> sections;
    sections.push_back(overviewSection(study));
    int number = 2;
    for (const QString &mission : missionsOf(study))
        sections.push_back(missionSection(study, mission, number++));
    sections.push_back(scalingSection(study, number++));
    sections.push_back(distanceSection(study, number++));
    return sections;
}

} // namespace swarm::report

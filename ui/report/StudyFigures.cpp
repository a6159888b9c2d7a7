// The study report's compute-scaling figure (docs/reports.md, "Study reports").

#include "report/Figures.h"
#include "report/ReportPlot.h"
#include "report/StudySections.h"
#include "style/DroneStyle.h"

#include <QSharedPointer>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace swarm::report {

namespace {

struct Scaling
{
    std::vector<double> drones, median, p99; ///< per drone count, ascending; ms
};

/// Per drone count, the mean over the runs of their median and p99 compute time per drone. The
/// runs without faults when the controller has any, so faults do not blur the scaling.
Scaling scalingOf(const log::StudyMetrics &study, const QString &controller)
{
    bool clean = false;
    for (const log::StudyRunMetrics &run : study.runs)
        clean = clean || (run.cell.controller == controller && !run.cell.faults && run.computePerDrone.count > 0);
    std::map<int, std::pair<std::vector<double>, std::vector<double>>> byCount;
    for (const log::StudyRunMetrics &run : study.runs) {
        if (run.cell.controller != controller || run.computePerDrone.count == 0 || (clean && run.cell.faults))
            continue;
        byCount[run.cell.drones].first.push_back(run.computePerDrone.median * kMs);
        byCount[run.cell.drones].second.push_back(run.computePerDrone.p99 * kMs);
    }
    const auto mean = [](const std::vector<double> &v) {
        double sum = 0.0;
        for (double x : v)
            sum += x;
        return sum / static_cast<double>(v.size());
    };
    Scaling s;
    for (const auto &[drones, values] : byCount) {
        // A log axis has no place for 0 (a controller too fast for the clock's resolution).
        const double median = mean(values.first), p99 = mean(values.second);
        if (!(median > 0.0) || !(p99 > 0.0))
            continue;
        s.drones.push_back(drones);
        s.median.push_back(median);
        s.p99.push_back(p99);
    }
    return s;
}

} // namespace

std::optional<Figure> computeScalingFigure(const log::StudyMetrics &study)
{
    QStringList controllers;
    for (const log::StudyRunMetrics &run : study.runs) {
        if (!controllers.contains(run.cell.controller))
            controllers << run.cell.controller;
    }
    ReportPlot plot(style::kSquare);
    QCPAxisRect *rect = plot.addRect(QStringLiteral("drones"), QStringLiteral("compute time per drone [ms]"));
    double xMin = std::numeric_limits<double>::infinity(), xMax = 0.0, yMin = xMin, yMax = 0.0;
    int lines = 0;
    for (int i = 0; i < controllers.size(); ++i) {
        const Scaling s = scalingOf(study, controllers[i]);
        if (s.drones.empty())
            continue;
        const QColor colour = ui::droneColor(i);
        QCPGraph *median = plot.addLine(rect, controllers[i], solidPen(colour, 1.6), s.drones, s.median);
        median->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, colour, colour, 6));
        plot.addLine(rect, QString(), dashedPen(colour, 1.2), s.drones, s.p99);
        xMin = std::min(xMin, s.drones.front());
        xMax = std::max(xMax, s.drones.back());
        yMin = std::min(yMin, *std::min_element(s.median.begin(), s.median.end()));
        yMax = std::max(yMax, *std::max_element(s.p99.begin(), s.p99.end()));
        ++lines;
    }
    if (lines == 0)
        return std::nullopt;
    plot.addLegendLine(QStringLiteral("p99 (dashed)"), dashedPen(Qt::darkGray, 1.2));
    for (QCPAxis *axis : {rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft)}) {
        axis->setScaleType(QCPAxis::stLogarithmic);
        axis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    }
    // Half a decade of room around the data on both axes (one drone count still gets a range).
    rect->axis(QCPAxis::atBottom)->setRange(xMin / 1.5, xMax * 1.5);
    rect->axis(QCPAxis::atLeft)->setRange(yMin / 2.0, yMax * 2.0);
    return plot.render(QStringLiteral(
        "Controller compute time per drone against the drone count, log-log, one line per controller: per run the "
        "median (solid, circles) and p99 (dashed) of timing.controller_s divided by the drones in formation at that "
        "tick, over the ticks the controller ran; each point the mean over the runs of that drone count (all "
        "missions and seeds; without faults when the controller has such runs). A slope of 1 on this plot is a "
        "per-drone time that grows linearly with the swarm."));
}

} // namespace swarm::report

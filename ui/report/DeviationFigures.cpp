// Formation deviation figures: per drone with threshold and episodes, and overlays of runs.

#include "report/Figures.h"
#include "report/Html.h"
#include "report/ReportPlot.h"
#include "style/DroneStyle.h"

#include <cmath>

namespace swarm::report {

namespace {

constexpr double kCm = 100.0;

std::vector<double> scaled(const std::vector<double> &values, double factor)
{
    std::vector<double> out;
    out.reserve(values.size());
    for (double v : values)
        out.push_back(v * factor);
    return out;
}

/// Take-off transients can be a metre while the formation holds millimetres: cut the axis at
/// max(4 thresholds, 1.2 x the 99th percentile) when the maximum is far above that.
/// Returns the cut [cm], or none when everything fits.
std::optional<double> valueCut(const std::vector<std::vector<double>> &series, double thresholdCm)
{
    std::vector<double> all;
    for (const std::vector<double> &s : series)
        all.insert(all.end(), s.begin(), s.end());
    const SampleStatistics stats = summarize(all);
    if (stats.count == 0)
        return std::nullopt;
    const double cut = std::max(4.0 * thresholdCm, 1.2 * stats.p99);
    if (stats.max > 1.5 * cut)
        return cut;
    return std::nullopt;
}

} // namespace

std::optional<Figure> deviationFigure(const RunData &run)
{
    ReportPlot plot(style::kWide + QSize(0, 40));
    QCPAxisRect *rect = plot.addRect(QStringLiteral("t [s]"), QStringLiteral("deviation [cm]"));
    std::vector<std::vector<double>> values;
    int colour = 0;
    for (const DroneSeries &d : run.drones) {
        const Series s = droneDeviation(d);
        const QColor c = ui::droneColor(colour++);
        std::vector<double> cm = scaled(s.value, kCm);
        bool airborne = false;
        for (double v : cm)
            airborne = airborne || std::isfinite(v);
        if (!airborne)
            continue;
        plot.addLine(rect, d.info.name, solidPen(c, 1.2), s.t, cm);
        values.push_back(std::move(cm));
    }
    if (values.empty())
        return std::nullopt;

    const double thresholdCm = run.settings.formationThreshold * kCm;
    const QPen thresholdPen = dashedPen(style::alertColor(), 1.6);
    plot.horizontalLine(rect, thresholdCm, thresholdPen);
    plot.addLegendLine(QStringLiteral("threshold %1 cm").arg(thresholdCm, 0, 'g', 3), thresholdPen);
    if (run.metrics && !run.metrics->episodes.empty()) {
        for (const log::FormationEpisode &e : run.metrics->episodes)
            plot.shadeX(rect, e.start, e.end, style::shadeColor());
        plot.addLegendSwatch(QStringLiteral("formation episode"), style::shadeColor());
    }
    plot.fitToData(rect, true);
    const std::optional<double> cut = valueCut(values, thresholdCm);
    if (cut)
        rect->axis(QCPAxis::atLeft)->setRange(0.0, *cut);

    QString caption = QStringLiteral(
        "Distance ‖p − p<sub>ref</sub>‖ of each drone from its reference (samples.x,y,z against ref_x,y,z), "
        "while the drone is airborne; the red dashed line is the formation threshold (%1 cm) the metrics use "
        "for T<sub>f</sub> and the time in formation.").arg(thresholdCm, 0, 'g', 3);
    if (run.metrics && !run.metrics->episodes.empty())
        caption += QStringLiteral(" Green bands: the formation episodes found by the metrics.");
    else
        caption += QStringLiteral(" No formation episode was found, so none is shaded.");
    if (cut)
        caption += QStringLiteral(" The axis is cut at %1 cm (larger transients, e.g. during take-off, leave the top).")
                       .arg(*cut, 0, 'f', 1);
    return plot.render(caption);
}

std::optional<Figure> deviationOverlayFigure(const std::vector<DeviationOverlay> &runs, double threshold,
                                             const QString &xLabel, const QString &caption)
{
    ReportPlot plot(style::kWide + QSize(0, 40));
    QCPAxisRect *rect = plot.addRect(xLabel, QStringLiteral("mean deviation [cm]"));
    std::vector<std::vector<double>> values;
    for (const DeviationOverlay &r : runs) {
        std::vector<double> cm = scaled(r.series.value, kCm);
        bool any = false;
        for (double v : cm)
            any = any || std::isfinite(v);
        if (!any)
            continue;
        plot.addLine(rect, r.name, solidPen(r.color, 1.3), r.series.t, cm);
        values.push_back(std::move(cm));
    }
    if (values.empty())
        return std::nullopt;
    const double thresholdCm = threshold * kCm;
    const QPen thresholdPen = dashedPen(style::alertColor(), 1.6);
    plot.horizontalLine(rect, thresholdCm, thresholdPen);
    plot.addLegendLine(QStringLiteral("threshold %1 cm").arg(thresholdCm, 0, 'g', 3), thresholdPen);
    plot.fitToData(rect, true);
    QString text = caption;
    if (const std::optional<double> cut = valueCut(values, thresholdCm)) {
        rect->axis(QCPAxis::atLeft)->setRange(0.0, *cut);
        text += QStringLiteral(" The axis is cut at %1 cm.").arg(*cut, 0, 'f', 1);
    }
    return plot.render(text);
}

} // namespace swarm::report

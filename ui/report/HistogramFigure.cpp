#include "report/Figures.h"
#include "report/Html.h"
#include "report/ReportPlot.h"

namespace swarm::report {

std::optional<Figure> histogramFigure(const HistogramSpec &spec, const QString &caption)
{
    std::vector<std::vector<double>> all;
    for (const HistogramSeries &s : spec.series) {
        if (!s.values.empty())
            all.push_back(s.values);
    }
    if (all.empty())
        return std::nullopt;
    HistogramRange range = histogramRange(all);
    if (spec.nominal) {
        range.lower = std::min(range.lower, *spec.nominal - 0.05 * (range.upper - range.lower));
        range.upper = std::max(range.upper, *spec.nominal + 0.05 * (range.upper - range.lower));
    }

    ReportPlot plot(spec.size);
    const bool overlay = all.size() > 1;
    const QString countLabel = spec.percent || overlay ? QStringLiteral("share [%]") : QStringLiteral("count");
    QCPAxisRect *rect = plot.addRect(spec.xLabel, countLabel);
    for (const HistogramSeries &s : spec.series) {
        if (s.values.empty())
            continue;
        const Histogram h = makeHistogram(s.values, range.lower, range.upper, spec.bins);
        if (overlay || spec.percent)
            plot.addSteps(rect, s.name, s.color, h, true, all.size() <= 2);
        else
            plot.addBars(rect, s.name, s.color, h);
    }
    if (spec.nominal) {
        const QPen pen = dashedPen(style::alertColor(), 1.6);
        plot.verticalLine(rect, *spec.nominal, pen);
        plot.addLegendLine(spec.nominalName, pen);
    }
    plot.fitToData(rect, true);
    rect->axis(QCPAxis::atBottom)->setRange(range.lower, range.upper);
    return plot.render(caption);
}

std::vector<std::size_t> strideIndices(std::size_t count, std::size_t limit)
{
    std::vector<std::size_t> out;
    if (count == 0)
        return out;
    // Room for the last point: at most limit - 1 strided points plus the last one.
    const std::size_t step = limit > 1 && count > limit ? (count + limit - 3) / (limit - 1) : 1;
    for (std::size_t i = 0; i < count; i += step)
        out.push_back(i);
    if (out.back() != count - 1)
        out.push_back(count - 1);
    return out;
}

} // namespace swarm::report

#pragma once

#include "report/Figure.h"
#include "report/Statistics.h"

#include <qcustomplot.h>

#include <memory>
#include <vector>

namespace swarm::report {

/// A QCustomPlot set up for print and rendered offscreen: white, antialiased, fonts in pixels,
/// one or more axis rects stacked vertically with aligned margins, the legend in its own row
/// below them (never over the data), explicit logical size. The figure builders only add data.
class ReportPlot
{
public:
    explicit ReportPlot(QSize size);
    ~ReportPlot();
    ReportPlot(const ReportPlot &) = delete;
    ReportPlot &operator=(const ReportPlot &) = delete;

    QCustomPlot &plot();

    /// The first call returns the plot's own axis rect; later calls stack a new one below.
    /// Labels carry their unit: "t [s]". An empty x label leaves the axis unlabelled (upper
    /// rects of a stack that share the bottom one's time axis).
    QCPAxisRect *addRect(const QString &xLabel, const QString &yLabel);

    /// Adds a line graph (keys sorted) or a parametric curve; an empty name keeps it out of the
    /// legend. NaN values are gaps.
    QCPGraph *addLine(QCPAxisRect *rect, const QString &name, const QPen &pen, const std::vector<double> &x,
                      const std::vector<double> &y);
    QCPCurve *addCurve(QCPAxisRect *rect, const QString &name, const QPen &pen, const std::vector<double> &x,
                       const std::vector<double> &y);
    /// One histogram as bars, or several overlaid as step outlines; `percent` plots each bin's
    /// share of the series instead of its count (series of different lengths); `fill` shades the
    /// area under the outline (readable for one or two series, mud for more).
    QCPBars *addBars(QCPAxisRect *rect, const QString &name, const QColor &color, const Histogram &histogram);
    QCPGraph *addSteps(QCPAxisRect *rect, const QString &name, const QColor &color, const Histogram &histogram,
                       bool percent, bool fill);
    /// Scatter markers without a line (event markers, start points).
    QCPGraph *addMarkers(QCPAxisRect *rect, const QString &name, const QColor &color, QCPScatterStyle::ScatterShape shape,
                         const std::vector<double> &x, const std::vector<double> &y);

    /// Legend entries that stand for items (shading, reference lines) rather than plottables.
    void addLegendSwatch(const QString &name, const QColor &color);
    void addLegendLine(const QString &name, const QPen &pen);

    /// A band over the full height of `rect` from x = from to x = to, under the grid and data.
    void shadeX(QCPAxisRect *rect, double from, double to, const QColor &color);
    void shadeRect(QCPAxisRect *rect, double x0, double y0, double x1, double y1, const QColor &color);
    void verticalLine(QCPAxisRect *rect, double x, const QPen &pen);
    void horizontalLine(QCPAxisRect *rect, double y, const QPen &pen);

    /// Axis ranges from the data of `rect` (NaN ignored): keys exact, values with 5 % margins;
    /// `includeZero` keeps 0 in the value range (histograms, distances). An empty rect gets 0..1.
    void fitToData(QCPAxisRect *rect, bool includeZero = false);
    /// Extends every key range to their union so stacked rects share one time axis.
    void shareKeyRange();
    /// One metre is as long on x as on y (trajectory views); applied at render time, when the
    /// rect's size is known, by widening whichever range is too short.
    void setEqualAspect(QCPAxisRect *rect);

    Figure render(const QString &captionHtml);

private:
    class Canvas;
    std::unique_ptr<Canvas> m_plot;
    QSize m_size;
    std::vector<QCPAxisRect *> m_rects;
    std::vector<QCPAxisRect *> m_equalAspect;
    QCPMarginGroup *m_margins = nullptr;
};

/// Pens used throughout: solid for measurements, dashed for references.
QPen solidPen(const QColor &color, double width = 1.4);
QPen dashedPen(const QColor &color, double width = 1.4);

} // namespace swarm::report

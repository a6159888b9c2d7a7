#pragma once

#include "report/Deviation.h"
#include "report/Figure.h"
#include "report/ReportStyle.h"
#include "report/RunData.h"

#include <QColor>

#include <optional>
#include <vector>

namespace swarm::report {

/// Seconds to milliseconds: the run store keeps s, the timing figures and tables show ms.
inline constexpr double kMs = 1000.0;

// One builder per figure family. Each returns the rendered figure with its caption, or nothing
// when the run lacks the data (the section then says why).

struct HistogramSeries
{
    QString name;
    QColor color;
    std::vector<double> values; ///< already in the axis unit
};

struct HistogramSpec
{
    QString xLabel;                   ///< with unit
    std::vector<HistogramSeries> series;
    std::optional<double> nominal;    ///< a vertical reference line (nominal period)
    QString nominalName;
    bool percent = false;             ///< share of each series instead of counts
    int bins = 60;
    QSize size = style::kWide;
};
/// Bars for one series, overlaid step outlines for several, on one shared bin range.
std::optional<Figure> histogramFigure(const HistogramSpec &spec, const QString &caption);

/// Yaw [deg] and commanded yaw rate [deg/s] per drone vs time (thesis §6.5).
std::optional<Figure> yawFigure(const RunData &run);
/// Position against reference on one axis (0 = x, 1 = y, 2 = z) per drone vs time (§6.6).
std::optional<Figure> positionFigure(const RunData &run, int axis);
enum class TrajectoryView { Top, Side };
/// Airborne trajectory, actual solid and reference dashed, equal scale (§6.7).
std::optional<Figure> trajectoryFigure(const RunData &run, TrajectoryView view);
/// Per-drone deviation from the reference with the threshold and the formation episodes.
std::optional<Figure> deviationFigure(const RunData &run);

struct DeviationOverlay
{
    QString name;
    QColor color;
    Series series; ///< m; t already shifted to the common origin
};
/// Several runs' mean deviations on one time axis (comparison, speed reference).
std::optional<Figure> deviationOverlayFigure(const std::vector<DeviationOverlay> &runs, double threshold,
                                             const QString &xLabel, const QString &caption);
/// Controller time, loop period and mocap frame age vs time (§6.10).
std::optional<Figure> timingSeriesFigure(const RunData &run);
/// Battery voltage and link quality per drone vs time.
std::optional<Figure> telemetryFigure(const RunData &run);
/// Flight state of every drone vs time, safety events marked.
std::optional<Figure> flightStateFigure(const RunData &run);

/// Every k-th point so a graph keeps at most `limit` points (the last one always kept).
std::vector<std::size_t> strideIndices(std::size_t count, std::size_t limit);

} // namespace swarm::report

#pragma once

#include "engine/EngineSnapshot.h"
#include "plots/PlotSeries.h"

#include <qcustomplot.h>

#include <deque>
#include <vector>

namespace swarm::ui {

/// One series of the live plots in its own axis rect: a graph per drone (plus a dashed
/// reference graph for the position axes) or one swarm-wide graph. It owns the data, which is
/// the sliding window itself (QCPDataContainer, qcustomplot.com: the graph's data container appends in
/// O(1) when keys arrive in order and removeBefore trims in O(log n)).
class SeriesPanel
{
public:
    /// The data area is never squashed below this (docs/gui.md, Live plots): LivePlots scrolls
    /// instead. Four or five value ticks fit, and the longest axis title ("link quality [%]").
    static constexpr int kMinimumDataHeight = 120;

    SeriesPanel(QCustomPlot &plot, PlotSeries series, QCPMarginGroup *margins);

    PlotSeries series() const { return m_series; }
    const SeriesInfo &info() const { return seriesInfo(m_series); }
    QCPAxisRect *rect() const { return m_rect; }

    /// Appends one point per graph for each snapshot, in order (keys = snapshot times, strictly
    /// increasing: the caller guarantees it). Graphs for drones not seen before are created. A
    /// value not known (NaN) ends the line with one gap point; further NaNs add nothing.
    void append(const std::deque<engine::EngineSnapshot> &snapshots);
    /// Drops the points before t from every graph (the sliding window).
    void removeBefore(double t);
    void clear();

    /// Shown panels are in the plot's layout; a hidden one draws nothing, its nominal line neither.
    void setShown(bool shown);
    /// Hides or shows the graphs of one drone; graphs of drones created later follow.
    void setDroneShown(int drone, bool shown);
    /// The panel at the bottom of the stack carries the time axis' title.
    void setBottom(bool bottom);
    void setKeyRange(const QCPRange &range);
    /// Fits the value axis to the visible graphs' data within `keys`, with margins, at least
    /// SeriesInfo::minSpan wide (and from 0 for magnitudes). Costs a pass over the window: the
    /// caller calls it a few times a second, not per frame.
    void rescaleValues(const QCPRange &keys);

    int droneCount() const { return static_cast<int>(m_measured.size()); }
    /// The graph of `drone` (-1: the swarm-wide graph), or its reference; nullptr if none.
    QCPGraph *graph(int drone, bool reference = false) const;
    /// The dashed line at SeriesInfo::nominal, nullptr for a series without one.
    QCPItemStraightLine *nominalLine() const { return m_nominal; }

private:
    void ensureDrones(int count);
    QCPGraph *addGraph(const QString &name, const QPen &pen);
    void addNominal(double value);
    /// m_keys/m_values into `graph`, NaNs thinned as append() says.
    void addPoints(QCPGraph *graph, const QVector<double> &values);

    QCustomPlot &m_plot;
    PlotSeries m_series;
    QCPAxisRect *m_rect;
    QCPGraph *m_swarm = nullptr;
    std::vector<QCPGraph *> m_measured;
    std::vector<QCPGraph *> m_reference;
    QCPItemStraightLine *m_nominal = nullptr;
    QCPItemText *m_nominalLabel = nullptr;
    std::vector<bool> m_shown; ///< per drone, including drones whose graphs do not exist yet
    QVector<double> m_keys, m_values, m_refValues, m_addKeys, m_addValues; ///< reused between appends
};

} // namespace swarm::ui

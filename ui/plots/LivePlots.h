#pragma once

#include "engine/EngineSnapshot.h"
#include "plots/PlotSeries.h"
#include "util/Result.h"

#include <QElapsedTimer>
#include <QStringList>
#include <QTimer>
#include <QWidget>

#include <deque>
#include <memory>
#include <vector>

class QCustomPlot;
class QCPAxisRect;
class QCPGraph;
class QCPItemStraightLine;
class QCPLayoutGrid;
class QCPRange;
class QScrollArea;

namespace swarm::ui {

class PlotControls;
class SeriesPanel;

/// The live plots of the main window (issue 5): position against reference per axis and drone,
/// formation deviation, the commands, battery voltage and link quality, controller time,
/// optimality residual and loop period (against its nominal), stacked on one time axis in one
/// QCustomPlot, with a side panel to choose drones and series, the sliding window, pause (then
/// zoom and pan) and export.
///
/// Readable in a small tab (issue 12): every panel keeps SeriesPanel::kMinimumDataHeight, the
/// plot grows to hold them and scrolls vertically (plotScroll), never sideways; the legend
/// wraps to the width; the side panel scrolls on its own (plotControlsScroll).
///
/// QCustomPlot's real-time practice (qcustomplot.com, "Performance improvement"): append() adds the newest
/// tick to every graph in key order and trims with removeBefore (the graphs' data is the
/// window); one QTimer (advance(), ~30 Hz) slides the time axis, rescales value axes at most
/// twice a second and queues one replot (rpQueuedReplot); no antialiasing on plottables,
/// adaptive sampling on, cached tick labels; nothing is drawn while the widget is hidden.
class LivePlots : public QWidget
{
    Q_OBJECT

public:
    explicit LivePlots(QWidget *parent = nullptr);
    ~LivePlots() override;

    /// Called with the main window's latest snapshot (30 Hz); a tick already seen is ignored,
    /// time running backwards (a new run) clears the plots first.
    void append(const swarm::engine::EngineSnapshot &snapshot);
    void setDroneNames(const QStringList &names);
    void clear();

    void setDroneShown(int drone, bool shown);
    bool isDroneShown(int drone) const;
    void setSeriesShown(PlotSeries series, bool shown);
    bool isSeriesShown(PlotSeries series) const;
    /// Seconds kept and shown (default 30).
    void setWindow(double seconds);
    double window() const { return m_window; }
    /// Paused: the plots freeze and can be zoomed and panned; appended ticks wait (within the
    /// window) and are added on resume.
    void setPaused(bool paused);
    bool isPaused() const { return m_paused; }
    /// Writes the plots as shown to `path`, PNG or PDF by its suffix, at the widget's size.
    Status exportPlot(const QString &path);

    /// One frame, what the timer runs: slide the time axis, rescale (throttled), queue a
    /// replot. Public for the benchmark, which replots right after it.
    void advance();

    QCustomPlot *plot() const { return m_plot; }
    PlotControls *controls() const { return m_controls; }
    /// The panel (axis rect) of a series; in the plot's layout only while the series is shown.
    QCPAxisRect *panelRect(PlotSeries series) const;
    QCPItemStraightLine *nominalLine(PlotSeries series) const;
    /// The graph of a series for `drone` (-1 for the swarm-wide series), or its reference.
    QCPGraph *graph(PlotSeries series, int drone, bool reference = false) const;
    int pendingTicks() const { return static_cast<int>(m_pending.size()); }
    /// Drone names in use: the given ones, then "drone i" for the rest.
    QStringList droneNames() const;

protected:
    void showEvent(QShowEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    SeriesPanel &panel(PlotSeries series) const;
    void ingest(std::deque<engine::EngineSnapshot> &ticks);
    void relayout();
    void rebuildLegend();
    void updateDroneList();
    void syncKeyAxes(const QCPRange &range);
    void exportInteractively();
    /// As many legend columns as fit in `width`.
    void wrapLegend(int width);
    /// The plot at least as tall as its layout's minimum (after a layout: margins are known).
    void fitPlotHeight();
    void fitControlsWidth();

    QCustomPlot *m_plot;
    QScrollArea *m_plotScroll;
    QCPLayoutGrid *m_legendRow = nullptr; ///< row 0 of the plot layout: legend, filler
    PlotControls *m_controls;
    QScrollArea *m_controlsScroll;
    std::vector<std::unique_ptr<SeriesPanel>> m_panels; ///< in PlotSeries order
    std::vector<bool> m_seriesShown;
    std::vector<bool> m_droneShown;
    QStringList m_names;
    int m_droneCount = 0;

    QTimer m_frameTimer;
    QElapsedTimer m_sinceRescale;
    std::deque<engine::EngineSnapshot> m_incoming; ///< the tick being added (reused)
    std::deque<engine::EngineSnapshot> m_pending;  ///< ticks that arrived while paused
    double m_window = 30.0;
    double m_newest = 0.0;
    bool m_haveData = false;
    bool m_paused = false;
    bool m_dirty = false;
    bool m_rescaleNow = true;
    bool m_syncing = false;
};

} // namespace swarm::ui

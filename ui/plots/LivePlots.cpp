#include "plots/LivePlots.h"

#include "plots/LegendLineItem.h"
#include "plots/PlotControls.h"
#include "plots/SeriesPanel.h"
#include "style/DroneStyle.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QMessageBox>
#include <QResizeEvent>
#include <QScrollArea>
#include <QStyle>
#include <qcustomplot.h>

#include <algorithm>

namespace swarm::ui {

namespace {

/// ~30 Hz: the main window's snapshot rate; drawing faster would repeat frames.
constexpr int kFrameMilliseconds = 33;
/// Value axes follow the data this often at most (qcustomplot.com, "Performance improvement": never rescale many
/// graphs every frame).
constexpr int kRescaleMilliseconds = 500;

} // namespace

LivePlots::LivePlots(QWidget *parent)
    : QWidget(parent), m_plot(new QCustomPlot(this)), m_plotScroll(new QScrollArea(this)),
      m_controls(new PlotControls(this)), m_controlsScroll(new QScrollArea(this)), m_seriesShown(kPlotSeriesCount, false)
{
    setObjectName(QStringLiteral("livePlots"));
    m_plot->setObjectName(QStringLiteral("livePlot"));
    m_plotScroll->setObjectName(QStringLiteral("plotScroll"));
    m_controlsScroll->setObjectName(QStringLiteral("plotControlsScroll"));
    // The plot takes the viewport's width (Ignored: its layout's minimum width, the legend's,
    // never widens it) and at least its minimum height (fitPlotHeight): panels scroll, never
    // squash, and there is no sideways scrolling.
    m_plot->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_plot->installEventFilter(this);
    for (QScrollArea *scroll : {m_plotScroll, m_controlsScroll}) {
        scroll->setWidgetResizable(true);
        scroll->setFrameShape(QFrame::NoFrame);
        scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    }
    m_plotScroll->setWidget(m_plot);
    m_controlsScroll->setWidget(m_controls);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(m_controlsScroll);
    layout->addWidget(m_plotScroll, 1);
    fitControlsWidth();

    // Cheap drawing (qcustomplot.com, "Performance improvement"): no antialiasing on plottables, fast
    // polylines, cached tick labels, none while dragging.
    m_plot->setNotAntialiasedElements(QCP::aePlottables);
    m_plot->setPlottingHints(QCP::phFastPolylines | QCP::phCacheLabels);
    m_plot->setNoAntialiasingOnDrag(true);
    m_plot->setAutoAddPlottableToLegend(false);

    // One rect per series, created once; relayout() puts the shown ones in the layout. The
    // plot's initial rect goes only after them: a QCPItemPosition made while the plot has no
    // axis rect complains (the loop period's nominal line is one).
    QCPLayoutGrid *grid = m_plot->plotLayout();
    QCPAxisRect *initial = m_plot->axisRect();
    auto *margins = new QCPMarginGroup(m_plot);
    for (PlotSeries s : kAllPlotSeries) {
        m_panels.push_back(std::make_unique<SeriesPanel>(*m_plot, s, margins));
        m_seriesShown[static_cast<std::size_t>(s)] = seriesInfo(s).shownByDefault;
        connect(m_panels.back()->rect()->axis(QCPAxis::atBottom), qOverload<const QCPRange &>(&QCPAxis::rangeChanged), this,
                &LivePlots::syncKeyAxes);
    }
    m_plot->legend->setVisible(true);
    initial->insetLayout()->take(m_plot->legend);
    grid->take(initial);
    grid->simplify();
    delete initial;

    QCPLegend *legend = m_plot->legend;
    legend->setFont(labelFont());
    legend->setBorderPen(Qt::NoPen);
    legend->setBrush(Qt::NoBrush);
    legend->setIconSize(24, 14);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    legend->setWrap(16);
    legend->setColumnSpacing(16);
    legend->setMargins(QMargins(8, 4, 8, 0));
    // The legend keeps its natural width at the left of its row (a grid cell would spread its
    // entries over the whole width); an empty element takes the rest. The row joins the plot
    // before it adopts them, so they learn their parent plot.
    m_legendRow = new QCPLayoutGrid;
    grid->addElement(0, 0, m_legendRow);
    m_legendRow->addElement(0, 0, legend);
    m_legendRow->addElement(0, 1, new QCPLayoutElement(m_plot));
    m_legendRow->setColumnStretchFactors({0.001, 1.0});
    relayout();
    rebuildLegend();
    // Queued: a layout happens inside a replot, where the widget must not be resized.
    connect(m_plot, &QCustomPlot::afterLayout, this, &LivePlots::fitPlotHeight, Qt::QueuedConnection);

    connect(m_controls, &PlotControls::droneToggled, this, &LivePlots::setDroneShown);
    connect(m_controls, &PlotControls::seriesToggled, this, &LivePlots::setSeriesShown);
    connect(m_controls, &PlotControls::windowChanged, this, [this](int seconds) { setWindow(seconds); });
    connect(m_controls, &PlotControls::pauseToggled, this, &LivePlots::setPaused);
    connect(m_controls, &PlotControls::exportRequested, this, &LivePlots::exportInteractively);

    m_frameTimer.setInterval(kFrameMilliseconds);
    connect(&m_frameTimer, &QTimer::timeout, this, &LivePlots::advance);
    m_frameTimer.start();
    m_sinceRescale.start();
}

LivePlots::~LivePlots() = default;

SeriesPanel &LivePlots::panel(PlotSeries series) const { return *m_panels[static_cast<std::size_t>(series)]; }

void LivePlots::append(const engine::EngineSnapshot &snapshot)
{
    const double t = snapshot.timing.t;
    const double last = m_pending.empty() ? m_newest : m_pending.back().timing.t;
    if (m_haveData && t <= last) {
        if (t == last)
            return; // the same tick again: the engine has not moved on
        clear();    // time ran backwards: a new run
    }
    if (static_cast<int>(snapshot.drones.size()) > m_droneCount) {
        m_droneCount = static_cast<int>(snapshot.drones.size());
        updateDroneList();
    }
    if (m_paused) {
        m_pending.push_back(snapshot);
        // Only what the window will show on resume is worth keeping.
        while (!m_pending.empty() && m_pending.front().timing.t < t - m_window)
            m_pending.pop_front();
        m_haveData = true;
        return;
    }
    m_incoming.push_back(snapshot);
    ingest(m_incoming);
}

void LivePlots::ingest(std::deque<engine::EngineSnapshot> &ticks)
{
    if (ticks.empty())
        return;
    for (const auto &p : m_panels)
        p->append(ticks);
    m_newest = ticks.back().timing.t;
    m_rescaleNow = m_rescaleNow || !m_haveData; // the first data: fit at once, not in 0.5 s
    m_haveData = true;
    ticks.clear();
    for (const auto &p : m_panels)
        p->removeBefore(m_newest - m_window);
    m_dirty = true;
}

void LivePlots::advance()
{
    if (m_paused || !m_dirty || !isVisible())
        return;
    const QCPRange keys(m_newest - m_window, m_newest);
    m_syncing = true;
    for (const auto &p : m_panels)
        p->setKeyRange(keys);
    m_syncing = false;
    if (m_haveData && (m_rescaleNow || m_sinceRescale.elapsed() >= kRescaleMilliseconds)) {
        for (PlotSeries s : kAllPlotSeries) {
            if (isSeriesShown(s))
                panel(s).rescaleValues(keys);
        }
        m_sinceRescale.restart();
        m_rescaleNow = false;
    }
    m_plot->replot(QCustomPlot::rpQueuedReplot);
    m_dirty = false;
}

void LivePlots::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    m_rescaleNow = true;
    advance();
}

bool LivePlots::eventFilter(QObject *watched, QEvent *event)
{
    // Before QCustomPlot's own resize handling, which lays the plot out at once.
    if (watched == m_plot && event->type() == QEvent::Resize)
        wrapLegend(static_cast<QResizeEvent *>(event)->size().width());
    return QWidget::eventFilter(watched, event);
}

void LivePlots::wrapLegend(int width)
{
    QCPLegend *legend = m_plot->legend;
    // itemCount() counts the grid's cells, and a wrapped last row has empty ones.
    std::vector<int> entries;
    for (int i = 0; i < legend->itemCount(); ++i) {
        if (const QCPAbstractLegendItem *item = legend->item(i))
            entries.push_back(item->minimumOuterSizeHint().width());
    }
    const int count = static_cast<int>(entries.size());
    if (count == 0)
        return;
    const QMargins margins = legend->margins();
    const int available = width - margins.left() - margins.right();
    // The most columns whose widest entries, with the spacing, fit (foColumnsFirst: entry i
    // goes to column i % columns).
    int columns = count;
    for (; columns > 1; --columns) {
        std::vector<int> widths(static_cast<std::size_t>(columns), 0);
        for (int i = 0; i < count; ++i) {
            int &w = widths[static_cast<std::size_t>(i % columns)];
            w = std::max(w, entries[static_cast<std::size_t>(i)]);
        }
        int needed = legend->columnSpacing() * (columns - 1);
        for (int w : widths)
            needed += w;
        if (needed <= available)
            break;
    }
    if (columns == legend->wrap() && legend->columnCount() <= columns)
        return;
    legend->setWrap(columns);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true); // re-flows the entries
}

void LivePlots::fitPlotHeight()
{
    const int needed = m_plot->plotLayout()->minimumOuterSizeHint().height();
    if (needed != m_plot->minimumHeight())
        m_plot->setMinimumHeight(needed);
}

void LivePlots::fitControlsWidth()
{
    // Room for the controls and a vertical scroll bar, so the bar never covers them.
    const int bar = m_controlsScroll->style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, m_controlsScroll);
    m_controlsScroll->setFixedWidth(m_controls->sizeHint().width() + bar);
}

void LivePlots::setDroneNames(const QStringList &names)
{
    m_names = names;
    m_droneCount = std::max(m_droneCount, static_cast<int>(names.size()));
    updateDroneList();
}

QStringList LivePlots::droneNames() const
{
    QStringList out;
    for (int i = 0; i < m_droneCount; ++i)
        out << (i < m_names.size() ? m_names[i] : fallbackDroneName(i));
    return out;
}

void LivePlots::updateDroneList()
{
    if (m_droneShown.size() < static_cast<std::size_t>(m_droneCount))
        m_droneShown.resize(static_cast<std::size_t>(m_droneCount), true);
    m_controls->setDrones(droneNames());
    for (int i = 0; i < m_droneCount; ++i)
        m_controls->setDroneChecked(i, isDroneShown(i));
    fitControlsWidth();
    rebuildLegend();
}

void LivePlots::clear()
{
    for (const auto &p : m_panels)
        p->clear();
    m_pending.clear();
    m_incoming.clear();
    m_newest = 0.0;
    m_haveData = false;
    m_rescaleNow = true;
    m_dirty = true;
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void LivePlots::setDroneShown(int drone, bool shown)
{
    if (drone < 0)
        return;
    const auto d = static_cast<std::size_t>(drone);
    if (m_droneShown.size() <= d)
        m_droneShown.resize(d + 1, true);
    if (m_droneShown[d] == shown)
        return;
    m_droneShown[d] = shown;
    for (const auto &p : m_panels)
        p->setDroneShown(drone, shown);
    m_controls->setDroneChecked(drone, shown);
    rebuildLegend();
    m_rescaleNow = true;
    m_dirty = true;
    m_plot->replot(QCustomPlot::rpQueuedReplot); // also while paused: the choice shows at once
}

bool LivePlots::isDroneShown(int drone) const
{
    const auto d = static_cast<std::size_t>(drone);
    return drone >= 0 && (d >= m_droneShown.size() || m_droneShown[d]);
}

void LivePlots::setSeriesShown(PlotSeries series, bool shown)
{
    const auto s = static_cast<std::size_t>(series);
    if (m_seriesShown[s] == shown)
        return;
    m_seriesShown[s] = shown;
    m_controls->setSeriesChecked(series, shown);
    relayout();
    rebuildLegend();
    m_rescaleNow = true;
    m_dirty = true;
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

bool LivePlots::isSeriesShown(PlotSeries series) const { return m_seriesShown[static_cast<std::size_t>(series)]; }

void LivePlots::setWindow(double seconds)
{
    if (seconds <= 0.0 || seconds == m_window)
        return;
    m_window = seconds;
    m_controls->setWindowSeconds(static_cast<int>(std::lround(seconds)));
    if (!m_paused && m_haveData) {
        for (const auto &p : m_panels)
            p->removeBefore(m_newest - m_window);
    }
    m_rescaleNow = true;
    m_dirty = true;
}

void LivePlots::setPaused(bool paused)
{
    if (paused == m_paused)
        return;
    m_paused = paused;
    m_controls->setPaused(paused);
    // Zoom and pan only on a still picture: while live, the timer owns the ranges.
    m_plot->setInteractions(paused ? QCP::Interactions(QCP::iRangeDrag | QCP::iRangeZoom) : QCP::Interactions());
    if (!paused) {
        ingest(m_pending);
        m_rescaleNow = true;
        m_dirty = true;
        advance();
    }
}

void LivePlots::syncKeyAxes(const QCPRange &range)
{
    // A drag or wheel on one panel moves the time axis of all, so they stay one time axis.
    if (m_syncing)
        return;
    m_syncing = true;
    for (const auto &p : m_panels)
        p->setKeyRange(range);
    m_syncing = false;
}

void LivePlots::relayout()
{
    QCPLayoutGrid *grid = m_plot->plotLayout();
    for (const auto &p : m_panels) {
        if (p->rect()->layout())
            p->rect()->layout()->take(p->rect());
    }
    if (m_legendRow->layout())
        m_legendRow->layout()->take(m_legendRow);
    grid->simplify();
    grid->addElement(0, 0, m_legendRow);
    int row = 1;
    SeriesPanel *bottom = nullptr;
    for (const auto &p : m_panels) {
        const bool shown = isSeriesShown(p->series());
        // A rect out of the layout keeps its last geometry: it must not draw there.
        p->setShown(shown);
        p->setBottom(false);
        if (!shown)
            continue;
        grid->addElement(row++, 0, p->rect());
        bottom = p.get();
    }
    if (bottom)
        bottom->setBottom(true);
    QList<double> stretch(row, 1.0);
    stretch[0] = 0.001; // the legend row is as tall as its text
    grid->setRowStretchFactors(stretch);
    grid->setRowSpacing(0);
}

void LivePlots::rebuildLegend()
{
    QCPLegend *legend = m_plot->legend;
    legend->clearItems();
    const QStringList names = droneNames();
    for (int i = 0; i < m_droneCount; ++i) {
        if (isDroneShown(i))
            legend->addItem(new LegendLineItem(legend, names[i], QPen(droneColor(i), 2.0)));
    }
    const QColor grey(0x44, 0x44, 0x44);
    bool positions = false;
    for (PlotSeries s : kAllPlotSeries)
        positions = positions || (isSeriesShown(s) && seriesInfo(s).hasReference);
    if (positions) {
        legend->addItem(new LegendLineItem(legend, tr("measured"), QPen(grey, 1.0)));
        legend->addItem(new LegendLineItem(legend, tr("reference"), QPen(grey, 1.0, Qt::DashLine)));
    }
    wrapLegend(m_plot->width());
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

QCPGraph *LivePlots::graph(PlotSeries series, int drone, bool reference) const
{
    return panel(series).graph(drone, reference);
}

QCPAxisRect *LivePlots::panelRect(PlotSeries series) const { return panel(series).rect(); }

QCPItemStraightLine *LivePlots::nominalLine(PlotSeries series) const { return panel(series).nominalLine(); }

Status LivePlots::exportPlot(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    bool written = false;
    if (suffix == QLatin1String("png"))
        written = m_plot->savePng(path, 0, 0, 1.0);
    else if (suffix == QLatin1String("pdf"))
        written = m_plot->savePdf(path, 0, 0, QCP::epAllowCosmetic, QStringLiteral("SwarmStation"),
                                  tr("SwarmStation live plots"));
    else
        return makeError(path, tr("unknown export format '%1': expected .png or .pdf").arg(suffix));
    if (!written)
        return makeError(path, tr("could not write the file"));
    return Done{};
}

void LivePlots::exportInteractively()
{
    QString filter;
    QString path = QFileDialog::getSaveFileName(this, tr("Export plots"), QStringLiteral("live-plots.png"),
                                                tr("PNG image (*.png);;PDF document (*.pdf)"), &filter);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += filter.contains(QLatin1String("pdf")) ? QStringLiteral(".pdf") : QStringLiteral(".png");
    if (const Status done = exportPlot(path); !done)
        QMessageBox::warning(this, tr("Export plots"), done.error().toString());
}

} // namespace swarm::ui

#include "plots/SeriesPanel.h"

#include "style/DroneStyle.h"

#include <algorithm>
#include <cmath>

namespace swarm::ui {

SeriesPanel::SeriesPanel(QCustomPlot &plot, PlotSeries series, QCPMarginGroup *margins)
    : m_plot(plot), m_series(series), m_rect(new QCPAxisRect(&plot))
{
    m_rect->setObjectName(info().key);
    m_rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    // The layout may not squash the data area (the constraint is on the inner rect, QCP's
    // default for layout elements); the plot grows and scrolls instead (LivePlots).
    m_rect->setMinimumSize(0, kMinimumDataHeight);
    // Tight vertical margins: a stack of panels shares one time axis, its title only at the
    // bottom (setBottom); every panel keeps its time tick labels, as the stack scrolls. Above
    // and below, room for half a value tick label, so one on the edge of the range stays inside
    // its own panel; on the right, for half a time label (up to four digits) at the newest end.
    const QFontMetrics ticks(tickFont());
    const int halfLabel = ticks.height() / 2 + 2;
    const int halfTime = ticks.horizontalAdvance(QStringLiteral("0000")) / 2 + 2;
    m_rect->setAutoMargins(QCP::msLeft | QCP::msRight | QCP::msBottom);
    m_rect->setMargins(QMargins(0, halfLabel, 0, 0));
    m_rect->setMinimumMargins(QMargins(0, 0, halfTime, halfLabel));
    // Drag and zoom on the time axis move every panel (LivePlots syncs the key axes); the
    // value axis zooms on its own.
    m_rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    m_rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
    for (QCPAxis *axis : m_rect->axes()) {
        axis->setTickLabelFont(tickFont());
        axis->setLabelFont(labelFont());
        axis->grid()->setPen(QPen(QColor(0xdd, 0xdd, 0xdd), 1.0));
    }
    QCPAxis *values = m_rect->axis(QCPAxis::atLeft);
    values->setLabel(info().axisLabel);
    if (info().logScale) {
        values->setScaleType(QCPAxis::stLogarithmic);
        values->setTicker(QSharedPointer<QCPAxisTicker>(new QCPAxisTickerLog));
        values->setNumberFormat(QStringLiteral("eb"));
        values->setNumberPrecision(0);
        values->setRange(1e-4, 1e-1);
    }
    // Few value ticks (QCPAxisTicker::setTickCount is a target; the readable step may add one
    // or two): at the minimum height they stay a label's height apart. The time axis is wide.
    values->ticker()->setTickCount(4);
    m_rect->axis(QCPAxis::atBottom)->ticker()->setTickCount(6);
    setBottom(false);
    if (!info().perDrone) {
        m_swarm = addGraph(info().key, QPen(QColor(0x33, 0x33, 0x33), 1.0));
    }
    if (std::isfinite(info().nominal))
        addNominal(info().nominal);
}

void SeriesPanel::addNominal(double value)
{
    QCPAxis *keys = m_rect->axis(QCPAxis::atBottom);
    QCPAxis *values = m_rect->axis(QCPAxis::atLeft);
    const QColor grey(0x55, 0x55, 0x55);
    m_nominal = new QCPItemStraightLine(&m_plot);
    m_nominal->setObjectName(info().key + QStringLiteral(".nominal"));
    // Explicitly: QCPAbstractItem clips to an axis rect only if the layout had one when it was
    // made, and the panels join the layout later (LivePlots::relayout).
    m_nominal->setClipToAxisRect(true);
    m_nominal->setClipAxisRect(m_rect);
    m_nominal->setPen(QPen(grey, 1.0, Qt::DashLine));
    for (QCPItemPosition *p : {m_nominal->point1, m_nominal->point2})
        p->setAxes(keys, values);
    m_nominal->point1->setCoords(0.0, value); // horizontal: two points at the same value
    m_nominal->point2->setCoords(1.0, value);

    m_nominalLabel = new QCPItemText(&m_plot);
    m_nominalLabel->setObjectName(info().key + QStringLiteral(".nominalLabel"));
    m_nominalLabel->setClipToAxisRect(true);
    m_nominalLabel->setClipAxisRect(m_rect);
    m_nominalLabel->setFont(tickFont());
    m_nominalLabel->setColor(grey);
    m_nominalLabel->setText(QStringLiteral("nominal %1 ms").arg(value, 0, 'g', 3));
    // At the right end of the line, above it, wherever the time axis is.
    m_nominalLabel->position->setAxes(keys, values);
    m_nominalLabel->position->setAxisRect(m_rect);
    m_nominalLabel->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
    m_nominalLabel->position->setTypeY(QCPItemPosition::ptPlotCoords);
    m_nominalLabel->position->setCoords(1.0, value);
    m_nominalLabel->setPositionAlignment(Qt::AlignRight | Qt::AlignBottom);
    m_nominalLabel->setPadding(QMargins(0, 0, 4, 1));
}

void SeriesPanel::setShown(bool shown)
{
    m_rect->setVisible(shown);
    // Items are not children of the axis rect: they would draw over another panel's place.
    if (m_nominal) {
        m_nominal->setVisible(shown);
        m_nominalLabel->setVisible(shown);
    }
}

QCPGraph *SeriesPanel::addGraph(const QString &name, const QPen &pen)
{
    QCPGraph *g = m_plot.addGraph(m_rect->axis(QCPAxis::atBottom), m_rect->axis(QCPAxis::atLeft));
    g->setObjectName(name);
    g->setName(name);
    // Width-1 pens, no scatter, adaptive sampling (the default, kept explicit): the cheap
    // drawing of qcustomplot.com's "Performance improvement"; antialiasing is off for all plottables (LivePlots).
    g->setPen(pen);
    g->setLineStyle(QCPGraph::lsLine);
    g->setAdaptiveSampling(true);
    return g;
}

void SeriesPanel::ensureDrones(int count)
{
    if (!info().perDrone)
        return;
    while (droneCount() < count) {
        const int i = droneCount();
        const QColor colour = droneColor(i);
        const QString name = info().key + QLatin1Char('.') + QString::number(i);
        m_measured.push_back(addGraph(name, QPen(colour, 1.0)));
        if (info().hasReference)
            m_reference.push_back(addGraph(name + QStringLiteral(".ref"), QPen(colour, 1.0, Qt::DashLine)));
        if (m_shown.size() <= static_cast<std::size_t>(i))
            m_shown.resize(static_cast<std::size_t>(i) + 1, true);
        setDroneShown(i, m_shown[static_cast<std::size_t>(i)]);
    }
}

void SeriesPanel::append(const std::deque<engine::EngineSnapshot> &snapshots)
{
    if (snapshots.empty())
        return;
    const auto n = static_cast<qsizetype>(snapshots.size());
    m_keys.resize(n);
    m_values.resize(n);
    for (qsizetype k = 0; k < n; ++k)
        m_keys[k] = snapshots[static_cast<std::size_t>(k)].timing.t;

    if (!info().perDrone) {
        for (qsizetype k = 0; k < n; ++k)
            m_values[k] = timingValue(m_series, snapshots[static_cast<std::size_t>(k)].timing);
        addPoints(m_swarm, m_values);
        return;
    }
    // A snapshot without a telemetry slot for a drone knows nothing of it.
    static const engine::DroneTelemetry unknown{std::nan(""), std::nan(""), -1, 0};
    ensureDrones(static_cast<int>(snapshots.back().drones.size()));
    m_refValues.resize(n);
    for (int i = 0; i < droneCount(); ++i) {
        const auto d = static_cast<std::size_t>(i);
        for (qsizetype k = 0; k < n; ++k) {
            const engine::EngineSnapshot &s = snapshots[static_cast<std::size_t>(k)];
            const bool has = d < s.drones.size();
            const engine::DroneTelemetry &telemetry = d < s.telemetry.size() ? s.telemetry[d] : unknown;
            m_values[k] = has ? droneValue(m_series, s.drones[d], telemetry) : std::nan("");
            m_refValues[k] = has ? referenceValue(m_series, s.drones[d]) : std::nan("");
        }
        addPoints(m_measured[d], m_values);
        if (info().hasReference)
            addPoints(m_reference[d], m_refValues);
    }
}

void SeriesPanel::addPoints(QCPGraph *graph, const QVector<double> &values)
{
    // QCPGraph draws a NaN as a break in the line; one is enough. So a drone that has not
    // streamed its battery yet, or stays untracked, adds no points at all.
    bool broken = graph->data()->isEmpty() || std::isnan((graph->data()->constEnd() - 1)->value);
    m_addKeys.resize(0);
    m_addValues.resize(0);
    for (qsizetype k = 0; k < values.size(); ++k) {
        const bool gap = std::isnan(values[k]);
        if (gap && broken)
            continue;
        broken = gap;
        m_addKeys.push_back(m_keys[k]);
        m_addValues.push_back(values[k]);
    }
    graph->addData(m_addKeys, m_addValues, true); // sorted: appended in O(1) (QCPDataContainer::add)
}

void SeriesPanel::removeBefore(double t)
{
    for (QCPGraph *g : m_measured)
        g->data()->removeBefore(t);
    for (QCPGraph *g : m_reference)
        g->data()->removeBefore(t);
    if (m_swarm)
        m_swarm->data()->removeBefore(t);
}

void SeriesPanel::clear()
{
    for (QCPGraph *g : m_measured)
        g->data()->clear();
    for (QCPGraph *g : m_reference)
        g->data()->clear();
    if (m_swarm)
        m_swarm->data()->clear();
}

void SeriesPanel::setDroneShown(int drone, bool shown)
{
    if (!info().perDrone || drone < 0)
        return;
    const auto d = static_cast<std::size_t>(drone);
    if (m_shown.size() <= d)
        m_shown.resize(d + 1, true);
    m_shown[d] = shown;
    if (d < m_measured.size())
        m_measured[d]->setVisible(shown);
    if (d < m_reference.size())
        m_reference[d]->setVisible(shown);
}

void SeriesPanel::setBottom(bool bottom)
{
    m_rect->axis(QCPAxis::atBottom)->setLabel(bottom ? QStringLiteral("t [s]") : QString());
}

void SeriesPanel::setKeyRange(const QCPRange &range) { m_rect->axis(QCPAxis::atBottom)->setRange(range); }

void SeriesPanel::rescaleValues(const QCPRange &keys)
{
    bool found = false;
    QCPRange range;
    const QCP::SignDomain domain = info().logScale ? QCP::sdPositive : QCP::sdBoth;
    const auto unite = [&](const QCPGraph *g) {
        if (!g->visible())
            return;
        bool has = false;
        const QCPRange r = g->getValueRange(has, domain, keys);
        if (!has)
            return;
        range = found ? QCPRange(std::min(range.lower, r.lower), std::max(range.upper, r.upper)) : r;
        found = true;
    };
    std::for_each(m_measured.begin(), m_measured.end(), unite);
    std::for_each(m_reference.begin(), m_reference.end(), unite);
    if (m_swarm)
        unite(m_swarm);
    if (!found)
        return;
    if (std::isfinite(info().nominal)) // the nominal line stays in view, as the yardstick
        range.expand(info().nominal);

    QCPAxis *values = m_rect->axis(QCPAxis::atLeft);
    if (info().logScale) { // out to the decades around the data, so the axis has labels
        const double lower = std::pow(10.0, std::floor(std::log10(range.lower)));
        const double upper = std::pow(10.0, std::ceil(std::log10(range.upper) + 1e-9));
        values->setRange(lower, std::max(upper, 10.0 * lower));
        return;
    }
    if (info().includeZero)
        range.lower = std::min(range.lower, 0.0);
    const double span = std::max(range.size() * 1.16, info().minSpan);
    const double middle = info().includeZero && range.lower >= 0.0 ? 0.5 * span : range.center();
    values->setRange(middle - 0.5 * span, middle + 0.5 * span);
}

QCPGraph *SeriesPanel::graph(int drone, bool reference) const
{
    if (drone < 0)
        return m_swarm;
    const auto d = static_cast<std::size_t>(drone);
    const std::vector<QCPGraph *> &graphs = reference ? m_reference : m_measured;
    return d < graphs.size() ? graphs[d] : nullptr;
}

} // namespace swarm::ui

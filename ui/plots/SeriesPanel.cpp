#include "plots/SeriesPanel.h"

#include "scene/DroneStyle.h"

#include <algorithm>
#include <cmath>

namespace swarm::ui {

SeriesPanel::SeriesPanel(QCustomPlot &plot, PlotSeries series, QCPMarginGroup *margins)
    : m_plot(plot), m_series(series), m_rect(new QCPAxisRect(&plot))
{
    m_rect->setObjectName(info().key);
    m_rect->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    // Tight vertical margins: a stack of panels shares one time axis, labelled only at the
    // bottom (setBottom).
    m_rect->setAutoMargins(QCP::msLeft | QCP::msRight | QCP::msBottom);
    m_rect->setMargins(QMargins(0, 10, 0, 0));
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
    setBottom(false);
    if (!info().perDrone) {
        m_swarm = addGraph(info().key, QPen(QColor(0x33, 0x33, 0x33), 1.0));
    }
}

QCPGraph *SeriesPanel::addGraph(const QString &name, const QPen &pen)
{
    QCPGraph *g = m_plot.addGraph(m_rect->axis(QCPAxis::atBottom), m_rect->axis(QCPAxis::atLeft));
    g->setObjectName(name);
    g->setName(name);
    // Width-1 pens, no scatter, adaptive sampling (the default, kept explicit): the cheap
    // drawing of qt-codebase-style.md §5; antialiasing is off for all plottables (LivePlots).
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
        m_swarm->addData(m_keys, m_values, true); // sorted append (§5)
        return;
    }
    ensureDrones(static_cast<int>(snapshots.back().drones.size()));
    m_refValues.resize(n);
    for (int i = 0; i < droneCount(); ++i) {
        const auto d = static_cast<std::size_t>(i);
        for (qsizetype k = 0; k < n; ++k) {
            const engine::EngineSnapshot &s = snapshots[static_cast<std::size_t>(k)];
            const bool has = d < s.drones.size();
            m_values[k] = has ? droneValue(m_series, s.drones[d]) : std::nan("");
            m_refValues[k] = has ? referenceValue(m_series, s.drones[d]) : std::nan("");
        }
        m_measured[d]->addData(m_keys, m_values, true);
        if (info().hasReference)
            m_reference[d]->addData(m_keys, m_refValues, true);
    }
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
    QCPAxis *keys = m_rect->axis(QCPAxis::atBottom);
    keys->setTickLabels(bottom);
    keys->setLabel(bottom ? QStringLiteral("t [s]") : QString());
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

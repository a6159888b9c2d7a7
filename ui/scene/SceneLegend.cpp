#include "scene/SceneLegend.h"

#include "scene/SceneModel.h"
#include "style/DroneStyle.h"

#include <set>

namespace swarm::ui {

SceneLegend::SceneLegend(QCustomPlot &plot, QCPAxisRect *host) : m_plot(plot), m_host(host)
{
    QCPLegend *l = m_plot.legend;
    l->setVisible(true);
    l->setFont(labelFont());
    l->setBorderPen(Qt::NoPen);
    l->setBrush(Qt::NoBrush);
    l->setIconSize(26, 16);
    l->setRowSpacing(0);
    l->setColumnSpacing(14);
    l->setFillOrder(QCPLayoutGrid::foColumnsFirst);
}

void SceneLegend::update(const SceneModel &model)
{
    std::set<int> states;
    bool located = false;
    for (int i = 0; i < model.droneCount(); ++i) {
        if (model.drone(i).located) {
            states.insert(static_cast<int>(model.drone(i).state));
            located = true;
        }
    }
    QString signature = QStringLiteral("%1|%2|%3|%4|%5|")
                            .arg(located)
                            .arg(model.formationSlots().size())
                            .arg(model.edges().size())
                            .arg(model.edgesDirected())
                            .arg(model.collisionRadius());
    for (int s : states)
        signature += QString::number(s) + QLatin1Char(',');
    if (signature == m_signature)
        return;
    m_signature = signature;
    rebuild(model);
}

QStringList SceneLegend::entries() const
{
    QStringList out;
    for (const QCPGraph *g : m_entries)
        out << g->name();
    return out;
}

QCPGraph *SceneLegend::entry(const QString &name, const QCPScatterStyle &scatter, const QPen &line)
{
    QCPGraph *g = m_plot.addGraph(m_host->axis(QCPAxis::atBottom), m_host->axis(QCPAxis::atLeft));
    g->setObjectName(QStringLiteral("legend.entry"));
    g->setName(name);
    g->setScatterStyle(scatter);
    g->setPen(line);
    g->setLineStyle(line.style() == Qt::NoPen ? QCPGraph::lsNone : QCPGraph::lsLine);
    g->addToLegend();
    m_entries.push_back(g);
    return g;
}

void SceneLegend::rebuild(const SceneModel &model)
{
    for (QCPGraph *g : m_entries)
        m_plot.removeGraph(g); // also removes its legend item
    m_entries.clear();

    const QPen ring(QColor(0x50, 0x50, 0x50), 2.0);
    std::set<int> states;
    for (int i = 0; i < model.droneCount(); ++i) {
        if (model.drone(i).located)
            states.insert(static_cast<int>(model.drone(i).state));
    }
    for (int s : states) {
        const auto state = static_cast<engine::FlightState>(s);
        entry(flightStateLabel(state),
              QCPScatterStyle(QCPScatterStyle::ssCircle, ring, QBrush(flightStateColor(state)), 10.0));
    }
    const QColor grey(0x50, 0x50, 0x50);
    if (!states.empty()) {
        entry(QStringLiteral("reference"), QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(grey, 1.5), Qt::NoBrush, 15.0));
        // Trails are drawn in each drone's colour; the first drone's stands for them all, and
        // keeps the entry apart from the grey graph edges.
        QColor trail = droneColor(0);
        trail.setAlpha(150);
        entry(QStringLiteral("trail, last 10 s"), QCPScatterStyle(), QPen(trail, 1.5));
        entry(QStringLiteral("collision radius R_r = %1 m").arg(model.collisionRadius(), 0, 'f', 2),
              QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(grey, 1.0, Qt::DashLine), Qt::NoBrush, 16.0));
        entry(QStringLiteral("centroid of references"),
              QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QPen(QColor(0x20, 0x20, 0x20), 1.5), Qt::NoBrush, 14.0));
    }
    if (!model.formationSlots().empty())
        entry(QStringLiteral("formation slot"),
              QCPScatterStyle(QCPScatterStyle::ssSquare, QPen(QColor(0x70, 0x70, 0x70), 1.0), Qt::NoBrush, 9.0));
    if (!model.edges().empty())
        entry(model.edgesDirected() ? QStringLiteral("follows → (interaction graph)") : QStringLiteral("interaction graph"),
              QCPScatterStyle(), QPen(QColor(0x55, 0x55, 0x55), 1.3));
    entry(QStringLiteral("geofence"), QCPScatterStyle(), QPen(QColor(0xc0, 0x10, 0x10), 1.5, Qt::DashLine));
}

} // namespace swarm::ui

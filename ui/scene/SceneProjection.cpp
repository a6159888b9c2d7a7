#include "scene/SceneProjection.h"

#include "scene/SceneModel.h"
#include "style/DroneStyle.h"

#include <cmath>

namespace swarm::ui {

namespace {

/// Marker sizes in pixels: the drone must stay visible inside its reference diamond when it
/// sits exactly on its reference.
constexpr double kMarkerSize = 10.0;
constexpr double kReferenceSize = 17.0;
/// Graph edges stop this many pixels short of the drone they point at, so the arrow head shows
/// outside the marker.
constexpr double kEdgeInsetPixels = 9.0;

QColor withAlpha(QColor c, int alpha)
{
    c.setAlpha(alpha);
    return c;
}

} // namespace

SceneProjection::SceneProjection(QCustomPlot &plot, QCPAxisRect *rect, Plane plane, const QString &backLayer,
                                 const QString &labelLayer)
    : m_plot(plot), m_rect(rect), m_plane(plane), m_backLayer(backLayer),
      m_labels(plot, rect, labelLayer, plane == Plane::Top ? QStringLiteral("top.") : QStringLiteral("side."))
{
    const QString prefix = plane == Plane::Top ? QStringLiteral("top.") : QStringLiteral("side.");

    m_fence = new QCPItemRect(&m_plot);
    m_fence->setObjectName(prefix + QStringLiteral("geofence"));
    m_fence->setLayer(m_backLayer);
    m_fence->setClipAxisRect(m_rect);
    for (QCPItemPosition *p : {m_fence->topLeft, m_fence->bottomRight})
        p->setAxes(m_rect->axis(QCPAxis::atBottom), m_rect->axis(QCPAxis::atLeft));
    m_fence->setPen(QPen(QColor(0xc0, 0x10, 0x10), 1.5, Qt::DashLine));
    m_fence->setBrush(Qt::NoBrush);

    m_formationSlots = m_plot.addGraph(m_rect->axis(QCPAxis::atBottom), m_rect->axis(QCPAxis::atLeft));
    m_formationSlots->setObjectName(prefix + QStringLiteral("formationSlots"));
    m_formationSlots->setLayer(m_backLayer);
    m_formationSlots->setLineStyle(QCPGraph::lsNone);
    m_formationSlots->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssSquare, QPen(QColor(0x70, 0x70, 0x70), 1.0), Qt::NoBrush, 9.0));

    m_centroid = m_plot.addGraph(m_rect->axis(QCPAxis::atBottom), m_rect->axis(QCPAxis::atLeft));
    m_centroid->setObjectName(prefix + QStringLiteral("centroid"));
    m_centroid->setLineStyle(QCPGraph::lsNone);
    m_centroid->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QPen(QColor(0x20, 0x20, 0x20), 1.5), Qt::NoBrush, 14.0));
}

QPointF SceneProjection::project(const Eigen::Vector3d &p) const
{
    return m_plane == Plane::Top ? QPointF(p.x(), p.y()) : QPointF(p.x(), p.z());
}

void SceneProjection::update(const SceneModel &model)
{
    const Eigen::AlignedBox3d &fence = model.geofence();
    const QPointF low = project(fence.min());
    const QPointF high = project(fence.max());
    m_fence->topLeft->setCoords(low.x(), high.y());
    m_fence->bottomRight->setCoords(high.x(), low.y());

    QVector<QCPGraphData> points;
    for (const Eigen::Vector3d &p : model.formationSlots()) {
        const QPointF q = project(p);
        points.append(QCPGraphData(q.x(), q.y()));
    }
    m_formationSlots->data()->set(points, false);

    m_centroid->data()->clear();
    if (const auto c = model.centroid()) {
        const QPointF q = project(*c);
        m_centroid->addData(q.x(), q.y());
    }

    ensureDrones(model.droneCount());
    for (int i = 0; i < model.droneCount(); ++i)
        updateDrone(model, i);
    updateEdges(model);
}

void SceneProjection::ensureDrones(int count)
{
    const QString prefix = m_plane == Plane::Top ? QStringLiteral("top.") : QStringLiteral("side.");
    QCPAxis *x = m_rect->axis(QCPAxis::atBottom);
    QCPAxis *y = m_rect->axis(QCPAxis::atLeft);
    while (droneCount() < count) {
        const int i = droneCount();
        const QColor colour = droneColor(i);
        const QString suffix = QStringLiteral(".%1").arg(i);
        DroneMarks m;

        m.trail = new QCPCurve(x, y);
        m.trail->setObjectName(prefix + QStringLiteral("trail") + suffix);
        m.trail->setLayer(m_backLayer);
        m.trail->setPen(QPen(withAlpha(colour, 150), 1.5));

        m.circle = new QCPItemEllipse(&m_plot);
        m.circle->setObjectName(prefix + QStringLiteral("collision") + suffix);
        m.circle->setLayer(m_backLayer);
        m.circle->setClipAxisRect(m_rect);
        for (QCPItemPosition *p : {m.circle->topLeft, m.circle->bottomRight})
            p->setAxes(x, y);
        m.circle->setPen(QPen(withAlpha(colour, 170), 1.0, Qt::DashLine));

        m.reference = m_plot.addGraph(x, y);
        m.reference->setObjectName(prefix + QStringLiteral("reference") + suffix);
        m.reference->setLineStyle(QCPGraph::lsNone);
        m.reference->setScatterStyle(
            QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(colour, 1.5), Qt::NoBrush, kReferenceSize));

        m.marker = m_plot.addGraph(x, y);
        m.marker->setObjectName(prefix + QStringLiteral("drone") + suffix);
        m.marker->setLineStyle(QCPGraph::lsNone);

        m_drones.push_back(m);
    }
    for (int i = count; i < droneCount(); ++i) { // fewer drones than before: hide, keep for reuse
        const DroneMarks &m = m_drones[static_cast<std::size_t>(i)];
        m.trail->setVisible(false);
        m.circle->setVisible(false);
        m.reference->setVisible(false);
        m.marker->setVisible(false);
    }
    m_labels.truncate(count);
}

void SceneProjection::updateDrone(const SceneModel &model, int i)
{
    DroneMarks &m = m_drones[static_cast<std::size_t>(i)];
    const SceneDrone &d = model.drone(i);
    for (QCPLayerable *l : std::initializer_list<QCPLayerable *>{m.trail, m.circle, m.reference, m.marker})
        l->setVisible(d.located);
    if (!d.located) {
        m_labels.set(i, false, {}, {}, {});
        return;
    }

    const QPointF at = project(d.position);
    m.marker->data()->clear();
    m.marker->addData(at.x(), at.y());
    if (const int state = static_cast<int>(d.state); state != m.styledState) {
        m.marker->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(droneColor(i), 2.0),
                                                  QBrush(flightStateColor(d.state)), kMarkerSize));
        m.styledState = state;
    }

    const QPointF ref = project(d.reference);
    m.reference->data()->clear();
    m.reference->addData(ref.x(), ref.y());

    // The circle's radius is R_r, the smallest centre-to-centre distance the controller keeps
    // (docs/controller.md, |p_i - p_j| >= R_r): another drone inside it is closer than the
    // constraint allows.
    const double r = model.collisionRadius();
    m.circle->topLeft->setCoords(at.x() - r, at.y() + r);
    m.circle->bottomRight->setCoords(at.x() + r, at.y() - r);

    QString text = d.name;
    if (d.leader)
        text += QStringLiteral(" (leader)");
    if (!d.tracked)
        text += QStringLiteral(" · no mocap");
    m_labels.set(i, true, text, at, droneColor(i));

    const TrailBuffer &trail = model.trail(i);
    m_trailBuffer.resize(static_cast<qsizetype>(trail.size()));
    for (std::size_t k = 0; k < trail.size(); ++k) {
        const QPointF q = project(trail.at(k).position);
        m_trailBuffer[static_cast<qsizetype>(k)] = QCPCurveData(trail.at(k).t, q.x(), q.y());
    }
    m.trail->data()->set(m_trailBuffer, true);
}

void SceneProjection::updateEdges(const SceneModel &model)
{
    const std::vector<formation::GraphEdge> edges = model.edges();
    const bool arrows = model.edgesDirected();
    QCPAxis *x = m_rect->axis(QCPAxis::atBottom);
    const double metresPerPixel = m_rect->width() > 0 ? x->range().size() / m_rect->width() : 0.0;
    const double inset = kEdgeInsetPixels * metresPerPixel;
    std::size_t used = 0;
    for (const formation::GraphEdge &e : edges) {
        const SceneDrone &from = model.drone(e.from);
        const SceneDrone &to = model.drone(e.to);
        if (!from.located || !to.located)
            continue;
        QPointF a = project(from.position);
        QPointF b = project(to.position);
        const QPointF ab = b - a;
        const double length = std::hypot(ab.x(), ab.y());
        if (length > 3.0 * inset && length > 0.0) { // seen end-on from the side: nothing to shorten
            const QPointF step = ab * (inset / length);
            a += step;
            b -= step;
        }
        QCPItemLine *line = edgeItem(used++);
        line->start->setCoords(a);
        line->end->setCoords(b);
        // Directed: "from follows to" (InteractionGraph), so the arrow points at the drone followed.
        line->setHead(arrows ? QCPLineEnding(QCPLineEnding::esSpikeArrow, 9, 11) : QCPLineEnding());
        line->setVisible(true);
    }
    for (std::size_t k = used; k < m_edges.size(); ++k)
        m_edges[k]->setVisible(false);
}

QCPItemLine *SceneProjection::edgeItem(std::size_t k)
{
    while (m_edges.size() <= k) {
        auto *line = new QCPItemLine(&m_plot);
        line->setObjectName((m_plane == Plane::Top ? QStringLiteral("top.edge.") : QStringLiteral("side.edge."))
                            + QString::number(m_edges.size()));
        line->setLayer(m_backLayer);
        line->setClipAxisRect(m_rect);
        for (QCPItemPosition *p : {line->start, line->end})
            p->setAxes(m_rect->axis(QCPAxis::atBottom), m_rect->axis(QCPAxis::atLeft));
        line->setPen(QPen(QColor(0x55, 0x55, 0x55), 1.3));
        m_edges.push_back(line);
    }
    return m_edges[k];
}

std::optional<QPointF> SceneProjection::onlyPoint(const QCPGraph *graph)
{
    if (!graph->visible() || graph->data()->isEmpty())
        return std::nullopt;
    const auto it = graph->data()->constBegin();
    return QPointF(it->key, it->value);
}

std::optional<QPointF> SceneProjection::dronePoint(int i) const
{
    return onlyPoint(m_drones[static_cast<std::size_t>(i)].marker);
}

std::optional<QPointF> SceneProjection::referencePoint(int i) const
{
    return onlyPoint(m_drones[static_cast<std::size_t>(i)].reference);
}

int SceneProjection::trailSize(int i) const
{
    const QCPCurve *trail = m_drones[static_cast<std::size_t>(i)].trail;
    return trail->visible() ? trail->data()->size() : 0;
}

QString SceneProjection::labelText(int i) const { return m_labels.text(i); }

void SceneProjection::placeLabels()
{
    // Every marker and reference diamond of the view is a mark the names keep off.
    std::vector<std::pair<QPointF, double>> marks;
    QCPAxis *x = m_rect->axis(QCPAxis::atBottom);
    QCPAxis *y = m_rect->axis(QCPAxis::atLeft);
    for (int i = 0; i < droneCount(); ++i) {
        for (const auto &[point, radius] : {std::pair{dronePoint(i), kMarkerSize / 2.0 + 1.0},
                                            std::pair{referencePoint(i), kReferenceSize / 2.0 - 0.5}}) {
            if (point)
                marks.emplace_back(QPointF(x->coordToPixel(point->x()), y->coordToPixel(point->y())), radius);
        }
    }
    m_labels.place(marks);
}

std::optional<QRectF> SceneProjection::collisionCircle(int i) const
{
    const QCPItemEllipse *circle = m_drones[static_cast<std::size_t>(i)].circle;
    if (!circle->visible())
        return std::nullopt;
    return QRectF(circle->topLeft->coords(), circle->bottomRight->coords()).normalized();
}

QRectF SceneProjection::geofence() const
{
    return QRectF(m_fence->topLeft->coords(), m_fence->bottomRight->coords()).normalized();
}

int SceneProjection::edgeCount() const
{
    int n = 0;
    for (const QCPItemLine *line : m_edges)
        n += line->visible() ? 1 : 0;
    return n;
}

bool SceneProjection::edgesHaveArrows() const
{
    for (const QCPItemLine *line : m_edges) {
        if (line->visible() && line->head().style() != QCPLineEnding::esNone)
            return true;
    }
    return false;
}

std::optional<QPointF> SceneProjection::centroid() const { return onlyPoint(m_centroid); }

std::vector<QPointF> SceneProjection::formationSlots() const
{
    std::vector<QPointF> out;
    for (auto it = m_formationSlots->data()->constBegin(); it != m_formationSlots->data()->constEnd(); ++it)
        out.emplace_back(it->key, it->value);
    return out;
}

} // namespace swarm::ui

#include "editor/FormationCanvas.h"

#include "editor/SlotNames.h"

#include <QApplication>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace swarm::ui {

namespace {

constexpr double kSlotRadius = 11.0; // px
constexpr double kMargin = 0.6;      // m of world around the slots
constexpr double kMinHalfSpan = 1.0; // m: a single slot still shows a useful neighbourhood
const QColor kSlotColour(43, 108, 176);
const QColor kBadColour(197, 48, 48);
const QColor kLeaderColour(214, 158, 46);
const QColor kAnchorColour(39, 103, 73);
const QColor kFenceColour(221, 107, 32);

/// Tick step for about `pixels` between labels: 1, 2 or 5 times a power of ten metres.
double tickStep(double scale, double pixels)
{
    const double raw = pixels / scale;
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
        if (factor * decade >= raw)
            return factor * decade;
    }
    return 10.0 * decade;
}

QString tickLabel(double value, double step)
{
    const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    return QString::number(std::abs(value) < 1e-9 ? 0.0 : value, 'f', decimals);
}

void drawArrowHead(QPainter &painter, const QPointF &tip, const QPointF &from)
{
    const QPointF d = tip - from;
    const double length = std::hypot(d.x(), d.y());
    if (length < 1e-6)
        return;
    const QPointF unit = d / length;
    const QPointF normal(-unit.y(), unit.x());
    const QPointF base = tip - 10.0 * unit;
    painter.drawPolygon(QPolygonF({tip, base + 4.5 * normal, base - 4.5 * normal}));
}

} // namespace

FormationCanvas::FormationCanvas(Projection projection, QWidget *parent)
    : QWidget(parent), m_projection(projection)
{
    setMouseTracking(true); // hover cursor; move events without a pressed button
    setAutoFillBackground(true);
    QPalette p = palette();
    p.setColor(QPalette::Window, Qt::white);
    setPalette(p);
    fitExtent();
}

void FormationCanvas::setScene(Scene scene)
{
    m_scene = std::move(scene);
    if (!m_dragging)
        fitExtent(); // frozen during a drag, so the slot stays under the cursor
    if (m_pressed >= static_cast<int>(m_scene.positions.size())) {
        m_pressed = -2;
        m_dragging = false;
    }
    update();
}

void FormationCanvas::fitExtent()
{
    Extent e;
    const auto include = [&e](double u, double v) {
        e.minU = std::min(e.minU, u);
        e.maxU = std::max(e.maxU, u);
        e.minV = std::min(e.minV, v);
        e.maxV = std::max(e.maxV, v);
    };
    e = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
         std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    if (m_scene.wholeGeofence || m_scene.positions.empty()) {
        include(horizontal(m_scene.geofence.min()), vertical(m_scene.geofence.min()));
        include(horizontal(m_scene.geofence.max()), vertical(m_scene.geofence.max()));
    }
    for (const Eigen::Vector3d &p : m_scene.positions)
        include(horizontal(p), vertical(p));
    if (m_projection == Projection::Side)
        include(horizontal(m_scene.positions.empty() ? Eigen::Vector3d::Zero() : m_scene.positions.front()), 0.0);
    // Room around the slots for dragging, at least kMinHalfSpan either side of the centre.
    const double margin = std::max(kMargin, 2.0 * m_scene.collisionRadius);
    const double cu = 0.5 * (e.minU + e.maxU), cv = 0.5 * (e.minV + e.maxV);
    const double hu = std::max(0.5 * (e.maxU - e.minU) + margin, kMinHalfSpan);
    const double hv = std::max(0.5 * (e.maxV - e.minV) + margin, kMinHalfSpan);
    m_extent = {cu - hu, cu + hu, cv - hv, cv + hv};
}

QRectF FormationCanvas::plotRect() const
{
    // Room for the title above, tick labels left and below.
    return QRectF(rect()).adjusted(44.0, 26.0, -12.0, -28.0);
}

double FormationCanvas::scale() const
{
    const QRectF plot = plotRect();
    const double su = plot.width() / (m_extent.maxU - m_extent.minU);
    const double sv = plot.height() / (m_extent.maxV - m_extent.minV);
    return std::max(std::min(su, sv), 1e-3);
}

QPointF FormationCanvas::pixelOf(const Eigen::Vector3d &world) const
{
    const QPointF centre = plotRect().center();
    const double s = scale();
    const double cu = 0.5 * (m_extent.minU + m_extent.maxU);
    const double cv = 0.5 * (m_extent.minV + m_extent.maxV);
    return {centre.x() + (horizontal(world) - cu) * s, centre.y() - (vertical(world) - cv) * s};
}

Eigen::Vector3d FormationCanvas::worldAt(const QPointF &pixel, const Eigen::Vector3d &hidden) const
{
    const QPointF centre = plotRect().center();
    const double s = scale();
    const double u = 0.5 * (m_extent.minU + m_extent.maxU) + (pixel.x() - centre.x()) / s;
    const double v = 0.5 * (m_extent.minV + m_extent.maxV) - (pixel.y() - centre.y()) / s;
    Eigen::Vector3d world = hidden;
    world.x() = u;
    if (m_projection == Projection::Top)
        world.y() = v;
    else
        world.z() = v;
    return world;
}

Eigen::Vector3d FormationCanvas::snapped(const Eigen::Vector3d &world) const
{
    if (!m_scene.snap || !(m_scene.gridSize > 0.0))
        return world;
    const auto onGrid = [g = m_scene.gridSize](double value) { return std::round(value / g) * g; };
    Eigen::Vector3d result = world;
    result.x() = onGrid(world.x());
    if (m_projection == Projection::Top)
        result.y() = onGrid(world.y());
    else
        result.z() = onGrid(world.z());
    return result;
}

int FormationCanvas::slotAt(const QPointF &pixel) const
{
    // Reverse drawing order: the slot painted last is on top.
    for (int i = static_cast<int>(m_scene.positions.size()) - 1; i >= 0; --i) {
        const QPointF d = pixelOf(drawnPosition(static_cast<std::size_t>(i))) - pixel;
        if (std::hypot(d.x(), d.y()) <= kSlotRadius + 3.0)
            return i;
    }
    return -1;
}

Eigen::Vector3d FormationCanvas::drawnPosition(std::size_t i) const
{
    if (m_dragging && static_cast<int>(i) == m_pressed)
        return m_dragWorld;
    return m_scene.positions[i];
}

void FormationCanvas::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.save();
    painter.setClipRect(plotRect().adjusted(-1.0, -1.0, 1.0, 1.0)); // the fence may reach past the view
    paintGrid(painter);
    paintGeofence(painter);
    paintLinks(painter);
    paintSlots(painter);
    painter.restore();
    paintFrame(painter);
}

void FormationCanvas::paintGrid(QPainter &painter) const
{
    const QRectF plot = plotRect();
    painter.save();
    painter.setClipRect(plot);
    const Eigen::Vector3d low = worldAt(plot.bottomLeft(), Eigen::Vector3d::Zero());
    const Eigen::Vector3d high = worldAt(plot.topRight(), Eigen::Vector3d::Zero());
    const double g = m_scene.gridSize;
    if (g > 0.0 && g * scale() >= 6.0) { // a denser grid is noise
        painter.setPen(QPen(QColor(232, 236, 240), 1.0));
        for (double u = std::ceil(horizontal(low) / g) * g; u <= horizontal(high); u += g) {
            const double x = pixelOf(Eigen::Vector3d(u, 0.0, 0.0)).x();
            painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        }
        for (double v = std::ceil(vertical(low) / g) * g; v <= vertical(high); v += g) {
            const Eigen::Vector3d point = m_projection == Projection::Top ? Eigen::Vector3d(0.0, v, 0.0)
                                                                          : Eigen::Vector3d(0.0, 0.0, v);
            const double y = pixelOf(point).y();
            painter.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        }
    }
    // The world axes through the origin (in the side view the horizontal one is the ground).
    const QPointF origin = pixelOf(Eigen::Vector3d::Zero());
    painter.setPen(QPen(QColor(150, 160, 170), m_projection == Projection::Side ? 2.0 : 1.0));
    painter.drawLine(QPointF(plot.left(), origin.y()), QPointF(plot.right(), origin.y()));
    painter.setPen(QPen(QColor(150, 160, 170), 1.0));
    painter.drawLine(QPointF(origin.x(), plot.top()), QPointF(origin.x(), plot.bottom()));
    painter.restore();
}

void FormationCanvas::paintGeofence(QPainter &painter) const
{
    const QRectF box = QRectF(pixelOf(m_scene.geofence.min()), pixelOf(m_scene.geofence.max())).normalized();
    painter.save();
    painter.setPen(QPen(kFenceColour, 1.5, Qt::DashLine));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(box);
    painter.setFont(QFont(painter.font().family(), std::max(font().pointSize() - 1, 7)));
    // Labelled along its left edge when that is in view, at the bottom (clear of the axis
    // labels, which sit top left and bottom right).
    const QRectF plot = plotRect();
    if (box.left() >= plot.left() && box.left() < plot.right() - 60.0)
        painter.drawText(QPointF(box.left() + 4.0, std::min(box.bottom(), plot.bottom()) - 16.0), tr("geofence"));
    painter.restore();
}

void FormationCanvas::paintLinks(QPainter &painter) const
{
    const auto &positions = m_scene.positions;
    const int n = static_cast<int>(positions.size());
    painter.save();
    if (m_scene.taxonomy == formation::Taxonomy::LeaderReferenced && m_scene.leader >= 0 && m_scene.leader < n) {
        // The implicit star of fig. 6a: every follower tracks the leader.
        painter.setPen(QPen(QColor(170, 170, 170), 1.0, Qt::DashLine));
        const QPointF leader = pixelOf(drawnPosition(static_cast<std::size_t>(m_scene.leader)));
        for (int i = 0; i < n; ++i) {
            if (i != m_scene.leader)
                painter.drawLine(pixelOf(drawnPosition(static_cast<std::size_t>(i))), leader);
        }
    }
    const bool graph = m_scene.taxonomy == formation::Taxonomy::NeighbourReferenced
                       || m_scene.taxonomy == formation::Taxonomy::FormationLeader;
    if (graph) {
        for (const formation::GraphEdge &edge : m_scene.edges) {
            if (edge.from < 0 || edge.to < 0 || edge.from >= n || edge.to >= n)
                continue;
            const bool bad = m_scene.badEdges.contains({edge.from, edge.to});
            const QColor colour = bad ? kBadColour : QColor(74, 85, 104);
            painter.setPen(QPen(colour, bad ? 2.5 : 1.8));
            painter.setBrush(colour);
            const QPointF from = pixelOf(drawnPosition(static_cast<std::size_t>(edge.from)));
            const QPointF to = pixelOf(drawnPosition(static_cast<std::size_t>(edge.to)));
            const QPointF d = to - from;
            const double length = std::hypot(d.x(), d.y());
            if (length < 2.0 * kSlotRadius + 2.0)
                continue; // overlapping in this view
            const QPointF unit = d / length;
            const QPointF start = from + unit * kSlotRadius;
            const QPointF end = to - unit * (kSlotRadius + 1.0);
            painter.drawLine(start, end);
            if (m_scene.directed)
                drawArrowHead(painter, end, start); // "from follows to": the arrow points at whom it follows
        }
    }
    painter.restore();
}

void FormationCanvas::paintSlots(QPainter &painter) const
{
    const auto &positions = m_scene.positions;
    const double s = scale();
    painter.save();
    // Collision discs first, under every slot: discs of diameter R_r overlap exactly when the
    // slots are closer than R_r.
    const double disc = 0.5 * m_scene.collisionRadius * s;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const bool bad = m_scene.badSlots.contains(static_cast<int>(i));
        painter.setPen(QPen(bad ? kBadColour : QColor(160, 180, 205), 1.0));
        painter.setBrush(bad ? QColor(197, 48, 48, 40) : QColor(43, 108, 176, 25));
        painter.drawEllipse(pixelOf(drawnPosition(i)), disc, disc);
    }
    if (m_dragging && m_pressed >= 0) { // where the dragged slot came from
        painter.setPen(QPen(QColor(120, 120, 120), 1.0, Qt::DotLine));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(pixelOf(positions[static_cast<std::size_t>(m_pressed)]), kSlotRadius, kSlotRadius);
    }

    QFont labelFont = font();
    labelFont.setBold(true);
    painter.setFont(labelFont);
    const QFontMetricsF metrics(labelFont);
    std::vector<bool> drawn(positions.size(), false);
    for (std::size_t i = 0; i < positions.size(); ++i) {
        if (drawn[i])
            continue;
        // Slots on top of each other in this view (the side view of a diamond) share one marker.
        const QPointF centre = pixelOf(drawnPosition(i));
        QStringList labels;
        bool bad = false, leader = false, anchor = false, selected = false;
        for (std::size_t j = i; j < positions.size(); ++j) {
            const QPointF d = pixelOf(drawnPosition(j)) - centre;
            if (drawn[j] || std::hypot(d.x(), d.y()) > 3.0)
                continue;
            drawn[j] = true;
            const int index = static_cast<int>(j);
            labels << slotNames::drone(m_scene.names, index);
            bad = bad || m_scene.badSlots.contains(index);
            leader = leader || (index == m_scene.leader && (m_scene.taxonomy == formation::Taxonomy::LeaderReferenced
                                                            || m_scene.taxonomy == formation::Taxonomy::FormationLeader));
            anchor = anchor || (m_scene.taxonomy == formation::Taxonomy::NeighbourReferenced
                                && std::find(m_scene.anchors.begin(), m_scene.anchors.end(), index) != m_scene.anchors.end());
            selected = selected || index == m_scene.selected;
        }
        const QString text = labels.join(QLatin1Char(','));
        const double halfWidth = std::max(kSlotRadius, 0.5 * metrics.horizontalAdvance(text) + 5.0);
        const QRectF body(centre.x() - halfWidth, centre.y() - kSlotRadius, 2.0 * halfWidth, 2.0 * kSlotRadius);
        if (anchor || selected) {
            painter.setPen(QPen(selected ? Qt::black : kAnchorColour, 2.5));
            painter.setBrush(Qt::NoBrush);
            painter.drawRoundedRect(body.adjusted(-4.0, -4.0, 4.0, 4.0), kSlotRadius + 4.0, kSlotRadius + 4.0);
        }
        painter.setPen(QPen(Qt::white, 1.5));
        painter.setBrush(bad ? kBadColour : (leader ? kLeaderColour : kSlotColour));
        painter.drawRoundedRect(body, kSlotRadius, kSlotRadius);
        painter.setPen(Qt::white);
        painter.drawText(body, Qt::AlignCenter, text);
        if (leader) {
            painter.setPen(kLeaderColour.darker(140));
            painter.drawText(QPointF(body.right() + 2.0, body.top()), tr("leader"));
        }
        if (anchor) {
            painter.setPen(kAnchorColour);
            painter.drawText(QPointF(body.right() + 5.0, body.top()), tr("anchor"));
        }
    }
    if (m_dragging && m_pressed >= 0) {
        const Eigen::Vector3d &p = m_dragWorld;
        const QString where = m_projection == Projection::Top
            ? QStringLiteral("x %1  y %2 m").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2)
            : QStringLiteral("x %1  z %2 m").arg(p.x(), 0, 'f', 2).arg(p.z(), 0, 'f', 2);
        painter.setFont(font());
        painter.setPen(Qt::black);
        painter.drawText(pixelOf(p) + QPointF(kSlotRadius + 4.0, kSlotRadius + 12.0), where);
    }
    painter.restore();
}

void FormationCanvas::paintFrame(QPainter &painter) const
{
    const QRectF plot = plotRect();
    painter.save();
    painter.setPen(QPen(QColor(120, 130, 140), 1.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(plot);

    // Tick labels every ~60 px, in metres.
    const double s = scale();
    const double step = tickStep(s, 60.0);
    const Eigen::Vector3d low = worldAt(plot.bottomLeft(), Eigen::Vector3d::Zero());
    const Eigen::Vector3d high = worldAt(plot.topRight(), Eigen::Vector3d::Zero());
    const QFontMetricsF metrics(font());
    painter.setPen(QColor(70, 80, 90));
    for (double u = std::ceil(horizontal(low) / step) * step; u <= horizontal(high) + 1e-9; u += step) {
        const double x = pixelOf(Eigen::Vector3d(u, 0.0, 0.0)).x();
        painter.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + 4.0));
        const QString label = tickLabel(u, step);
        painter.drawText(QPointF(x - 0.5 * metrics.horizontalAdvance(label), plot.bottom() + 4.0 + metrics.ascent()), label);
    }
    for (double v = std::ceil(vertical(low) / step) * step; v <= vertical(high) + 1e-9; v += step) {
        const Eigen::Vector3d point = m_projection == Projection::Top ? Eigen::Vector3d(0.0, v, 0.0) : Eigen::Vector3d(0.0, 0.0, v);
        const double y = pixelOf(point).y();
        painter.drawLine(QPointF(plot.left() - 4.0, y), QPointF(plot.left(), y));
        const QString label = tickLabel(v, step);
        painter.drawText(QPointF(plot.left() - 6.0 - metrics.horizontalAdvance(label), y + 0.35 * metrics.ascent()), label);
    }
    const QString vAxis = m_projection == Projection::Top ? tr("y [m]") : tr("z [m]");
    painter.drawText(QPointF(plot.right() - metrics.horizontalAdvance(tr("x [m]")) - 2.0, plot.bottom() - 4.0), tr("x [m]"));
    painter.drawText(QPointF(plot.left() + 4.0, plot.top() + metrics.ascent() + 2.0), vAxis);

    QFont titleFont = font();
    titleFont.setBold(true);
    painter.setFont(titleFont);
    painter.setPen(Qt::black);
    // The long title where it fits, the short one in a narrow view (the editor at 680 px).
    const QString title = m_projection == Projection::Top ? tr("Top view (x–y, from above)") : tr("Side view (x–z)");
    const QString shortTitle = m_projection == Projection::Top ? tr("Top view (x–y)") : title;
    const QFontMetricsF titleMetrics(titleFont);
    const double room = width() - plot.left() - 4.0;
    painter.drawText(QPointF(plot.left(), plot.top() - 8.0),
                     titleMetrics.horizontalAdvance(title) <= room ? title : titleMetrics.elidedText(shortTitle, Qt::ElideRight, room));
    painter.restore();
}

void FormationCanvas::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton) {
        QWidget::mousePressEvent(event);
        return;
    }
    m_pressed = slotAt(event->position());
    m_pressPixel = event->position();
    m_dragging = false;
    if (m_pressed >= 0)
        m_dragWorld = m_scene.positions[static_cast<std::size_t>(m_pressed)];
    event->accept();
}

void FormationCanvas::mouseMoveEvent(QMouseEvent *event)
{
    const QPointF pos = event->position();
    if (m_pressed >= 0 && m_dragEnabled) {
        const QPointF d = pos - m_pressPixel;
        if (!m_dragging && std::hypot(d.x(), d.y()) >= QApplication::startDragDistance())
            m_dragging = true;
        if (m_dragging) {
            const Eigen::Vector3d start = m_scene.positions[static_cast<std::size_t>(m_pressed)];
            // The slot follows the cursor by the pointer's displacement, so grabbing it off
            // centre does not make it jump.
            const Eigen::Vector3d moved = worldAt(pixelOf(start) + d, start);
            m_dragWorld = snapped(moved);
            setCursor(Qt::ClosedHandCursor);
            update();
        }
    } else if (m_pressed == -2 || m_pressed == -1) {
        setCursor(slotAt(pos) >= 0 ? (m_dragEnabled ? Qt::OpenHandCursor : Qt::PointingHandCursor) : Qt::ArrowCursor);
    }
    event->accept();
}

void FormationCanvas::mouseReleaseEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton || m_pressed == -2) {
        QWidget::mouseReleaseEvent(event);
        return;
    }
    const int pressed = m_pressed;
    const bool dragged = m_dragging;
    m_pressed = -2;
    m_dragging = false;
    setCursor(Qt::ArrowCursor);
    if (dragged)
        emit slotDragged(pressed, m_dragWorld);
    else if (pressed >= 0)
        emit slotClicked(pressed);
    else
        emit backgroundClicked();
    fitExtent();
    update();
    event->accept();
}

bool FormationCanvas::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip) {
        const auto *help = static_cast<QHelpEvent *>(event);
        const int index = slotAt(QPointF(help->pos()));
        if (index < 0) {
            QToolTip::hideText();
            event->ignore();
            return true;
        }
        const Eigen::Vector3d &p = m_scene.positions[static_cast<std::size_t>(index)];
        QToolTip::showText(help->globalPos(),
                           tr("slot %1 at (%2, %3, %4) m").arg(index).arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2).arg(p.z(), 0, 'f', 2),
                           this);
        return true;
    }
    return QWidget::event(event);
}

} // namespace swarm::ui

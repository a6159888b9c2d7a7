#include "scene/LabelPlacer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace swarm::ui {

namespace {

/// Gap in pixels between the marker's centre and the nearest edge of a label of the first ring:
/// clear of a 10 px marker and, sideways, of the 17 px reference diamond around it.
constexpr double kNearGap = 7.0;
/// Farther rings, each this many pixels out from the one before.
constexpr double kRingStep = 16.0;
constexpr int kRings = 4;

/// Directions in order of preference, up and right first as in cartography (Christensen et al.,
/// after Imhof): (dx, dy) in screen pixels, y down.
constexpr std::array<std::array<int, 2>, 8> kDirections = {
    {{1, -1}, {1, 0}, {-1, -1}, {1, 1}, {-1, 1}, {-1, 0}, {0, -1}, {0, 1}}};

double intersectionArea(const QRectF &a, const QRectF &b)
{
    const QRectF i = a.intersected(b);
    return i.isEmpty() ? 0.0 : i.width() * i.height();
}

/// How far a circle reaches into a box, as an area-like penalty (0 when apart).
double circleOverlap(const QRectF &box, QPointF centre, double radius)
{
    const double dx = std::max({box.left() - centre.x(), 0.0, centre.x() - box.right()});
    const double dy = std::max({box.top() - centre.y(), 0.0, centre.y() - box.bottom()});
    const double depth = radius - std::hypot(dx, dy);
    return depth > 0.0 ? depth * depth * 2.0 : 0.0;
}

} // namespace

double LabelPlacer::overlap(const QRectF &box) const
{
    // Covering another name is worst, then leaving the view (the label is clipped), then a mark.
    double cost = 0.0;
    for (const QRectF &p : m_placed)
        cost += 10.0 * intersectionArea(box, p);
    if (!m_bounds.contains(box))
        cost += 5.0 * (box.width() * box.height() - intersectionArea(box, m_bounds));
    for (const Mark &m : m_marks)
        cost += circleOverlap(box, m.centre, m.radius);
    return cost;
}

LabelPlacer::Placement LabelPlacer::place(QPointF anchor, QSizeF size)
{
    Placement best;
    double bestCost = std::numeric_limits<double>::infinity();
    for (int ring = 0; ring < kRings && bestCost > 0.0; ++ring) {
        const double gap = kNearGap + ring * kRingStep;
        // Diagonal candidates sit with a corner near the marker, a little closer vertically:
        // the text's own line spacing already leaves room above and below.
        for (const auto &[dx, dy] : kDirections) {
            QRectF box(QPointF(0.0, 0.0), size);
            const double gx = dy == 0 ? gap + 3.0 : gap;
            const double gy = dx == 0 ? gap : 0.6 * gap;
            box.moveCenter(anchor);
            if (dx > 0)
                box.moveLeft(anchor.x() + gx);
            else if (dx < 0)
                box.moveRight(anchor.x() - gx);
            if (dy > 0)
                box.moveTop(anchor.y() + gy);
            else if (dy < 0)
                box.moveBottom(anchor.y() - gy);
            const double cost = overlap(box);
            if (cost < bestCost) {
                bestCost = cost;
                best = {box, ring > 0};
                if (cost == 0.0)
                    break;
            }
        }
    }
    m_placed.push_back(best.box);
    return best;
}

} // namespace swarm::ui

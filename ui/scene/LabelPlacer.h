#pragma once

#include <QPointF>
#include <QRectF>
#include <QSizeF>

#include <vector>

namespace swarm::ui {

/// Places the names of the drones of one view so that they overlap neither each other nor the
/// markers, in pixels. Greedy point-feature labelling with candidate positions (Christensen,
/// Marks and Shieber, "An empirical study of algorithms for point-feature label placement",
/// ACM Transactions on Graphics 14(3), 1995): each label in turn takes the first of its
/// candidate boxes, in order of preference, that is free of the labels placed before it and of
/// every mark and inside the view; with none free, the one that overlaps least. The first ring
/// of candidates touches the marker; farther rings are for crowded swarms and get a leader line
/// back to the drone.
class LabelPlacer
{
public:
    struct Placement
    {
        QRectF box;
        bool leader = false; ///< placed away from its marker: draw a line back to it
    };

    /// `bounds`: the view's data area; labels must stay inside it.
    explicit LabelPlacer(QRectF bounds) : m_bounds(bounds) {}

    /// A round mark (a drone's marker, a reference diamond) labels should not cover.
    void addMark(QPointF centre, double radius) { m_marks.push_back({centre, radius}); }

    /// Places a label of `size` for the marker at `anchor`; later labels avoid it.
    Placement place(QPointF anchor, QSizeF size);

private:
    struct Mark
    {
        QPointF centre;
        double radius;
    };
    double overlap(const QRectF &box) const;

    QRectF m_bounds;
    std::vector<Mark> m_marks;
    std::vector<QRectF> m_placed;
};

} // namespace swarm::ui

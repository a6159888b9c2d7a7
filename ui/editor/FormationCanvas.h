#pragma once

#include "formation/InteractionGraph.h"
#include "formation/Taxonomy.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QStringList>
#include <QWidget>

#include <set>
#include <utility>
#include <vector>

namespace swarm::ui {

/// One orthographic view of a formation, painted with QPainter: the top view (x right, y up) or
/// the side view (x right, z up), metres at equal scale on both axes. It draws the grid, the
/// geofence, the slots with their collision discs, the leader or anchors and the interaction
/// graph, problems in red; it turns mouse gestures into slot drags and clicks and leaves what
/// they mean to the editor.
class FormationCanvas : public QWidget
{
    Q_OBJECT

public:
    enum class Projection { Top, Side };

    /// What to draw; positions in the world frame.
    struct Scene
    {
        std::vector<Eigen::Vector3d> positions;
        formation::Taxonomy taxonomy = formation::Taxonomy::VirtualStructure;
        int leader = 0;
        std::vector<int> anchors;
        std::vector<formation::GraphEdge> edges;
        bool directed = true;
        std::set<int> badSlots;
        std::set<std::pair<int, int>> badEdges;
        Eigen::AlignedBox3d geofence{Eigen::Vector3d(-3.0, -3.0, -0.1), Eigen::Vector3d(3.0, 3.0, 2.5)};
        /// The mission's R_r, m: drawn as discs of diameter R_r, which touch when two slots are R_r apart.
        double collisionRadius = 0.3;
        QStringList names; ///< the drone drawn at slot i (SlotNames.h)
        double gridSize = 0.1;         ///< m
        bool snap = true;
        int selected = -1;             ///< the first slot of an edge being made
        /// Show the whole geofence; otherwise the view fits the slots (and the ground in the
        /// side view), which is the scale slots are edited at.
        bool wholeGeofence = false;
    };

    explicit FormationCanvas(Projection projection, QWidget *parent = nullptr);

    void setScene(Scene scene);
    const Scene &scene() const { return m_scene; }
    Projection projection() const { return m_projection; }
    /// Drags move slots; otherwise a press and release on a slot is a click.
    void setDragEnabled(bool enabled) { m_dragEnabled = enabled; }

    /// Where a world point is drawn, in widget pixels.
    QPointF pixelOf(const Eigen::Vector3d &world) const;
    /// The world point under a pixel; the axis this view does not show is taken from `hidden`.
    Eigen::Vector3d worldAt(const QPointF &pixel, const Eigen::Vector3d &hidden) const;
    /// The topmost slot drawn under the pixel, or -1.
    int slotAt(const QPointF &pixel) const;
    /// `world` with the two axes this view shows rounded to the grid, when snapping is on.
    Eigen::Vector3d snapped(const Eigen::Vector3d &world) const;

    /// Small enough for the editor at 680 x 420 px (docs/gui.md): the views shrink, the actions stay.
    QSize minimumSizeHint() const override { return {150, 120}; }
    QSize sizeHint() const override { return {640, m_projection == Projection::Top ? 480 : 240}; }

signals:
    /// A slot was dragged and released at `world` (already snapped).
    void slotDragged(int index, const Eigen::Vector3d &world);
    void slotClicked(int index);
    void backgroundClicked();

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    bool event(QEvent *event) override;

private:
    /// The world rectangle (horizontal u = x, vertical v = y or z) shown, and its scale.
    struct Extent
    {
        double minU = -1.0, maxU = 1.0, minV = -1.0, maxV = 1.0;
    };

    double horizontal(const Eigen::Vector3d &p) const { return p.x(); }
    double vertical(const Eigen::Vector3d &p) const { return m_projection == Projection::Top ? p.y() : p.z(); }
    void fitExtent();
    QRectF plotRect() const;
    double scale() const;
    /// Slot i as drawn: the drag preview replaces the dragged slot.
    Eigen::Vector3d drawnPosition(std::size_t i) const;

    void paintGrid(QPainter &painter) const;
    void paintGeofence(QPainter &painter) const;
    void paintLinks(QPainter &painter) const;
    void paintSlots(QPainter &painter) const;
    void paintFrame(QPainter &painter) const;

    Projection m_projection;
    Scene m_scene;
    Extent m_extent;
    bool m_dragEnabled = true;
    int m_pressed = -1;     ///< slot under the press, -1 for the background, -2 when no press
    QPointF m_pressPixel;
    bool m_dragging = false;
    Eigen::Vector3d m_dragWorld = Eigen::Vector3d::Zero();
};

} // namespace swarm::ui

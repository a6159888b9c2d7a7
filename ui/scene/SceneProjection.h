#pragma once

#include "scene/SceneLabels.h"
#include "scene/ScenePlane.h"

#include <Eigen/Geometry>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QVector>
#include <qcustomplot.h>

#include <optional>
#include <vector>

namespace swarm::ui {

class SceneModel;

/// One orthographic view of the scene in its own axis rect: from above (x right, y up) or from
/// the side (x right, z up, looking along +y). It owns the plottables and items of that rect and
/// moves them to the model's state on update(); it never replots (SceneView queues one replot
/// for both views).
///
/// The read-back accessors report what is drawn, taken from the plottables and items
/// themselves, so a test checks the picture rather than the model.
class SceneProjection
{
public:
    using Plane = ScenePlane;

    /// Layers (created by SceneView): `backLayer` under the markers for fence, trails, edges
    /// and collision circles; `labelLayer` above them for the names and their leader lines.
    SceneProjection(QCustomPlot &plot, QCPAxisRect *rect, Plane plane, const QString &backLayer,
                    const QString &labelLayer);

    Plane plane() const { return m_plane; }
    QCPAxisRect *rect() const { return m_rect; }
    /// (x, y) seen from above, (x, z) from the side.
    QPointF project(const Eigen::Vector3d &p) const;

    void update(const SceneModel &model);
    /// Places the names apart from each other and from the markers in the rect's current
    /// ranges: call once they are final for the frame (SceneView does, after the layout pass).
    void placeLabels();

    int droneCount() const { return static_cast<int>(m_drones.size()); }
    std::optional<QPointF> dronePoint(int i) const;
    std::optional<QPointF> referencePoint(int i) const;
    int trailSize(int i) const;
    QString labelText(int i) const;
    const SceneLabels &labels() const { return m_labels; }
    /// The collision circle's bounding square (its radius is the collision radius R_r).
    std::optional<QRectF> collisionCircle(int i) const;
    QRectF geofence() const;
    int edgeCount() const; ///< edges drawn (visible)
    bool edgesHaveArrows() const;
    std::optional<QPointF> centroid() const;
    std::vector<QPointF> formationSlots() const;

private:
    struct DroneMarks
    {
        QCPCurve *trail = nullptr;
        QCPItemEllipse *circle = nullptr;
        QCPGraph *reference = nullptr;
        QCPGraph *marker = nullptr;
        int styledState = -1; ///< flight state the marker was last styled for
    };

    void ensureDrones(int count);
    void updateDrone(const SceneModel &model, int i);
    void updateEdges(const SceneModel &model);
    QCPItemLine *edgeItem(std::size_t k);
    static std::optional<QPointF> onlyPoint(const QCPGraph *graph);

    QCustomPlot &m_plot;
    QCPAxisRect *m_rect;
    Plane m_plane;
    QString m_backLayer;
    QCPItemRect *m_fence = nullptr;
    QCPGraph *m_formationSlots = nullptr;
    QCPGraph *m_centroid = nullptr;
    std::vector<DroneMarks> m_drones;
    SceneLabels m_labels;
    std::vector<QCPItemLine *> m_edges; ///< a pool: grown on demand, extra lines hidden
    QVector<QCPCurveData> m_trailBuffer; ///< reused so a trail update does not allocate
};

} // namespace swarm::ui

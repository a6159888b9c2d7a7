#pragma once

#include "engine/EngineSnapshot.h"
#include "formation/FormationSpec.h"
#include "scene/SceneLayout.h"
#include "scene/SceneModel.h"
#include "scene/SceneProjection.h"
#include "scene/SceneViewport.h"

#include <Eigen/Geometry>
#include <QStringList>
#include <QWidget>

#include <memory>

class QCustomPlot;

namespace swarm::ui {

class SceneLegend;
class SceneNavigator;

/// The live scene of the main window (issue 5, "Scene view"): the swarm from above (x-y) and
/// from the side (x-z) in metres, equal aspect, with each drone (filled by flight state, ringed
/// and named in its own colour), its reference, its collision circle, its trail over the last
/// 10 s, the geofence, the formation's slots, the centroid of the references and, for
/// neighbour-referenced formations, the interaction graph.
///
/// The operator zooms with the wheel about the cursor and pans by dragging (SceneNavigator);
/// "Fit swarm" (F) and "Fit geofence" (G) frame the drones or the fence. The first data of a
/// session frame the swarm. While the view is fitted (until the operator zooms or pans) it
/// grows to keep every drone in sight.
///
/// The main window calls setSnapshot at its 30 Hz snapshot rate on the GUI thread. Each call
/// moves a few dozen plottables and items and queues one replot (rpQueuedReplot), with
/// antialiasing off for plottables (QCustomPlot's "Performance improvement" documentation page).
class SceneView : public QWidget
{
    Q_OBJECT

public:
    explicit SceneView(QWidget *parent = nullptr);
    ~SceneView() override;

    void setSnapshot(const swarm::engine::EngineSnapshot &snapshot);
    void setFormation(const swarm::formation::FormationSpec &spec);
    /// A new session's geofence: the view shows it until the first data frame the swarm.
    void setGeofence(const Eigen::AlignedBox3d &box);
    /// R_r of the formation controller (FormationProblemSettings::collisionRadius): the radius
    /// of each drone's collision circle.
    void setCollisionRadius(double metres);
    void setDroneNames(const QStringList &names);

    /// Frames the drones, their references and the slots, from the floor up (F).
    void fitSwarm();
    /// Frames the geofence and any drone outside it (G).
    void fitGeofence();

    // What is shown, for tests and the main window's status line.
    const SceneModel &model() const { return m_model; }
    const SceneProjection &topView() const { return *m_top; }
    const SceneProjection &sideView() const { return *m_side; }
    SceneLayout::Arrangement arrangement() const { return m_layout->arrangement(); }
    const SceneViewport &viewport() const { return m_viewport; }
    QStringList legendEntries() const;
    QCustomPlot *plot() const { return m_plot; }

    QSize sizeHint() const override { return {560, 620}; }

private:
    void refresh();
    void fit(const Eigen::AlignedBox3d &box);
    void keepDronesInSight();

    SceneModel m_model;
    QCustomPlot *m_plot;
    std::unique_ptr<SceneProjection> m_top;
    std::unique_ptr<SceneProjection> m_side;
    std::unique_ptr<SceneLegend> m_legend;
    std::unique_ptr<SceneLayout> m_layout;
    SceneViewport m_viewport;
    bool m_fitOnData = true; ///< the next snapshot with a located drone frames the swarm
};

} // namespace swarm::ui

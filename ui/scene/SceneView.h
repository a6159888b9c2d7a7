#pragma once

#include "engine/EngineSnapshot.h"
#include "formation/FormationSpec.h"
#include "scene/SceneLayout.h"
#include "scene/SceneModel.h"
#include "scene/SceneProjection.h"

#include <Eigen/Geometry>
#include <QStringList>
#include <QWidget>

#include <memory>

class QCustomPlot;

namespace swarm::ui {

class SceneLegend;

/// The live scene of the main window (issue 5, "Scene view"): the swarm from above (x-y) and
/// from the side (x-z) in metres, equal aspect, with each drone (filled by flight state, ringed
/// and named in its own colour), its reference, a collision circle, its trail over the last
/// 10 s, the geofence, the formation's hover slots, the centroid of the references and, for
/// neighbour-referenced formations, the interaction graph.
///
/// The main window calls setSnapshot at its 30 Hz snapshot rate on the GUI thread. Each call
/// moves a few dozen plottables and items and queues one replot (rpQueuedReplot), with
/// antialiasing off for plottables: qt-codebase-style.md §5, "Keep drawing cheap".
class SceneView : public QWidget
{
    Q_OBJECT

public:
    explicit SceneView(QWidget *parent = nullptr);
    ~SceneView() override;

    void setSnapshot(const swarm::engine::EngineSnapshot &snapshot);
    void setFormation(const swarm::formation::FormationSpec &spec);
    void setGeofence(const Eigen::AlignedBox3d &box);
    /// R_r of the formation controller (FormationProblemSettings::collisionRadius): the
    /// diameter of each drone's collision circle.
    void setCollisionRadius(double metres);
    void setDroneNames(const QStringList &names);

    // What is shown, for tests and the main window's status line.
    const SceneModel &model() const { return m_model; }
    const SceneProjection &topView() const { return *m_top; }
    const SceneProjection &sideView() const { return *m_side; }
    SceneLayout::Arrangement arrangement() const { return m_layout->arrangement(); }
    /// The area the views show (at least; the wider view shows more): the geofence, grown to
    /// take in anything that flies outside it.
    const Eigen::AlignedBox3d &viewBox() const { return m_viewBox; }
    QStringList legendEntries() const;
    QCustomPlot *plot() const { return m_plot; }

    QSize sizeHint() const override { return {560, 620}; }
    QSize minimumSizeHint() const override { return {260, 300}; }

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    void refresh();
    void resetViewBox();
    bool growViewBox();

    SceneModel m_model;
    QCustomPlot *m_plot;
    std::unique_ptr<SceneProjection> m_top;
    std::unique_ptr<SceneProjection> m_side;
    std::unique_ptr<SceneLegend> m_legend;
    std::unique_ptr<SceneLayout> m_layout;
    Eigen::AlignedBox3d m_viewBox;
};

} // namespace swarm::ui

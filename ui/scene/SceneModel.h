#pragma once

#include "engine/EngineSnapshot.h"
#include "formation/FormationSpec.h"
#include "scene/TrailBuffer.h"

#include <Eigen/Geometry>
#include <QStringList>

#include <optional>
#include <vector>

namespace swarm::ui {

/// One drone as the scene draws it.
struct SceneDrone
{
    QString name;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d reference = Eigen::Vector3d::Zero();
    engine::FlightState state = engine::FlightState::Idle;
    bool located = false; ///< the engine has seen it in mocap at least once (else nothing to draw)
    bool tracked = false; ///< its pose is current (within the mocap timeout)
    bool leader = false;  ///< the leader of a leader-referenced or formation-leader formation
};

/// What the scene shows, computed from the snapshots and the formation without any drawing, so
/// the geometry is testable on its own: drones, trails, the formation's slots, the centroid of
/// the references (the virtual leader of a virtual structure) and the interaction-graph edges.
class SceneModel
{
public:
    void setDroneNames(const QStringList &names);
    void setFormation(const formation::FormationSpec &spec);
    void setGeofence(const Eigen::AlignedBox3d &box) { m_geofence = box; }
    void setCollisionRadius(double metres) { m_collisionRadius = metres; }

    /// Takes the latest tick; the trails sample it (TrailBuffer thins fast callers).
    void update(const engine::EngineSnapshot &snapshot);

    int droneCount() const { return static_cast<int>(m_drones.size()); }
    const SceneDrone &drone(int i) const { return m_drones[static_cast<std::size_t>(i)]; }
    const TrailBuffer &trail(int i) const { return m_trails[static_cast<std::size_t>(i)]; }

    /// Where the formation's slots are now. For the drones the formation controller flies, each
    /// one's reference: the target the engine gives it in the formation at this tick, which
    /// moves with the formation's reference point (jogs, waypoints, trajectories) and takes the
    /// new slots at a change of formation (docs/engine.md). While no drone flies in formation,
    /// the shape's hover layout (Shape::slotPositions for droneCount() drones), where
    /// go-to-formation takes the swarm; empty then without a formation or when it does not fit
    /// that many drones.
    const std::vector<Eigen::Vector3d> &formationSlots() const { return m_formationSlots; }
    /// Mean of the references of the located drones; nothing when none is located.
    std::optional<Eigen::Vector3d> centroid() const;
    /// The interaction graph's edges for the taxonomies that fly by it (neighbour-referenced,
    /// formation leader); empty otherwise. Edges to drones the snapshot lacks are left out.
    std::vector<formation::GraphEdge> edges() const;
    bool edgesDirected() const { return m_spec && m_spec->graph.isDirected(); }
    const std::optional<formation::FormationSpec> &formation() const { return m_spec; }

    const Eigen::AlignedBox3d &geofence() const { return m_geofence; }
    double collisionRadius() const { return m_collisionRadius; }
    /// Everything drawn of the swarm (drones, references, slots) in one box; empty (isEmpty())
    /// before a drone is located and without slots.
    Eigen::AlignedBox3d swarmBox() const;
    /// Whether any drone is located: the scene has something to show.
    bool anyLocated() const;

private:
    void resize(std::size_t count);
    void updateHoverSlots();
    void updateFormationSlots();
    void updateLeader();

    QStringList m_names;
    std::vector<SceneDrone> m_drones;
    std::vector<TrailBuffer> m_trails;
    std::optional<formation::FormationSpec> m_spec;
    std::vector<Eigen::Vector3d> m_hoverSlots; ///< the shape's layout at its reference point
    std::vector<Eigen::Vector3d> m_formationSlots;
    Eigen::AlignedBox3d m_geofence{Eigen::Vector3d(-3.0, -3.0, -0.1), Eigen::Vector3d(3.0, 3.0, 2.5)};
    double m_collisionRadius = 0.3; ///< R_r, FormationProblemSettings' default
};

} // namespace swarm::ui

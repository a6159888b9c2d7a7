#include "scene/SceneModel.h"

#include "style/DroneStyle.h"

#include <algorithm>

namespace swarm::ui {

void SceneModel::setDroneNames(const QStringList &names)
{
    m_names = names;
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        const auto k = static_cast<qsizetype>(i);
        m_drones[i].name = k < m_names.size() ? m_names[k] : fallbackDroneName(static_cast<int>(i));
    }
}

void SceneModel::setFormation(const formation::FormationSpec &spec)
{
    m_spec = spec;
    updateHoverSlots();
    updateLeader();
}

void SceneModel::update(const engine::EngineSnapshot &snapshot)
{
    if (snapshot.drones.size() != m_drones.size())
        resize(snapshot.drones.size());
    for (std::size_t i = 0; i < snapshot.drones.size(); ++i) {
        const engine::DroneSample &s = snapshot.drones[i];
        SceneDrone &d = m_drones[i];
        d.position = s.estimate.position;
        d.reference = s.referencePosition;
        d.state = s.state;
        d.located = s.estimate.valid;
        d.tracked = s.tracked;
        // An untracked drone's estimate is frozen at its last pose: a trail there would claim
        // it hovers.
        if (d.located && d.tracked)
            m_trails[i].append(snapshot.timing.t, d.position);
    }
    updateFormationSlots();
}

std::optional<Eigen::Vector3d> SceneModel::centroid() const
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (const SceneDrone &d : m_drones) {
        if (!d.located)
            continue;
        sum += d.reference;
        ++n;
    }
    if (n == 0)
        return std::nullopt;
    return Eigen::Vector3d(sum / n);
}

std::vector<formation::GraphEdge> SceneModel::edges() const
{
    using formation::Taxonomy;
    std::vector<formation::GraphEdge> out;
    if (!m_spec || (m_spec->taxonomy != Taxonomy::NeighbourReferenced && m_spec->taxonomy != Taxonomy::FormationLeader))
        return out;
    for (const formation::GraphEdge &e : m_spec->graph.edges()) {
        if (e.from < droneCount() && e.to < droneCount())
            out.push_back(e);
    }
    return out;
}

Eigen::AlignedBox3d SceneModel::swarmBox() const
{
    Eigen::AlignedBox3d box; // empty
    for (const SceneDrone &d : m_drones) {
        if (!d.located)
            continue;
        box.extend(d.position);
        box.extend(d.reference);
    }
    for (const Eigen::Vector3d &p : m_formationSlots)
        box.extend(p);
    return box;
}

bool SceneModel::anyLocated() const
{
    return std::any_of(m_drones.begin(), m_drones.end(), [](const SceneDrone &d) { return d.located; });
}

void SceneModel::resize(std::size_t count)
{
    m_drones.resize(count);
    m_trails.resize(count);
    setDroneNames(m_names);
    updateHoverSlots();
    updateLeader();
}

void SceneModel::updateFormationSlots()
{
    m_formationSlots.clear();
    for (const SceneDrone &d : m_drones) {
        if (d.located && d.state == engine::FlightState::InFormation)
            m_formationSlots.push_back(d.reference);
    }
    if (m_formationSlots.empty())
        m_formationSlots = m_hoverSlots;
}

void SceneModel::updateHoverSlots()
{
    m_hoverSlots.clear();
    if (m_spec && !m_drones.empty()) {
        auto positions = m_spec->shape.slotPositions(droneCount());
        if (positions.ok())
            m_hoverSlots = std::move(positions).value();
    }
    updateFormationSlots();
}

void SceneModel::updateLeader()
{
    using formation::Taxonomy;
    const bool led = m_spec && (m_spec->taxonomy == Taxonomy::LeaderReferenced || m_spec->taxonomy == Taxonomy::FormationLeader);
    for (int i = 0; i < droneCount(); ++i)
        m_drones[static_cast<std::size_t>(i)].leader = led && i == m_spec->leader;
}

} // namespace swarm::ui

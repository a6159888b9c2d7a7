#include "formation/NeighbourReferenced.h"

#include "formation/FormationValidator.h"
#include "formation/Yaw.h"

#include <cassert>
#include <utility>

namespace swarm::formation {

Result<NeighbourReferenced> NeighbourReferenced::create(std::vector<Eigen::Vector3d> offsets,
                                                        const InteractionGraph &graph,
                                                        std::vector<int> anchors,
                                                        const QString &context)
{
    if (Status status = FormationValidator::checkOffsets(offsets, context); !status)
        return status.error();
    if (Status status = FormationValidator::checkFollowGraph(
            graph, anchors, static_cast<int>(offsets.size()), context);
        !status)
        return status.error();
    return NeighbourReferenced(std::move(offsets), graph, anchors);
}

NeighbourReferenced::NeighbourReferenced(std::vector<Eigen::Vector3d> offsets,
                                         const InteractionGraph &graph,
                                         const std::vector<int> &anchors)
    : m_offsets(std::move(offsets))
{
    const std::size_t n = m_offsets.size();
    std::vector<std::vector<Neighbour>> lists(n);
    for (const GraphEdge &edge : graph.edges()) {
        lists[static_cast<std::size_t>(edge.from)].push_back({edge.to, edge.weight});
        if (!graph.isDirected())
            lists[static_cast<std::size_t>(edge.to)].push_back({edge.from, edge.weight});
    }
    m_missionWeight.assign(n, 0.0);
    for (const int anchor : anchors)
        m_missionWeight[static_cast<std::size_t>(anchor)] = 1.0;
    m_first.reserve(n + 1);
    m_totalWeight.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        m_first.push_back(m_neighbours.size());
        double total = m_missionWeight[i];
        for (const Neighbour &neighbour : lists[i]) {
            m_neighbours.push_back(neighbour);
            total += neighbour.weight;
        }
        assert(total > 0.0); // checkFollowGraph: everybody follows somebody or the mission
        m_totalWeight.push_back(total);
    }
    m_first.push_back(m_neighbours.size());
}

void NeighbourReferenced::references(SwarmState swarm, const MissionReference &mission,
                                     std::span<SlotReference> out) const
{
    assert(swarm.size() == m_offsets.size() && out.size() == m_offsets.size());
    const YawRotation heading(mission.yaw);
    for (std::size_t i = 0; i < m_offsets.size(); ++i) {
        Eigen::Vector3d position = Eigen::Vector3d::Zero();
        Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
        if (m_missionWeight[i] > 0.0) {
            const Eigen::Vector3d slot = heading.apply(m_offsets[i]);
            position += m_missionWeight[i] * (mission.position + slot);
            velocity += m_missionWeight[i]
                        * (mission.velocity + YawRotation::turnVelocity(mission.yawRate, slot));
        }
        for (std::size_t k = m_first[i]; k < m_first[i + 1]; ++k) {
            const Neighbour &neighbour = m_neighbours[k];
            const auto j = static_cast<std::size_t>(neighbour.drone);
            const Eigen::Vector3d relative = heading.apply(m_offsets[i] - m_offsets[j]);
            position += neighbour.weight * (swarm[j].position + relative);
            velocity +=
                neighbour.weight
                * (swarm[j].velocity + YawRotation::turnVelocity(mission.yawRate, relative));
        }
        out[i] = {position / m_totalWeight[i], velocity / m_totalWeight[i]};
    }
}

} // namespace swarm::formation

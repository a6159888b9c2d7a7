#pragma once

#include "formation/InteractionGraph.h"
#include "formation/NeighbourReferenced.h"
#include "formation/ReferenceGenerator.h"
#include "util/Result.h"

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace swarm::formation {

/// Neighbour-referenced formation with a formation leader (thesis §4.1, fig. 6c, after [12]): the
/// leader "has no leader in the formation". It alone tracks the mission reference, flying its own
/// slot around the mission point (p_L = p_m + R(psi) o_L, as in LeaderReferenced); every other drone follows its
/// neighbours through the interaction graph exactly as in NeighbourReferenced, and the graph must lead every drone's
/// chain of neighbours to the leader. Edges out of the leader are ignored, so an undirected graph may be given: the
/// leader's neighbours follow it, it follows nobody.
///
/// How it differs from LeaderReferenced (fig. 6a): there the leader is the one reference of the
/// whole group, every follower tracks the leader's measured state directly (a star graph). Here
/// only the leader's graph neighbours see it; the others see it through chains of neighbours,
/// which needs the least sensing range but lets errors accumulate down the chain. With the star
/// graph (InteractionGraph::star) the two give the same references.
class FormationLeader final : public ReferenceGenerator
{
public:
    /// offsets: one per drone, relative to the formation's reference point.
    static Result<FormationLeader> create(std::vector<Eigen::Vector3d> offsets,
                                          const InteractionGraph &graph, int leader,
                                          const QString &context = QStringLiteral("formation"));

    Taxonomy taxonomy() const override { return Taxonomy::FormationLeader; }
    int droneCount() const override { return m_followers.droneCount(); }
    int leader() const { return m_leader; }

    void references(SwarmState swarm, const MissionReference &mission,
                    std::span<SlotReference> out) const override
    {
        m_followers.references(swarm, mission, out);
    }

private:
    FormationLeader(NeighbourReferenced followers, int leader)
        : m_followers(std::move(followers)), m_leader(leader)
    {
    }

    NeighbourReferenced m_followers; ///< the leader as the only anchor, with no neighbours
    int m_leader = 0;
};

} // namespace swarm::formation

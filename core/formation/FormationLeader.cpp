#include "formation/FormationLeader.h"

#include "formation/FormationValidator.h"

#include <utility>

namespace swarm::formation {

Result<FormationLeader> FormationLeader::create(std::vector<Eigen::Vector3d> offsets,
                                                const InteractionGraph &graph, int leader,
                                                const QString &context)
{
    if (Status status = FormationValidator::checkOffsets(offsets, context); !status)
        return status.error();
    const int count = static_cast<int>(offsets.size());
    if (Status status = FormationValidator::checkLeader(leader, count, context); !status)
        return status.error();
    if (graph.nodeCount() != count) {
        return makeError(context + QStringLiteral(".graph"),
                         QStringLiteral("has %1 nodes but the swarm has %2 drones")
                             .arg(graph.nodeCount())
                             .arg(count));
    }

    // The offsets stay relative to the formation's reference point: the leader, the one anchor,
    // tracks its own slot around the mission point (see LeaderReferenced.h for why).
    // Follow edges with the leader's own removed: it has no leader in the formation.
    std::vector<GraphEdge> follow;
    for (const GraphEdge &edge : graph.edges()) {
        if (edge.from != leader)
            follow.push_back(edge);
        if (!graph.isDirected() && edge.to != leader)
            follow.push_back({edge.to, edge.from, edge.weight});
    }
    Result<NeighbourReferenced> followers = NeighbourReferenced::create(
        std::move(offsets), InteractionGraph(count, true, std::move(follow)), {leader}, context);
    if (!followers)
        return followers.error();
    return FormationLeader(std::move(followers).value(), leader);
}

} // namespace swarm::formation

#include "formation/MemberSpec.h"

#include <algorithm>
#include <set>
#include <utility>

namespace swarm::formation {

namespace {

using EdgeSet = std::set<std::pair<int, int>>; ///< (from, to) in drone indices

/// Removes `gone` from the edges, bridging it (see specForMembers). Undirected edges are kept
/// with from < to.
void bridge(std::vector<GraphEdge> &edges, int gone, bool directed)
{
    std::vector<GraphEdge> followers, followed, kept;
    for (const GraphEdge &e : edges) {
        if (e.from == gone)
            followed.push_back(e);
        else if (e.to == gone)
            followers.push_back(e);
        else
            kept.push_back(e);
    }
    EdgeSet present;
    for (const GraphEdge &e : kept)
        present.insert({e.from, e.to});
    const auto add = [&](int from, int to, double weight) {
        if (from == to)
            return;
        if (!directed && from > to)
            std::swap(from, to);
        if (present.insert({from, to}).second)
            kept.push_back({from, to, weight});
    };
    if (directed) {
        for (const GraphEdge &a : followers) {
            for (const GraphEdge &b : followed)
                add(a.from, b.to, a.weight);
        }
    } else {
        std::vector<GraphEdge> touching = followers;
        touching.insert(touching.end(), followed.begin(), followed.end());
        const auto other = [gone](const GraphEdge &e) { return e.from == gone ? e.to : e.from; };
        for (std::size_t i = 0; i < touching.size(); ++i) {
            for (std::size_t j = i + 1; j < touching.size(); ++j)
                add(other(touching[i]), other(touching[j]), std::min(touching[i].weight, touching[j].weight));
        }
    }
    edges = std::move(kept);
}

} // namespace

Result<FormationSpec> specForMembers(const FormationSpec &spec, std::span<const int> members, int droneCount, bool promote,
    const QString &context)
{
    std::vector<int> memberOf(static_cast<std::size_t>(droneCount), -1);
    for (std::size_t k = 0; k < members.size(); ++k) {
        const int drone = members[k];
        if (drone < 0 || drone >= droneCount || memberOf[static_cast<std::size_t>(drone)] >= 0)
            return makeError(context + QStringLiteral(".members"), QStringLiteral("drone %1 is not a drone of the swarm or is listed twice").arg(drone));
        memberOf[static_cast<std::size_t>(drone)] = static_cast<int>(k);
    }
    FormationSpec out = spec;
    const auto nextMember = [&](int after) {
        for (int step = 1; step <= droneCount; ++step) {
            const int drone = (after + step) % droneCount;
            if (memberOf[static_cast<std::size_t>(drone)] >= 0)
                return drone;
        }
        return -1;
    };
    const bool hasLeader = spec.taxonomy == Taxonomy::LeaderReferenced || spec.taxonomy == Taxonomy::FormationLeader;
    const bool hasGraph = spec.taxonomy == Taxonomy::NeighbourReferenced || spec.taxonomy == Taxonomy::FormationLeader;
    int leader = spec.leader;
    if (hasLeader) {
        if (leader < 0 || leader >= droneCount)
            return makeError(context + QStringLiteral(".leader"), QStringLiteral("drone %1 is not a drone of the swarm").arg(leader));
        if (memberOf[static_cast<std::size_t>(leader)] < 0) {
            if (!promote)
                return makeError(context + QStringLiteral(".leader"),
                    QStringLiteral("the leader, drone %1, left the formation and no other drone is to lead it").arg(leader));
            leader = nextMember(leader);
        }
        out.leader = memberOf[static_cast<std::size_t>(leader)];
    }
    if (!hasGraph)
        return out;
    if (spec.graph.nodeCount() != droneCount)
        return makeError(context + QStringLiteral(".graph"),
            QStringLiteral("has %1 nodes but the swarm has %2 drones").arg(spec.graph.nodeCount()).arg(droneCount));

    std::vector<GraphEdge> edges = spec.graph.edges();
    for (int drone = 0; drone < droneCount; ++drone) {
        if (memberOf[static_cast<std::size_t>(drone)] < 0)
            bridge(edges, drone, spec.graph.isDirected());
    }
    for (GraphEdge &e : edges) {
        e.from = memberOf[static_cast<std::size_t>(e.from)];
        e.to = memberOf[static_cast<std::size_t>(e.to)];
    }
    const int n = static_cast<int>(members.size());
    std::vector<int> anchors;
    for (int a : spec.anchors) {
        if (a >= 0 && a < droneCount && memberOf[static_cast<std::size_t>(a)] >= 0)
            anchors.push_back(memberOf[static_cast<std::size_t>(a)]);
    }
    if (spec.taxonomy == Taxonomy::NeighbourReferenced) {
        // Members whose chain to the mission reference ran through a drone that left.
        const std::vector<int> cut = InteractionGraph(n, spec.graph.isDirected(), edges).nodesNotReaching(anchors);
        if (!cut.empty() && !promote)
            return makeError(context + QStringLiteral(".anchors"),
                QStringLiteral("%1 of the formation's drones lost their chain to the mission reference and no other drone is to lead them")
                    .arg(cut.size()));
        anchors.insert(anchors.end(), cut.begin(), cut.end());
        std::sort(anchors.begin(), anchors.end());
    } else {
        // Formation leader: whoever cannot reach the (new) leader follows it directly.
        const InteractionGraph graph(n, spec.graph.isDirected(), edges);
        const std::vector<int> cut = graph.nodesNotReaching({out.leader});
        for (int m : cut) {
            if (m != out.leader)
                edges.push_back(spec.graph.isDirected() ? GraphEdge{m, out.leader, 1.0}
                                                        : GraphEdge{std::min(m, out.leader), std::max(m, out.leader), 1.0});
        }
    }
    out.anchors = std::move(anchors);
    Result<InteractionGraph> graph = InteractionGraph::create(n, spec.graph.isDirected(), std::move(edges), context + QStringLiteral(".graph"));
    if (!graph)
        return graph.error();
    out.graph = std::move(graph).value();
    return out;
}

} // namespace swarm::formation

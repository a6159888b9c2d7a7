#include "editor/FormationDraft.h"

#include "formation/ShapeLayout.h"
#include "formation/Yaw.h"

#include <algorithm>
#include <set>
#include <utility>

namespace swarm::ui {

using formation::GraphEdge;
using formation::InteractionGraph;
using formation::ShapeKind;
using formation::Taxonomy;

std::optional<std::vector<Eigen::Vector3d>> FormationDraft::slotPositions() const
{
    auto positions = spec.shape.slotPositions(droneCount);
    if (!positions)
        return std::nullopt;
    return std::move(positions).value();
}

bool usesLeader(Taxonomy taxonomy)
{
    return taxonomy == Taxonomy::LeaderReferenced || taxonomy == Taxonomy::FormationLeader;
}

bool usesGraph(Taxonomy taxonomy)
{
    return taxonomy == Taxonomy::NeighbourReferenced || taxonomy == Taxonomy::FormationLeader;
}

namespace {

/// A graph over `nodeCount` drones from edges that may have gone stale after a renumbering:
/// edges leaving the range, self-loops and repeats are dropped rather than asserted, because
/// they are the expected result of removing a drone.
InteractionGraph rebuiltGraph(int nodeCount, bool directed, const std::vector<GraphEdge> &edges)
{
    std::set<std::pair<int, int>> seen;
    std::vector<GraphEdge> kept;
    for (const GraphEdge &edge : edges) {
        if (edge.from < 0 || edge.to < 0 || edge.from >= nodeCount || edge.to >= nodeCount || edge.from == edge.to)
            continue;
        const std::pair<int, int> key = directed ? std::pair{edge.from, edge.to}
                                                 : std::pair{std::min(edge.from, edge.to), std::max(edge.from, edge.to)};
        if (!seen.insert(key).second)
            continue;
        kept.push_back(edge);
    }
    return InteractionGraph(nodeCount, directed, std::move(kept));
}

/// Keeps the taxonomy's references (graph size, leader, anchors) consistent with the count.
void fitReferences(FormationDraft &draft)
{
    formation::FormationSpec &spec = draft.spec;
    const int n = draft.droneCount;
    spec.graph = rebuiltGraph(n, spec.graph.isDirected() || spec.graph.nodeCount() == 0, spec.graph.edges());
    if (spec.leader < 0 || spec.leader >= n)
        spec.leader = 0;
    std::erase_if(spec.anchors, [n](int a) { return a < 0 || a >= n; });
    if (spec.taxonomy == Taxonomy::NeighbourReferenced && spec.anchors.empty())
        spec.anchors.push_back(0);
}

/// The smallest step that keeps a new slot clear of its neighbours.
double clearance(const formation::FormationSpec &spec)
{
    return std::max({spec.shape.spacing, spec.collisionRadius * 1.5, 0.3});
}

} // namespace

namespace edits {

FormationDraft withPreset(FormationDraft draft, ShapeKind kind)
{
    if (kind == ShapeKind::Custom)
        return toCustom(std::move(draft));
    draft.spec.shape.kind = kind;
    draft.spec.shape.customSlots.clear();
    return draft;
}

FormationDraft toCustom(FormationDraft draft)
{
    formation::Shape &shape = draft.spec.shape;
    if (shape.kind == ShapeKind::Custom || !formation::ShapeLayout::admits(shape.kind, draft.droneCount))
        return draft;
    // The unrotated layout: Custom slots are in the formation frame and `rotation` still turns
    // them, so the drones do not move.
    shape.customSlots = formation::ShapeLayout::offsets(shape.kind, draft.droneCount, shape.spacing);
    shape.kind = ShapeKind::Custom;
    return draft;
}

FormationDraft withSlotMoved(FormationDraft draft, int index, const Eigen::Vector3d &world)
{
    draft = toCustom(std::move(draft));
    formation::Shape &shape = draft.spec.shape;
    if (shape.kind != ShapeKind::Custom || index < 0 || index >= static_cast<int>(shape.customSlots.size()))
        return draft;
    // world = reference + R(rotation) slot, so slot = R(-rotation) (world - reference).
    shape.customSlots[static_cast<std::size_t>(index)] =
        formation::YawRotation(-shape.rotation).apply(world - shape.referencePoint());
    return draft;
}

FormationDraft withSlotAdded(FormationDraft draft)
{
    draft = toCustom(std::move(draft));
    formation::Shape &shape = draft.spec.shape;
    if (shape.kind != ShapeKind::Custom)
        return draft; // a built-in shape that cannot place the current count: nothing to extend
    double front = 0.0;
    for (const Eigen::Vector3d &slot : shape.customSlots)
        front = std::max(front, slot.x());
    const double step = clearance(draft.spec);
    shape.customSlots.emplace_back(shape.customSlots.empty() ? 0.0 : front + step, 0.0, 0.0);
    draft.droneCount = static_cast<int>(shape.customSlots.size());
    fitReferences(draft);
    return draft;
}

FormationDraft withSlotRemoved(FormationDraft draft, int index)
{
    if (draft.droneCount <= 1 || index < 0 || index >= draft.droneCount)
        return draft;
    draft = toCustom(std::move(draft));
    formation::FormationSpec &spec = draft.spec;
    if (spec.shape.kind != ShapeKind::Custom)
        return draft;
    spec.shape.customSlots.erase(spec.shape.customSlots.begin() + index);
    auto renumber = [index](int drone) { return drone > index ? drone - 1 : (drone == index ? -1 : drone); };
    std::vector<GraphEdge> edges;
    for (GraphEdge edge : spec.graph.edges()) {
        edge.from = renumber(edge.from);
        edge.to = renumber(edge.to);
        edges.push_back(edge);
    }
    std::vector<int> anchors;
    for (const int a : spec.anchors) {
        if (const int r = renumber(a); r >= 0)
            anchors.push_back(r);
    }
    spec.anchors = std::move(anchors);
    spec.leader = std::max(renumber(spec.leader), 0);
    draft.droneCount -= 1;
    spec.graph = rebuiltGraph(draft.droneCount, spec.graph.isDirected(), edges);
    fitReferences(draft);
    return draft;
}

FormationDraft withDroneCount(FormationDraft draft, int count)
{
    count = std::max(count, 1);
    formation::Shape &shape = draft.spec.shape;
    if (shape.kind == ShapeKind::Custom) {
        while (static_cast<int>(shape.customSlots.size()) > count)
            shape.customSlots.pop_back();
        while (static_cast<int>(shape.customSlots.size()) < count)
            draft = withSlotAdded(std::move(draft));
    }
    draft.droneCount = count;
    fitReferences(draft);
    return draft;
}

FormationDraft withTaxonomy(FormationDraft draft, Taxonomy taxonomy)
{
    draft.spec.taxonomy = taxonomy;
    if (usesGraph(taxonomy) && draft.spec.graph.edgeCount() == 0) {
        draft.spec.graph = InteractionGraph::chain(draft.droneCount);
        draft.spec.leader = 0;
    }
    fitReferences(draft);
    return draft;
}

FormationDraft withLeader(FormationDraft draft, int leader)
{
    if (leader >= 0 && leader < draft.droneCount)
        draft.spec.leader = leader;
    return draft;
}

FormationDraft withAnchorToggled(FormationDraft draft, int drone)
{
    if (drone < 0 || drone >= draft.droneCount)
        return draft;
    std::vector<int> &anchors = draft.spec.anchors;
    if (const auto it = std::find(anchors.begin(), anchors.end(), drone); it != anchors.end())
        anchors.erase(it);
    else
        anchors.insert(std::upper_bound(anchors.begin(), anchors.end(), drone), drone);
    return draft;
}

FormationDraft withEdgeToggled(FormationDraft draft, int from, int to)
{
    const int n = draft.droneCount;
    if (from == to || from < 0 || to < 0 || from >= n || to >= n)
        return draft;
    const InteractionGraph &graph = draft.spec.graph;
    const bool directed = graph.isDirected() || graph.nodeCount() == 0;
    std::vector<GraphEdge> edges = graph.edges();
    const auto matches = [&](const GraphEdge &e) {
        return (e.from == from && e.to == to) || (!directed && e.from == to && e.to == from);
    };
    if (std::any_of(edges.begin(), edges.end(), matches))
        std::erase_if(edges, matches);
    else
        edges.push_back({from, to, 1.0});
    draft.spec.graph = rebuiltGraph(n, directed, edges);
    return draft;
}

FormationDraft withDirectedGraph(FormationDraft draft, bool directed)
{
    draft.spec.graph = rebuiltGraph(draft.droneCount, directed, draft.spec.graph.edges());
    return draft;
}

} // namespace edits

} // namespace swarm::ui

#pragma once

#include "formation/FormationSpec.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace swarm::ui {

/// The document of the formation editor: a formation and the number of drones it places. Every
/// edit is a pure function from one draft to the next, so the undo stack only stores snapshots
/// and the edits can be tested without a widget. The interaction graph always has droneCount
/// nodes (an empty graph when the taxonomy needs none).
struct FormationDraft
{
    formation::FormationSpec spec;
    int droneCount = 4;

    /// Where the drones hover (world frame); nullopt when the shape does not admit the count.
    std::optional<std::vector<Eigen::Vector3d>> slotPositions() const;
};

bool usesLeader(formation::Taxonomy taxonomy);
bool usesGraph(formation::Taxonomy taxonomy);

namespace edits {

/// A built-in preset keeps spacing, rotation, altitude and centre; Custom freezes the current
/// layout into listed slots.
FormationDraft withPreset(FormationDraft draft, formation::ShapeKind kind);
/// The built-in layout written out as custom slots in the formation frame (rotation kept), so
/// the slot positions do not change. Unchanged if the shape is already custom or cannot place
/// the drones.
FormationDraft toCustom(FormationDraft draft);
/// Dragging a slot to `world` (world frame) makes the shape custom.
FormationDraft withSlotMoved(FormationDraft draft, int index, const Eigen::Vector3d &world);
/// One more drone: a custom slot beyond the front-most one, far enough from every other.
FormationDraft withSlotAdded(FormationDraft draft);
/// Removes slot `index`; leader, anchors and edges are renumbered (at least one drone stays).
FormationDraft withSlotRemoved(FormationDraft draft, int index);
/// A new swarm size: custom shapes gain or lose slots at the end, built-in ones re-lay out.
FormationDraft withDroneCount(FormationDraft draft, int count);
/// A graph taxonomy without a graph gets the directed chain (drone i follows drone i-1) and
/// drone 0 as its anchor or leader, which is valid for every count.
FormationDraft withTaxonomy(FormationDraft draft, formation::Taxonomy taxonomy);
FormationDraft withLeader(FormationDraft draft, int leader);
/// Neighbour-referenced: adds or removes `drone` from the anchors.
FormationDraft withAnchorToggled(FormationDraft draft, int drone);
/// Adds the edge "from follows to", or removes it (and for an undirected graph its reverse).
FormationDraft withEdgeToggled(FormationDraft draft, int from, int to);
/// Undirected drops the reverse duplicates; directed keeps each edge in its listed direction.
FormationDraft withDirectedGraph(FormationDraft draft, bool directed);

} // namespace edits

} // namespace swarm::ui

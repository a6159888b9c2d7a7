#pragma once

#include "formation/FormationSpec.h"
#include "util/Result.h"

#include <span>

namespace swarm::formation {

/// The formation of `spec` (drones 0..droneCount-1 of the mission) as flown by `members` only,
/// in member indices: member k is drone members[k]. The leader and the anchors are renumbered;
/// the interaction graph keeps the edges among members and bridges every drone that left (a
/// drone that followed it now follows whom it followed; an undirected one's neighbours become
/// neighbours), so no member loses its chain to the mission reference.
///
/// When the leader (leader-referenced, formation leader) or the last anchor (neighbour-
/// referenced) left, `promote` makes the next member in mission order after it the leader (for
/// anchors: every member whose chain ended at a drone that left becomes an anchor); without it,
/// the result is an error at "<context>.leader" naming the drone that left.
Result<FormationSpec> specForMembers(const FormationSpec &spec, std::span<const int> members, int droneCount,
    bool promote, const QString &context = QStringLiteral("formation"));

} // namespace swarm::formation

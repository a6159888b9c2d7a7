#pragma once

#include "formation/InteractionGraph.h"
#include "formation/Shape.h"
#include "formation/SlotAssignment.h"
#include "formation/Taxonomy.h"
#include "formation/UnitCentred.h"

#include <vector>

namespace swarm::formation {

/// Everything that defines a formation, as a formation file describes it (drones by index; the
/// mission layer resolves names with FormationValidator::resolveDrone).
struct FormationSpec
{
    Shape shape;
    Taxonomy taxonomy = Taxonomy::VirtualStructure;
    int leader = 0;           ///< LeaderReferenced and FormationLeader
    InteractionGraph graph;   ///< NeighbourReferenced and FormationLeader
    std::vector<int> anchors; ///< NeighbourReferenced: the drones that also track the mission
    /// [m] smallest centre-to-centre distance two slots may have: the mission's controller R_r
    /// (docs/missions.md), which the mission reader and the engine set; not a key of its own.
    /// 0.3 m is R_r's default (control::FormationProblemSettings).
    double collisionRadius = 0.3;
    double maxLead = UnitCentred::kDefaultMaxLead; ///< [m] UnitCentred
    SlotAssignment slotAssignment = SlotAssignment::LeastTravel;
};

} // namespace swarm::formation

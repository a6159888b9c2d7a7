#pragma once

#include "editor/FormationDraft.h"

#include <Eigen/Geometry>
#include <QString>
#include <QStringList>

#include <set>
#include <utility>
#include <vector>

namespace swarm::ui {

/// One problem of a draft, with the slots and edges to paint red.
struct FormationIssue
{
    QString text;
    std::vector<int> slotIndices;
    std::vector<std::pair<int, int>> edges; ///< (from, to) as listed in the graph
};

/// Everything the editor shows about a draft: the issues in reading order and their union for
/// the canvas. valid is true exactly when there is no issue, which includes
/// ReferenceGeneratorFactory accepting the formation for droneCount drones (the engine's check).
/// Slots are named with the mission's drones (`names`, SlotNames.h); the separation rule is the
/// draft's collisionRadius, which the editor sets to the mission's controller R_r.
struct FormationCheck
{
    bool valid = false;
    std::vector<FormationIssue> issues;
    std::set<int> badSlots;
    std::set<std::pair<int, int>> badEdges;
    QString summary; ///< one line: the verdict, or the first issue

    static FormationCheck of(const FormationDraft &draft, const Eigen::AlignedBox3d &geofence,
                             const QStringList &names = {});
};

} // namespace swarm::ui

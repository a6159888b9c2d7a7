#pragma once

#include "formation/InteractionGraph.h"
#include "util/Result.h"

#include <Eigen/Core>
#include <QString>

#include <span>
#include <vector>

namespace swarm::formation {

/// Checks formation data before anything flies. Every Error.where names the field under
/// `context` ("formation.slots[2]", "formation.leader", "formation.graph"), every Error.what says
/// what was found and what was expected, so a formation file's author can fix it.
class FormationValidator
{
public:
    /// Every coordinate finite; where = "<context>.slots[i]".
    static Status checkFinite(std::span<const Eigen::Vector3d> offsets,
                              const QString &context = QStringLiteral("formation"));

    /// Per-drone slot offsets handed to a ReferenceGenerator: at least one, all finite;
    /// where = "<context>.slots" or "<context>.slots[i]".
    static Status checkOffsets(std::span<const Eigen::Vector3d> offsets,
                               const QString &context = QStringLiteral("formation"));

    /// `collisionRadius` [m] is the smallest centre-to-centre distance two drones may have (no
    /// drone's centre may come closer to another's). Finds the first pair i < j closer than it
    /// and names both slots and the distance; where = "<context>.slots[j]".
    static Status checkSeparation(std::span<const Eigen::Vector3d> offsets, double collisionRadius,
                                  const QString &context = QStringLiteral("formation"));

    /// The leader index must be one of the swarm's drones; where = "<context>.leader".
    static Status checkLeader(int leader, int droneCount,
                              const QString &context = QStringLiteral("formation"));

    /// Maps a drone name from a file to its index in the swarm; the error lists the swarm.
    static Result<int> resolveDrone(const QString &name, std::span<const QString> swarm,
                                    const QString &where);

    /// The neighbour-referenced checks (where = "<context>.graph" / "<context>.anchors"): the graph
    /// spans the swarm; at least one anchor, each in the swarm; every drone that is not an anchor
    /// follows somebody; and every drone's chain of follow edges reaches an anchor, otherwise
    /// the graph is disconnected and part of the swarm would drift away from the mission.
    static Status checkFollowGraph(const InteractionGraph &graph, std::span<const int> anchors,
                                   int droneCount,
                                   const QString &context = QStringLiteral("formation"));
};

} // namespace swarm::formation

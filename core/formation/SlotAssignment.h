#pragma once

#include <QString>

#include <optional>

namespace swarm::formation {

/// How the drones of a formation get their slots (the mission's `formation.slotAssignment`,
/// docs/missions.md).
enum class SlotAssignment {
    /// Minimum total travel (SlotAssigner, Hungarian method), re-solved whenever the formation is
    /// entered, changed or its members change: straight paths never cross.
    LeastTravel,
    /// Drone i of the mission flies slot i of the shape, on entering and on every change; a drone
    /// that leaves leaves its slot empty and takes it back when it rejoins. Paths may cross: the
    /// reconfigurations that test collision avoidance (docs/controller.md, "Collision safety").
    AsListed,
};

/// The name in mission files: "least_travel", "as_listed".
QString slotAssignmentName(SlotAssignment assignment);
std::optional<SlotAssignment> slotAssignmentFromName(const QString &name);

} // namespace swarm::formation

#pragma once

#include "formation/ReferenceGenerator.h"
#include "util/Result.h"

#include <Eigen/Core>

#include <vector>

namespace swarm::formation {

/// Leader-referenced formation (thesis §4.1, fig. 6a): one drone, the leader, is the reference of
/// the whole group.
///
/// The leader tracks its own slot of the shape around the mission reference point, as a drone of a
/// virtual structure would: p_L = p_m + R(psi) o_L, v_L = v_m + psi' e_z x R(psi) o_L. (Not the
/// reference point itself: the slots were assigned to the drones around that point, and with the
/// leader at the point the whole shape would land -o_L away from them, the leader crossing the
/// swarm on its way, docs/controller.md "5. Formation taxonomy".) Every follower i tracks the
/// leader's *measured* state plus its slot relative to the leader's slot, turned by the mission
/// heading psi:
///   p_i = x_L + R(psi) (o_i - o_L),   v_i = v_L + psi' e_z x R(psi) (o_i - o_L).
/// So the followers see where the leader really is (a human-flown leader drags the formation along)
/// and a leader failure is fatal to the formation (§4.1). The offsets turn with the mission
/// heading, not the leader's measured yaw, so yaw noise is not amplified by the lever arm of far
/// slots.
class LeaderReferenced final : public ReferenceGenerator
{
public:
    /// offsets: one per drone, relative to the formation's reference point.
    static Result<LeaderReferenced> create(std::vector<Eigen::Vector3d> offsets, int leader,
                                           const QString &context = QStringLiteral("formation"));

    Taxonomy taxonomy() const override { return Taxonomy::LeaderReferenced; }
    int droneCount() const override { return static_cast<int>(m_offsets.size()); }
    int leader() const { return m_leader; }
    /// The offsets relative to the leader's slot (the leader's is zero).
    const std::vector<Eigen::Vector3d> &offsets() const { return m_offsets; }

    void references(SwarmState swarm, const MissionReference &mission,
                    std::span<SlotReference> out) const override;

private:
    LeaderReferenced(std::vector<Eigen::Vector3d> offsets, int leader);

    std::vector<Eigen::Vector3d> m_offsets;
    Eigen::Vector3d m_leaderSlot; ///< o_L, from the reference point
    int m_leader = 0;
};

} // namespace swarm::formation

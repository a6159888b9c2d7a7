#include "formation/LeaderReferenced.h"

#include "formation/FormationValidator.h"
#include "formation/Yaw.h"

#include <cassert>
#include <utility>

namespace swarm::formation {

Result<LeaderReferenced> LeaderReferenced::create(std::vector<Eigen::Vector3d> offsets, int leader,
                                                  const QString &context)
{
    if (Status status = FormationValidator::checkOffsets(offsets, context); !status)
        return status.error();
    if (Status status =
            FormationValidator::checkLeader(leader, static_cast<int>(offsets.size()), context);
        !status)
        return status.error();
    return LeaderReferenced(std::move(offsets), leader);
}

LeaderReferenced::LeaderReferenced(std::vector<Eigen::Vector3d> offsets, int leader)
    : m_offsets(std::move(offsets)), m_leaderSlot(m_offsets[static_cast<std::size_t>(leader)]), m_leader(leader)
{
    for (Eigen::Vector3d &offset : m_offsets)
        offset -= m_leaderSlot;
}

void LeaderReferenced::references(SwarmState swarm, const MissionReference &mission,
                                  std::span<SlotReference> out) const
{
    assert(swarm.size() == m_offsets.size() && out.size() == m_offsets.size());
    const DroneState &leader = swarm[static_cast<std::size_t>(m_leader)];
    const YawRotation heading(mission.yaw);
    for (std::size_t i = 0; i < m_offsets.size(); ++i) {
        if (static_cast<int>(i) == m_leader) {
            const Eigen::Vector3d slot = heading.apply(m_leaderSlot);
            out[i] = {mission.position + slot, mission.velocity + YawRotation::turnVelocity(mission.yawRate, slot)};
            continue;
        }
        const Eigen::Vector3d offset = heading.apply(m_offsets[i]);
        out[i] = {leader.position + offset,
                  leader.velocity + YawRotation::turnVelocity(mission.yawRate, offset)};
    }
}

} // namespace swarm::formation

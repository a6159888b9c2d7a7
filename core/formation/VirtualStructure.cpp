#include "formation/VirtualStructure.h"

#include "formation/FormationValidator.h"
#include "formation/Yaw.h"

#include <cassert>
#include <utility>

namespace swarm::formation {

Result<VirtualStructure> VirtualStructure::create(std::vector<Eigen::Vector3d> offsets,
                                                  const QString &context)
{
    if (Status status = FormationValidator::checkOffsets(offsets, context); !status)
        return status.error();
    return VirtualStructure(std::move(offsets));
}

void VirtualStructure::references(SwarmState swarm, const MissionReference &mission,
                                  std::span<SlotReference> out) const
{
    assert(swarm.size() == m_offsets.size() && out.size() == m_offsets.size());
    (void)swarm; // no feedback: that is what makes the structure purely virtual
    const YawRotation heading(mission.yaw);
    for (std::size_t i = 0; i < m_offsets.size(); ++i) {
        const Eigen::Vector3d offset = heading.apply(m_offsets[i]);
        out[i] = {mission.position + offset,
                  mission.velocity + YawRotation::turnVelocity(mission.yawRate, offset)};
    }
}

} // namespace swarm::formation

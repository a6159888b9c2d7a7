#include "formation/UnitCentred.h"

#include "formation/FormationValidator.h"
#include "formation/Yaw.h"

#include <cassert>
#include <cmath>
#include <utility>

namespace swarm::formation {

Result<UnitCentred> UnitCentred::create(std::vector<Eigen::Vector3d> offsets, double maxLead,
                                        const QString &context)
{
    if (Status status = FormationValidator::checkOffsets(offsets, context); !status)
        return status.error();
    if (!(maxLead > 0.0)) { // also rejects NaN
        return makeError(
            context + QStringLiteral(".maxLead"),
            QStringLiteral("must be a distance > 0 m (or infinite), got %1").arg(maxLead));
    }
    return UnitCentred(std::move(offsets), maxLead);
}

UnitCentred::UnitCentred(std::vector<Eigen::Vector3d> offsets, double maxLead)
    : m_offsets(std::move(offsets)), m_maxLead(maxLead)
{
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d &offset : m_offsets)
        centroid += offset;
    centroid /= static_cast<double>(m_offsets.size());
    for (Eigen::Vector3d &offset : m_offsets)
        offset -= centroid;
}

void UnitCentred::references(SwarmState swarm, const MissionReference &mission,
                             std::span<SlotReference> out) const
{
    assert(swarm.size() == m_offsets.size() && out.size() == m_offsets.size());
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const DroneState &drone : swarm)
        centroid += drone.position;
    centroid /= static_cast<double>(swarm.size());

    Eigen::Vector3d lead = mission.position - centroid;
    const double distance = lead.norm();
    if (distance > m_maxLead)
        lead *= m_maxLead / distance;
    const Eigen::Vector3d centre = centroid + lead;

    const YawRotation heading(mission.yaw);
    for (std::size_t i = 0; i < m_offsets.size(); ++i) {
        const Eigen::Vector3d offset = heading.apply(m_offsets[i]);
        out[i] = {centre + offset,
                  mission.velocity + YawRotation::turnVelocity(mission.yawRate, offset)};
    }
}

} // namespace swarm::formation

#pragma once

#include "formation/ReferenceGenerator.h"
#include "util/Result.h"

#include <Eigen/Core>

#include <vector>

namespace swarm::formation {

/// Purely virtual structure (thesis §4.1, fig. 6e): a virtual point follows the mission trajectory
/// and the slots are rigidly attached to it, turning with the structure's heading psi (the mission
/// yaw):
///   p_i = p_m + R(psi) o_i,   v_i = v_m + psi' e_z x R(psi) o_i   (rigid-body velocity).
/// No drone's measured state enters: the trajectory is known a priori and there is no inter-robot
/// interaction, so a drone that falls behind is not waited for (§4.1).
class VirtualStructure final : public ReferenceGenerator
{
public:
    /// offsets: one per drone, relative to the virtual point.
    static Result<VirtualStructure> create(std::vector<Eigen::Vector3d> offsets,
                                           const QString &context = QStringLiteral("formation"));

    Taxonomy taxonomy() const override { return Taxonomy::VirtualStructure; }
    int droneCount() const override { return static_cast<int>(m_offsets.size()); }
    const std::vector<Eigen::Vector3d> &offsets() const { return m_offsets; }

    void references(SwarmState swarm, const MissionReference &mission,
                    std::span<SlotReference> out) const override;

private:
    explicit VirtualStructure(std::vector<Eigen::Vector3d> offsets) : m_offsets(std::move(offsets))
    {
    }

    std::vector<Eigen::Vector3d> m_offsets;
};

} // namespace swarm::formation

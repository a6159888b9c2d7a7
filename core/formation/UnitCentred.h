#pragma once

#include "formation/ReferenceGenerator.h"
#include "util/Result.h"

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace swarm::formation {

/// Unit-centred formation (thesis §4.1, fig. 6d, after [11]): a virtual structure whose reference
/// is the swarm's centre of mass, measured every tick.
///
/// The slots are taken relative to their own centroid (o_i - mean o), placed around the *measured*
/// centroid c of the swarm, and the centroid is driven towards the mission point by a lead d that
/// is at most `maxLead` long:
///   d = p_m - c, shortened to |d| <= maxLead;   p_i = c + d + R(psi)(o_i - mean o),
///   v_i = v_m + psi' e_z x R(psi)(o_i - mean o).
/// Close to the mission point (|p_m - c| <= maxLead) the references are the mission slots; far from
/// it the formation first forms around where the swarm is and then travels as one unit, the lead
/// bounding how far any reference runs ahead of the swarm. That is the feedback from the centre of
/// mass the thesis names, and also why every drone needs every other drone's state.
class UnitCentred final : public ReferenceGenerator
{
public:
    static constexpr double kDefaultMaxLead = 1.0; ///< [m]

    /// maxLead [m] > 0 (infinity allowed: then no lead limit).
    static Result<UnitCentred> create(std::vector<Eigen::Vector3d> offsets,
                                      double maxLead = kDefaultMaxLead,
                                      const QString &context = QStringLiteral("formation"));

    Taxonomy taxonomy() const override { return Taxonomy::UnitCentred; }
    int droneCount() const override { return static_cast<int>(m_offsets.size()); }
    double maxLead() const { return m_maxLead; }
    /// The offsets relative to their centroid.
    const std::vector<Eigen::Vector3d> &offsets() const { return m_offsets; }

    void references(SwarmState swarm, const MissionReference &mission,
                    std::span<SlotReference> out) const override;

private:
    UnitCentred(std::vector<Eigen::Vector3d> offsets, double maxLead);

    std::vector<Eigen::Vector3d> m_offsets;
    double m_maxLead = kDefaultMaxLead;
};

} // namespace swarm::formation

#pragma once

#include "control/AccelerationCommand.h"
#include "control/FormationController.h"
#include "control/NeighbourGrid.h"
#include "control/PotentialFieldSettings.h"
#include "util/Result.h"

#include <memory>
#include <vector>

namespace swarm::control {

/**
 * The behavioural formation controller of thesis §4.3 (figure 8b): a potential field made a
 * desired velocity, tracked with damping (docs/controller.md, "Potential field"). For drone i with
 * the error e_i = p_ref,i - p_i, r = |e_i|:
 *     v_des,i = v_ref,i + min(s(r), v_approach) e_i / r
 *               + sum_{j: d_ij < R_r + m} k_r (R_r + m - d_ij) / m * (p_i - p_j) / d_ij
 *     a_i     = k_v (v_des,i - v_i),   force = m (sat(a_i) + g e_z)   (control::AccelerationCommand)
 * with s(r) the dead-zone law of PotentialFieldSettings and d_ij = |p_i - p_j|. The thesis gives
 * the law as a velocity (r-dot), hence the velocity loop. Each drone uses its own slot and the
 * drones within the repulsion range (control::NeighbourGrid, O(n + pairs) per tick); nothing of
 * the formation's graph. No internal state: reset() has nothing to forget.
 */
class PotentialFieldController final : public FormationController
{
public:
    /// `vehicle`: mass, gravity, alpha_max of the saturation; collisionRadius R_r [m] (the
    /// mission's one, FormationProblemSettings::collisionRadius). The Error names the settings'
    /// field. Preconditions (asserted): drones >= 1, vehicle and R_r positive and finite.
    static Result<std::unique_ptr<PotentialFieldController>> create(int drones, const PotentialFieldSettings &settings,
                                                                    const AccelerationCommand &vehicle,
                                                                    double collisionRadius);

    int droneCount() const override { return m_drones; }
    ControllerTick step(double t, double dt, std::span<const ControlledDrone> drones,
                        std::span<ControlCommand> out) override;
    void reset() override {}

private:
    PotentialFieldController(int drones, const PotentialFieldSettings &settings, const AccelerationCommand &vehicle,
                             double collisionRadius);

    /// min(s(r), maxApproachSpeed) of thesis §4.3 at the distance r [m] from the slot.
    double approachSpeed(double distance) const;

    int m_drones;
    PotentialFieldSettings m_settings;
    AccelerationCommand m_vehicle;
    double m_collisionRadius;
    NeighbourGrid m_grid;
    std::vector<Eigen::Vector3d> m_positions;
    std::vector<Eigen::Vector3d> m_desiredVelocity;
};

} // namespace swarm::control

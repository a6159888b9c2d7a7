#pragma once

#include "util/Result.h"

namespace swarm::control {

/**
 * Parameters of the potential-field formation controller (controller.potentialField in
 * docs/missions.md; thesis §4.3, figure 8b; docs/controller.md, "Potential field").
 *
 * The thesis' 1-D law gives a velocity from the distance to the slot, r = |r_f - r|:
 *     s(r) = 0                                       r in [0, d1]   (dead zone)
 *            alpha (r - d1)                          r in [d1, d2]
 *            beta (r - d2)^2 + alpha (r - d1)        r >= d2,
 * continuous at d1 and d2; here it is applied along the 3-D error's direction and capped at
 * maxApproachSpeed. Drones closer than R_r + repulsionMargin push each other apart with a speed
 * that grows linearly from 0 at the range's edge to repulsionGain at R_r. The drone tracks the
 * sum of these velocities and its reference velocity with the damping velocityGain.
 */
struct PotentialFieldSettings
{
    double deadZone = 0.01;        ///< d1 [m], >= 0: no attraction this close to the slot
    double linearZone = 0.3;       ///< d2 [m], > d1: where the quadratic term starts
    double attractionGain = 1.5;   ///< alpha [1/s], > 0
    double quadraticGain = 1.0;    ///< beta [1/(m s)], >= 0
    double maxApproachSpeed = 1.0; ///< [m/s], > 0: cap of s(r) (the quadratic term is unbounded)
    double velocityGain = 4.0;     ///< k_v [1/s], > 0: a = k_v (v_desired - v)
    /// [m], > 0: drones closer than R_r + this repel each other. Keep R_r + margin below the
    /// formation's slot spacing, or the repulsion holds neighbours off their slots.
    double repulsionMargin = 0.15;
    double repulsionGain = 1.0; ///< k_r [m/s], >= 0 (0: no repulsion): repulsion speed at R_r
    double yawGain = 2.0;       ///< [1/s], >= 0: yaw rate per radian of heading error

    /// Checks every field; the Error names it ("PotentialFieldSettings.<field>").
    Status validate() const;
};

} // namespace swarm::control

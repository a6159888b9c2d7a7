#pragma once

#include "util/Result.h"

namespace swarm::control {

/**
 * Parameters of FormationProblem (thesis §4.4 "Constraints" and "Cost Function"; docs/controller.md).
 *
 * Units and scaling. The thesis writes its cost in forces [N]. Internally the problem's input is
 * the specific force a = f / m [m/s^2] (docs/controller.md, Scaling: in newtons, lambda_v / m
 * multiplies every residual by 1/m ~ 34 and the loop diverged), so the input weights below are in
 * acceleration units:
 *     accelerationWeight * |a - g e_z|^2  ==  (accelerationWeight / m^2) * |f - m g e_z|^2,
 *     tiltWeight * max(0, a_x^2 + a_y^2 - (g alpha_max)^2)^2
 *                ==  (tiltWeight / m^4) * max(0, f_x^2 + f_y^2 - (m g alpha_max)^2)^2.
 * The cost follows the thesis's form without factors 1/2: L = e^T Q e + du^T R du + penalties,
 * phi = e^T S e, with diagonal Q, R, S, the same for every drone.
 *
 * The defaults were tuned on the closed loop "line -> grid" of tests/bench (swarmstation-bench
 * mpc) with CgmresSettings' defaults (Tf = 1 s, alpha = 1, N = 20, zeta = 100, h = 1e-6).
 */
struct FormationProblemSettings
{
    double mass = 0.029;             ///< m [kg] (Crazyflie 2.1 with markers)
    double gravity = 9.81;           ///< g [m/s^2]

    // Stage weights Q (on x - x_ref) and R (on u - u_hover).
    double positionWeight = 3.0;     ///< Q_p [1/m^2 per s]
    double velocityWeight = 1.0;     ///< Q_v
    double yawWeight = 1.0;          ///< Q_psi
    double accelerationWeight = 0.1; ///< R_a, on the specific force deviation a - g e_z (see above)
    double yawRateWeight = 0.1;      ///< R_r
    // Terminal weights S.
    double terminalPositionWeight = 3.0; ///< S_p
    double terminalVelocityWeight = 1.0; ///< S_v
    double terminalYawWeight = 1.0;      ///< S_psi

    double collisionRadius = 0.3;    ///< R_r [m]
    /// gamma_r [1/m^4 per s] of gamma_r max(0, R_r^2 - |p_i - p_j|^2)^2. At 0.25 m separation
    /// the default gives a penalty gradient of about 4 gamma_r (R_r^2 - d^2) d = 28 per metre,
    /// comparable with the tracking terms; 10x stiffer made the continuation lose the active set
    /// (docs/controller.md, 3. Parameters that work).
    double collisionWeight = 1.0e3;
    double maxTilt = 0.35;           ///< alpha_max [rad], small-angle bound on |a_xy| <= g alpha_max
    /// gamma_u, in acceleration units (see above): the excess is in (m/s^2)^2, ~100 at full tilt.
    double tiltWeight = 0.01;

    /// false: thesis §6.8, position and yaw tracked, velocity driven to 0.
    /// true: thesis §6.9, the velocity reference is tracked and the position reference moves along
    /// it over the horizon, p_ref(tau) = p_ref + v_ref (tau - t0).
    bool speedReference = false;

    // Pair culling (FormationProblem::updateNeighbours). A pair is kept when its current
    // separation is below R_r + 2 maxSpeed cullingHorizon + neighbourSlack: two drones moving at
    // most maxSpeed close in by at most 2 maxSpeed T over a horizon of length T, so a farther pair
    // cannot enter R_r anywhere on the predicted trajectory and its terms are exactly zero.
    bool neighbourCulling = true;    ///< false: every pair, every time (O(n^2))
    double maxSpeed = 1.0;           ///< vmax [m/s] bounding the predicted speeds
    double cullingHorizon = 1.0;     ///< T [s]; keep >= CgmresSettings::finalHorizon
    double neighbourSlack = 0.1;     ///< [m], covers motion within one tick and overshoot of vmax

    /// Checks every field; the Error names it ("FormationProblemSettings.<field>").
    Status validate() const;

    /// R_r + 2 maxSpeed cullingHorizon + neighbourSlack [m].
    double neighbourRadius() const { return collisionRadius + 2.0 * maxSpeed * cullingHorizon + neighbourSlack; }
};

} // namespace swarm::control

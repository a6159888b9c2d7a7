#pragma once

#include "util/Result.h"

namespace swarm::control {

/// Parameters of CollisionSafetyFilter (the mission's `controller.safetyFilter`,
/// docs/missions.md; the equations and the measured choice: docs/controller.md, "Collision safety").
struct CollisionSafetySettings
{
    /// On by default: the issue asks that every controller's output pass through it. Off, the
    /// controllers fly unfiltered (their own collision terms only).
    bool enabled = true;
    /// The barrier distance D as a multiple of the mission's collision radius R_r: the filter
    /// keeps the measured centres at least D = radiusFactor * R_r apart. Below 1 so that slots
    /// exactly R_r apart (the closest a formation may have) leave the barrier inactive; above 0.9
    /// for the margin the issue asks of the true positions (mocap and radio latency, attitude lag).
    double radiusFactor = 0.95;
    /// lambda [1/s]: both poles of the exponential barrier at -lambda (k1 = 2 lambda,
    /// k0 = lambda^2): h decays no faster than exp(-lambda t) times a polynomial.
    double barrierRate = 4.0;
    /// rho: the right-hand rule's sideways acceleration per unit of the barrier's push-back
    /// (dimensionless); 0 turns it off (and lets a symmetric head-on swap deadlock).
    double sideStepGain = 1.0;
    /// [m] pairs farther apart than this are not looked at (the cull). Must exceed D; a pair
    /// closing at speed w needs about D + 2 w / lambda of room to act gently.
    double cullDistance = 1.5;
};

/// Checks the ranges; the Error names the field ("CollisionSafetySettings.<field>") and what was expected.
Status validate(const CollisionSafetySettings &settings);

} // namespace swarm::control

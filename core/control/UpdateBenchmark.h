#pragma once

#include "control/CgmresSolver.h"

#include <Eigen/Core>

#include <functional>

namespace swarm::control {

/// Wall-clock statistics of CgmresSolver::update() over a closed-loop run.
struct UpdateTiming
{
    int updates = 0;
    int rejected = 0;  ///< updates whose status was a Rejected* one
    int untrusted = 0; ///< accepted but Untrusted
    double meanMicroseconds = 0.0;
    double medianMicroseconds = 0.0;
    double p99Microseconds = 0.0;
    double maxMicroseconds = 0.0;
    double meanResidual = 0.0;  ///< mean ||F|| reported by the updates
    double maxResidual = 0.0;
    double finalResidual = 0.0;
    Eigen::VectorXd finalState;
};

/// Advances the plant state x by one sampling period from time t under input u.
using PlantStep = std::function<void(double t, const ConstVectorRef &u, Eigen::VectorXd &x)>;

/**
 * Runs `updates` control periods from (t0, x0): update(t, x), apply input() to the plant,
 * t += samplingTime. Only update() is timed (steady_clock); the plant step and bookkeeping are
 * not. Without a plant the problem's own dynamics are integrated by explicit Euler at the
 * sampling time. The caller initialises the solver first (e.g. initializeZeroHorizon(t0, ...)).
 * Meant for tests/bench and the CLI; it allocates its sample buffer once, before the loop.
 */
UpdateTiming benchmarkClosedLoop(CgmresSolver &solver, const ConstVectorRef &x0, double t0,
                                 int updates, const PlantStep &plant = {});

} // namespace swarm::control

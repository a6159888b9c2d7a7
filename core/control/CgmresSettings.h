#pragma once

#include "util/Result.h"

namespace swarm::control {

/**
 * Initial guess for the GMRES solve of U-dot in each update (the continuation's own warm start;
 * U itself is never shifted, see CgmresSolver.h). Measured on the toy formation problem with
 * 4-16 drones and kmax 2-5 (table in CgmresSolver.h): Previous is the default.
 */
enum class WarmStart {
    Zero,            ///< U-dot guess = 0
    Previous,        ///< U-dot guess = the previous U-dot (as in the reference implementation)
    ShiftedOneBlock, ///< previous U-dot moved one grid block earlier, last block zero (thesis §4.4)
    ShiftedBySample, ///< previous U-dot moved by dt_s / dtau blocks (linear interpolation),
                     ///< last block held: the profile as seen one sample later
};

/// Parameters of CgmresSolver; defaults follow the cgmres library's (ohtsukalab/autogenu-jupyter
/// include/cgmres/solver_settings.hpp) rescaled to 100 Hz as its maintainer advises (zeta ~ 1/dt_s,
/// autogenu-jupyter issue #15); docs/controller.md, 3. Parameters that work.
struct CgmresSettings
{
    int horizonSteps = 20;              ///< N, grid points of the horizon
    double finalHorizon = 1.0;          ///< Tf [s]
    double horizonGrowthRate = 1.0;     ///< alpha [1/s] in T(t) = Tf (1 - exp(-alpha t)); <= 0: fixed Tf
    double samplingTime = 0.01;         ///< dt_s [s], the Euler step of U (the control period)
    double zeta = 100.0;                ///< continuation gain, dF/dt = -zeta F; needs 0 < zeta dt_s < 2
    double finiteDifferenceStep = 1e-6; ///< h of the forward differences; 1e-6 beat the 1e-8 default
                                        ///< by 100x on this problem shape (docs/controller.md)
    int kmax = 5;                       ///< GMRES iterations per update
    WarmStart warmStart = WarmStart::Previous;

    double maxResidual = 1e6; ///< ||F|| above this rejects the update (divergence)
    /// ||F|| above this marks an accepted update Untrusted. For a formation problem it is per
    /// drone: formationSolverSettings() turns it into trustedResidual * sqrt(drones).
    double trustedResidual = 0.5;

    int initMaxIterations = 50;  ///< Newton iterations of the initialisations (0: keep the guess)
    double initTolerance = 1e-6; ///< Newton stops when ||F|| <= this
    int zeroHorizonKmax = 0;     ///< GMRES iterations per zero-horizon Newton step; 0: min(nu, 32)
    int newtonKmax = 0;          ///< GMRES iterations per full-horizon Newton step; 0: kmax
};

/// Checks the settings; the Error names the field and the expected range.
Status validate(const CgmresSettings &settings);

/// The solver settings of a formation problem of `drones` drones: F stacks N * 4 entries per
/// drone, so drones with residuals of the same size give ||F|| ~ sqrt(drones); the per-drone
/// trustedResidual becomes the absolute bound trustedResidual * sqrt(drones), at most maxResidual
/// (docs/controller.md, 3. Parameters that work). At 4 drones the default 0.5 is the former 1.0.
CgmresSettings formationSolverSettings(const CgmresSettings &settings, int drones);

} // namespace swarm::control

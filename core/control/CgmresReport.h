#pragma once

#include "control/MatrixFreeGmres.h"
#include "util/Result.h"

#include <QString>

namespace swarm::control {

/// Outcome of one solver call. Everything from RejectedInvalidArgument on means the solver kept
/// its previous solution (U, U-dot) unchanged and the caller should fall back.
enum class CgmresStatus {
    Ok,                             ///< step taken, residual within CgmresSettings::trustedResidual
    Untrusted,                      ///< step taken, but the residual is above the trusted bound,
                                    ///< GMRES lost rank, or Newton did not reach its tolerance
    RejectedInvalidArgument,        ///< wrong vector size
    RejectedNonFiniteState,         ///< t, x or x-dot contains NaN/Inf
    RejectedNonFiniteProblemOutput, ///< f, phi_x, H_x or H_u returned NaN/Inf (see faultStage)
    RejectedResidualBound,          ///< ||F|| above CgmresSettings::maxResidual: diverging
    RejectedGmresBreakdown,         ///< 0/0 in Arnoldi: the Jacobian is singular along r0
    RejectedNonFiniteSolution,      ///< the new U or U-dot overflowed
};

/// Stable lower-case identifier of a status, for logs and the run store.
const char *toString(CgmresStatus status);

/**
 * What one update() or initialisation did. Plain data: filling it never allocates, the
 * reason is a string literal. For an update the residual is ||F(U, x, t)|| of the solution
 * coming in (the one whose u0 was applied during the last period), measured at the new state;
 * it is the quantity the continuation drives to zero, at no extra cost. For an initialisation it
 * is the residual after the last Newton step.
 */
struct CgmresReport
{
    CgmresStatus status = CgmresStatus::Ok;
    const char *reason = "";             ///< one sentence; empty when Ok
    double time = 0.0;                   ///< t of the call [s]
    double horizon = 0.0;                ///< T(t) [s]
    double optimalityResidual = 0.0;     ///< ||F|| (2-norm over all N nu entries)
    double gmresInitialResidual = 0.0;   ///< ||r0|| of the (last) GMRES solve
    double gmresResidual = 0.0;          ///< ||r0 - A dx|| after it
    int gmresIterations = 0;             ///< Krylov iterations used (summed over Newton steps)
    int newtonIterations = 0;            ///< initialisations only
    GmresOutcome gmresOutcome = GmresOutcome::Completed;
    int faultStage = -1;                 ///< grid point of the first NaN/Inf, -1 if none
    const char *faultFunction = "none";  ///< problem function that produced it

    bool accepted() const { return status == CgmresStatus::Ok || status == CgmresStatus::Untrusted; }
    bool trusted() const { return status == CgmresStatus::Ok; }

    /// One line with the status, reason and figures (allocates; not for the hot path).
    QString describe() const;
    /// The report as a boundary error value (allocates).
    Error toError() const;
};

} // namespace swarm::control

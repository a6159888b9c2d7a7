#pragma once

#include "control/OptimalControlProblem.h"
#include "control/SingleShootingResidual.h"
#include "util/Result.h"

#include <Eigen/Core>

#include <memory>

namespace swarm::control {

/// Parameters of IpoptFormationSolver.
struct IpoptFormationSettings
{
    int horizonSteps = 20;      ///< N, as CgmresSettings::horizonSteps
    double tolerance = 1e-10;   ///< Ipopt "tol" on the scaled gradient of J
    int maxIterations = 1000;   ///< Ipopt "max_iter"
    int lbfgsMemory = 20;       ///< Ipopt "limited_memory_max_history"
};

/// Outcome of one IpoptFormationSolver::solve().
struct IpoptSolveReport
{
    bool converged = false;     ///< Ipopt returned Solve_Succeeded or Solved_To_Acceptable_Level
    int ipoptStatus = 0;        ///< Ipopt's ApplicationReturnStatus as an int
    int iterations = 0;
    double objective = 0.0;     ///< J at the solution
    double gradientNorm = 0.0;  ///< ||dJ/dU||_2 at the solution
};

/**
 * Solves the same discretised OCP as CgmresSolver with Ipopt, as a general NLP: the reference
 * for tests and the peer in `swarmstation-bench mpc --solver ipopt`. Built only with
 * SWARM_WITH_IPOPT (Debian coinor-libipopt-dev, Ipopt 3.11).
 *
 * Single shooting over U = [u_0; ...; u_{N-1}] with the Euler recursion of SingleShootingResidual:
 *     J(U) = sum_i dtau L(t_i, x_i, u_i) + phi(t + T, x_N),   x_0 = x,  x_{i+1} = x_i + dtau f_i,
 * unconstrained (the penalties are inside L). The gradient is dtau F(U, x, t) from the costate
 * sweep (SingleShootingResidual's contract), the Hessian Ipopt's limited-memory BFGS. Works for
 * any OptimalControlProblem; named for its use.
 *
 * Allocates (Ipopt does): not for the hot path of the engine.
 */
class IpoptFormationSolver
{
public:
    static Result<IpoptFormationSolver> create(const OptimalControlProblem &problem,
                                               const IpoptFormationSettings &settings);
    IpoptFormationSolver(IpoptFormationSolver &&) noexcept;
    IpoptFormationSolver &operator=(IpoptFormationSolver &&) noexcept;
    ~IpoptFormationSolver();

    /// Minimises J for the horizon [t, t + horizonLength] from state x. `solution` (N nu values)
    /// is the starting point on entry (warm start) and the result on exit.
    IpoptSolveReport solve(double t, double horizonLength, const ConstVectorRef &x,
                           Eigen::VectorXd &solution);

    /// J(U) for the horizon [t, t + horizonLength] from x (the objective Ipopt minimises).
    double objective(double t, double horizonLength, const ConstVectorRef &x,
                     const ConstVectorRef &solution);

    const IpoptFormationSettings &settings() const { return m_settings; }

private:
    struct Impl;
    IpoptFormationSolver(const OptimalControlProblem &problem, const IpoptFormationSettings &settings);

    IpoptFormationSettings m_settings;
    std::unique_ptr<Impl> m_impl;
};

} // namespace swarm::control

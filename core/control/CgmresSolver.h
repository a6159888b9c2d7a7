#pragma once

#include "control/CgmresReport.h"
#include "control/CgmresSettings.h"
#include "control/HorizonSchedule.h"
#include "control/MatrixFreeGmres.h"
#include "control/OptimalControlProblem.h"
#include "control/SingleShootingResidual.h"
#include "util/Result.h"

#include <Eigen/Core>

namespace swarm::control {

/**
 * Single-shooting C/GMRES (Ohtsuka, Automatica 40(4), 2004; thesis §4.4; the update as in
 * ohtsukalab/autogenu-jupyter include/cgmres/detail/continuation_gmres.hpp) for an
 * OptimalControlProblem.
 *
 * Unknown: U = [u_0; ...; u_{N-1}], dimension N nu. Optimality residual F(U, x, t): see
 * SingleShootingResidual (Euler over N steps of T(t) / N, costate by the backward sweep).
 * Instead of solving F = 0 each period, the solver integrates U so that dF/dt = -zeta F:
 *
 *     F_U U-dot = -zeta F - F_x x-dot - F_t,       U <- U + dt_s U-dot,
 *
 * with every Jacobian product a forward difference of step h, and the linear system solved by
 * kmax GMRES iterations (matrix-free, modified Gram-Schmidt, Givens rotations, no restart).
 * One update costs 1 call of f plus kmax + 3 evaluations of F, each a forward and a backward
 * sweep; the cost is the same every period.
 *
 * Warm start. "Shifted" in this solver means only the initial guess of the GMRES solve for
 * U-dot (WarmStart): U itself is never shifted, because the continuation already carries U
 * along the moving horizon through the F_t and F_x x-dot terms; shifting U by one grid block
 * (dtau = T / N = 50 ms at T = 1 s, N = 20) would move it 5 samples at 100 Hz. Measured on the
 * toy formation problem (tests/control, closed loop line -> grid, 1000 updates, mean ||F|| over
 * the run; Zero / Previous / ShiftedOneBlock / ShiftedBySample):
 *     8 drones kmax 2:   5.53e-3 / 2.63e-3 / 3.35e-3 / 2.49e-3
 *     8 drones kmax 5:   2.32e-3 / 2.23e-3 / 2.28e-3 / 2.27e-3
 *    16 drones kmax 3:   1.06e-2 / 7.47e-3 / 7.93e-3 / 7.16e-3
 *    16 drones kmax 5:   7.69e-3 / 7.11e-3 / 7.10e-3 / 6.99e-3
 *     4 drones kmax 5:   identical (3.84e-4): GMRES is nearly exact there.
 * So reusing the previous U-dot pays (up to 2x at small kmax), the thesis's one-block shift
 * does not (worse than no shift), and the shift by dt_s / dtau gains 0-5 %, within the spread of
 * the cases; Previous, the reference's choice, is the default. After the transient (k >= 300)
 * all four give the same ||F||: the floor there is the continuation's, not GMRES's.
 *
 * Which input to apply. update(t, x) integrates U from t to t + dt_s: it aims at
 * F(U_new, x + dt_s x-dot, t + dt_s) = 0, so input() afterwards is the optimum for the state
 * predicted one sample ahead (verified against Riccati to 1e-7 in tst_cgmressolver). Apply it
 * right away for the coming period; the default x-dot prediction uses the input that was in
 * force at t (u_0 before the update), which is the plant's true x-dot at t.
 *
 * Why single shooting only. Multiple shooting (X and Lambda as condensed unknowns) pays for
 * unstable or strongly nonlinear dynamics over long horizons. The formation model is a double
 * integrator plus yaw (marginally stable, linear), for which a prototype of exactly this problem
 * shape in the cgmres library (autogenu-jupyter) converged the same with multiple shooting at a
 * 0-20 % higher cost (unpublished; multiple shooting after Shimizu, Ohtsuka & Diehl, IJRNC
 * 19(8), 2009). It was therefore not implemented; revisit if the model gains unstable internal
 * dynamics or T grows past a few seconds.
 *
 * Safety. Every call returns a CgmresReport. NaN/Inf in the state, in any problem output, in
 * the GMRES vectors or in the new solution, a GMRES breakdown (0/0) and ||F|| above
 * maxResidual reject the step: U and U-dot stay as they were and the status says why, so the
 * caller can fall back. An exactly zero GMRES residual (e.g. an exactly optimal guess) is not a
 * breakdown: the guess is kept. A rejection caused by U itself (RejectedResidualBound,
 * RejectedGmresBreakdown) repeats on every later call until U changes: re-initialise with
 * initializeNewton() (keeps the horizon) or initializeZeroHorizon() (restarts its growth).
 *
 * Memory. Every buffer is sized in create(); update(), the initialisations and
 * optimalityResidual() never allocate (tests/control/tst_cgmresallocation), provided the
 * vectors passed in are stored vectors, not expressions (an expression bound to a
 * ConstVectorRef is evaluated into a heap temporary). The problem is referenced, not owned,
 * and must outlive the solver. Not thread-safe: one owner thread.
 *
 * Cost (rough: tests/control/bench_cgmres, toy formation problem, N = 20, kmax = 5, median of
 * 1000-2000 closed-loop updates on the shared 2-vCPU VM under a load of 4-5, so +-30 %):
 * 4 drones (nx 28, nu 16) 16-24 us at -O2 (RelWithDebInfo), 12-17 us at -O3 -march=native;
 * 16 drones 125 / 70 us; 64 drones (nx 448, nu 256) 0.75-1.3 / 0.7 ms, there dominated by the
 * toy problem's O(n^2) pair loop. perf: the kmax + 3 F evaluations take ~60-65 % of an
 * update at 4 drones, the GMRES vector work (MGS, axpys) most of the rest.
 */
class CgmresSolver
{
public:
    /// Validates the settings against the problem and sizes every buffer. The error names the
    /// offending setting. U starts at zero.
    static Result<CgmresSolver> create(const OptimalControlProblem &problem,
                                       const CgmresSettings &settings);

    /// Restarts the horizon at t0 and solves the zero-horizon problem
    /// dH/du(t0, x0, u, phi_x(t0, x0)) = 0 by Newton-GMRES from `inputGuess` (nu values), then
    /// sets every u_i to the result and U-dot to 0. With a growing horizon (alpha > 0) this
    /// makes F(U, x0, t0) = 0 to the Newton tolerance; with a fixed horizon it is only a guess
    /// (follow with initializeNewton()). An exactly optimal guess (the 0/0 of autogenu-jupyter's
    /// detail/matrixfree_gmres.hpp, which divides b by |b| unguarded)
    /// is fine: no Newton step, status Ok. Scale phi against L: the zero-horizon input answers
    /// phi_x alone, and a large terminal weight gives a large u(t0) that the growing horizon
    /// then changes fast (large ||F|| in the first updates).
    CgmresReport initializeZeroHorizon(double t0, const ConstVectorRef &x0,
                                       const ConstVectorRef &inputGuess);

    /// Newton-GMRES on the full-horizon F(U, x, t) = 0 from the current U (newtonKmax GMRES
    /// iterations per step), then U-dot = 0. For fixed horizons and for re-initialising after a
    /// fallback. The horizon schedule is not restarted.
    CgmresReport initializeNewton(double t, const ConstVectorRef &x);

    /// One continuation step at time t and measured state x. x-dot is predicted by the model,
    /// f(t, x, u_0), as in the reference implementation.
    CgmresReport update(double t, const ConstVectorRef &x);

    /// Same, with the caller's x-dot (e.g. the measured (x_k - x_{k-1}) / dt_s of thesis §4.4,
    /// or 0 to iterate at a frozen state).
    CgmresReport update(double t, const ConstVectorRef &x, const ConstVectorRef &xdot);

    /// ||F(U, x, t)|| of the current U: one F evaluation, no allocation, no state change except
    /// predictedStates(). NaN/Inf when the problem output is; +Inf when x has the wrong size.
    double optimalityResidual(double t, const ConstVectorRef &x);

    /// u_0, the input to apply now (nu values).
    ConstVectorRef input() const { return m_solution.head(m_nu); }
    /// U, N nu values, grid point after grid point.
    const Eigen::VectorXd &solution() const { return m_solution; }
    /// U-dot of the last accepted update.
    const Eigen::VectorXd &solutionRate() const { return m_solutionRate; }
    /// x_0 ... x_N (nx x (N + 1)) predicted for the U in force at the start of the last update
    /// (or the last optimalityResidual() call), e.g. for plotting the plan.
    const Eigen::MatrixXd &predictedStates() const { return m_predictedStates; }

    /// Replaces U (N nu values) and zeroes U-dot.
    void setSolution(const ConstVectorRef &solution);
    /// Sets every u_i to u (nu values) and zeroes U-dot.
    void setConstantInput(const ConstVectorRef &input);
    /// Restarts the horizon growth at t0 (only matters when alpha > 0).
    void restartHorizon(double t0) { m_horizon.restart(t0); }

    double horizonLength(double t) const { return m_horizon.length(t); }
    const HorizonSchedule &horizon() const { return m_horizon; }
    const CgmresSettings &settings() const { return m_settings; }
    const OptimalControlProblem &problem() const { return *m_problem; }
    Eigen::Index nx() const { return m_nx; }
    Eigen::Index nu() const { return m_nu; }
    /// N nu, the GMRES dimension.
    Eigen::Index dimension() const { return m_dimension; }

private:
    CgmresSolver(const OptimalControlProblem &problem, const CgmresSettings &settings);

    CgmresReport step(double t, const ConstVectorRef &x, const ConstVectorRef *xdot);
    void prepareRateGuess(double horizonLength);
    CgmresReport finish(CgmresReport report, CgmresStatus status, const char *reason);
    CgmresReport rejectNonFinite(CgmresReport report, const char *reason, double t,
                                 double horizonLength, const ConstVectorRef &x,
                                 const ConstVectorRef &U);

    const OptimalControlProblem *m_problem;
    CgmresSettings m_settings;
    Eigen::Index m_nx;
    Eigen::Index m_nu;
    Eigen::Index m_dimension;
    HorizonSchedule m_horizon;
    SingleShootingResidual m_residual;
    MatrixFreeGmres m_gmres;     ///< N nu rows, max(kmax, newtonKmax) + 1 vectors
    MatrixFreeGmres m_zeroGmres; ///< nu rows, for the zero-horizon Newton steps

    Eigen::VectorXd m_solution;      ///< U
    Eigen::VectorXd m_solutionRate;  ///< U-dot
    Eigen::VectorXd m_trialSolution; ///< U + h v, U + dt_s U-dot, Newton backup
    Eigen::VectorXd m_trialRate;     ///< U-dot being solved for, Newton step
    Eigen::VectorXd m_backupSolution; ///< U before a full-horizon Newton initialisation
    Eigen::VectorXd m_residualHere;    ///< F(U, x, t)
    Eigen::VectorXd m_residualShifted; ///< F(U, x + h x-dot, t + h)
    Eigen::VectorXd m_residualTrial;   ///< F(U + h U-dot, x + h x-dot, t + h)
    Eigen::VectorXd m_rhs;             ///< GMRES r0
    Eigen::VectorXd m_stateRate;       ///< x-dot
    Eigen::VectorXd m_stateShifted;    ///< x + h x-dot
    Eigen::MatrixXd m_predictedStates; ///< trajectory of the first F evaluation of an update
    Eigen::MatrixXd m_workStates;      ///< trajectory of every other evaluation

    // Zero-horizon Newton (nu- and nx-sized).
    Eigen::VectorXd m_zeroCostate;
    Eigen::VectorXd m_zeroInput;
    Eigen::VectorXd m_zeroTrialInput;
    Eigen::VectorXd m_zeroResidual;
    Eigen::VectorXd m_zeroRhs;
    Eigen::VectorXd m_zeroStep;
};

} // namespace swarm::control

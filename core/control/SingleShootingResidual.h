#pragma once

#include "control/OptimalControlProblem.h"

#include <Eigen/Core>

namespace swarm::control {

/**
 * The single-shooting optimality residual F(U, x, t) of C/GMRES (Ohtsuka 2004; thesis §4.4;
 * as autogenu-jupyter include/cgmres/detail/single_shooting_nlp.hpp evaluates it).
 *
 * The horizon [t, t + T] is cut into N steps of dtau = T / N, t_i = t + i dtau. With
 * U = [u_0; ...; u_{N-1}] (nu values per grid point, contiguous):
 *
 *     x_0 = x,              x_{i+1} = x_i + dtau f(t_i, x_i, u_i)             (forward Euler)
 *     lambda_N = phi_x(t + T, x_N),
 *     lambda_i = lambda_{i+1} + dtau H_x(t_i, x_i, u_i, lambda_{i+1})          (backward sweep)
 *     F_i      = H_u(t_i, x_i, u_i, lambda_{i+1}).
 *
 * This is exactly (1 / dtau) times the gradient with respect to U of the discrete problem
 *     J = phi(t + T, x_N) + sum_i dtau L(t_i, x_i, u_i)  s.t. the Euler recursion above,
 * with lambda_{i+1} the multiplier of the constraint x_{i+1} = x_i + dtau f_i. So F = 0 is the
 * first-order optimality condition of that discrete problem, not of the continuous one: a
 * reference solution (e.g. a Riccati recursion) must discretise the same way.
 *
 * One evaluation costs N calls to dynamics(), one to terminalGradient() and N to
 * hamiltonianGradients(); it never allocates.
 */
class SingleShootingResidual
{
public:
    /// Where a non-finite value first appeared: the grid point and the problem function.
    struct Fault
    {
        int stage = -1;                ///< grid index i (N for the terminal gradient), -1: none
        const char *function = "none"; ///< "state", "dynamics", "terminalGradient", "hamiltonianGradients"
    };

    SingleShootingResidual(const OptimalControlProblem &problem, Eigen::Index horizonSteps);

    Eigen::Index nx() const { return m_nx; }
    Eigen::Index nu() const { return m_nu; }
    Eigen::Index horizonSteps() const { return m_steps; }
    /// Length of U and F: N nu.
    Eigen::Index dimension() const { return m_steps * m_nu; }

    /// F(U, x, t) for the horizon length T = horizonLength. `states` (nx x (N + 1)) receives the
    /// predicted trajectory x_0 ... x_N.
    void evaluate(double t, double horizonLength, const ConstVectorRef &x, const ConstVectorRef &U,
                  VectorRef F, Eigen::MatrixXd &states);

    /// Repeats evaluate() checking every intermediate value, to name the first non-finite one.
    /// Used only on the failure path, so the hot path pays nothing for the diagnosis.
    Fault locateNonFinite(double t, double horizonLength, const ConstVectorRef &x,
                          const ConstVectorRef &U, Eigen::MatrixXd &states);

private:
    const OptimalControlProblem *m_problem;
    Eigen::Index m_nx;
    Eigen::Index m_nu;
    Eigen::Index m_steps;
    Eigen::VectorXd m_dx;
    Eigen::VectorXd m_lambda;
    Eigen::VectorXd m_hx;
    Eigen::VectorXd m_hu;
};

} // namespace swarm::control

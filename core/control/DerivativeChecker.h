#pragma once

#include "control/OptimalControlProblem.h"

#include <Eigen/Core>

#include <QString>

namespace swarm::control {

/// Analytic gradient against its central-difference estimate.
struct GradientComparison
{
    double maxAbsoluteError = 0.0;  ///< ||analytic - numeric||_inf
    double relativeError = 0.0;     ///< maxAbsoluteError / max(||analytic||_inf, ||numeric||_inf, floor)
    Eigen::Index worstIndex = -1;   ///< component with the largest absolute error
};

struct DerivativeCheckReport
{
    GradientComparison hamiltonianX; ///< dH/dx against central differences of L + lambda^T f
    GradientComparison hamiltonianU; ///< dH/du, same
    GradientComparison terminalX;    ///< dphi/dx against central differences of phi
    GradientComparison fusedX;       ///< hamiltonianGradients() hx against hamiltonianGradientX()
    GradientComparison fusedU;       ///< hamiltonianGradients() hu against hamiltonianGradientU()
    bool finite = true;              ///< every value involved was finite

    double worstRelativeError() const;
    bool passed(double relativeTolerance) const { return finite && worstRelativeError() <= relativeTolerance; }
    /// One line per gradient, for test failure messages and a CLI check (allocates).
    QString describe() const;
};

/**
 * Checks an OptimalControlProblem's gradients at one point (t, x, u, lambda) against central
 * differences of H = L + lambda^T f and phi, and checks that the fused hamiltonianGradients()
 * agrees with the two separate functions. Component j is perturbed by
 * relativeStep * max(1, |value_j|); with the default 1e-5 the truncation error is O(1e-10) and the
 * rounding error O(1e-11 |H|), so well-scaled correct gradients give relative errors near 1e-9.
 * A missing term (say the lambda^T f_x part) gives errors of order 1. A gradient much smaller
 * than |H| measures relatively worse; raise `floor` to compare such gradients absolutely.
 *
 * Not for the hot path: it allocates. Call it at several random points in a unit test of the
 * problem, and from the CLI before a flight with a new problem.
 */
class DerivativeChecker
{
public:
    explicit DerivativeChecker(const OptimalControlProblem &problem, double relativeStep = 1e-5,
                               double floor = 1e-8);

    DerivativeCheckReport check(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                                const ConstVectorRef &lambda) const;

    /// H(t, x, u, lambda) = L + lambda^T f, as the checker differentiates it.
    double hamiltonian(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                       const ConstVectorRef &lambda) const;

private:
    GradientComparison compare(const Eigen::VectorXd &analytic, const Eigen::VectorXd &numeric) const;

    const OptimalControlProblem *m_problem;
    double m_relativeStep;
    double m_floor;
};

} // namespace swarm::control

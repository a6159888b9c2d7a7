#pragma once

#include <Eigen/Core>

namespace swarm::control {

/// Read-only view of a contiguous vector (a VectorXd, a column of a MatrixXd, a segment).
/// Binding one never copies; binding an expression such as `x + h * v` would create a heap
/// temporary, so the solver only ever passes stored vectors.
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
/// Writable view of a contiguous vector, used for every output.
using VectorRef = Eigen::Ref<Eigen::VectorXd>;

/**
 * Continuous-time optimal control problem in the form C/GMRES needs (Ohtsuka 2004; thesis §4.4):
 *
 *     minimise   phi(t + T, x(t + T)) + integral_t^{t+T} L(tau, x, u) dtau
 *     subject to dx/dtau = f(tau, x, u),  x(t) = measured state,
 *
 * with the Hamiltonian H(t, x, u, lambda) = L(t, x, u) + lambda^T f(t, x, u). Inequality
 * constraints are expected as penalties inside L (thesis §4.4 "Cost Function"), so the unknowns
 * are the inputs only.
 *
 * Contract for implementations:
 * - nx() and nu() are constant for the lifetime of the object.
 * - Every function writes its whole output and nothing else; outputs never alias inputs.
 * - No function may allocate: they run (kmax + 3) x N times per solver update.
 * - Return NaN/Inf rather than throwing when something goes wrong; the solver detects
 *   non-finite values, rejects the step and reports which function and grid point produced them.
 * - stageCost() and terminalCost() are not used by the solver; they exist so that
 *   DerivativeChecker can verify the gradients against central differences of H and phi.
 *
 * The interface is virtual on purpose. Measured against the same sweep calling a `final`
 * problem directly (devirtualised and inlined; CPU time, -O2): 2.17 vs 2.04 us per F evaluation
 * for 4 drones (about 6 %, 0.8 us per update), no measurable difference at 16 and 64 drones,
 * where the problem's own work dominates. A CRTP template would not pay for its header-only
 * solver and per-problem instantiation.
 */
class OptimalControlProblem
{
public:
    virtual ~OptimalControlProblem() = default;

    /// Number of states.
    virtual Eigen::Index nx() const = 0;
    /// Number of inputs.
    virtual Eigen::Index nu() const = 0;

    /// dx = f(t, x, u).
    virtual void dynamics(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                          VectorRef dx) const = 0;

    /// L(t, x, u); used by DerivativeChecker only.
    virtual double stageCost(double t, const ConstVectorRef &x, const ConstVectorRef &u) const = 0;
    /// phi(t, x); used by DerivativeChecker only.
    virtual double terminalCost(double t, const ConstVectorRef &x) const = 0;

    /// phix = d phi / dx (t, x), the costate at the end of the horizon.
    virtual void terminalGradient(double t, const ConstVectorRef &x, VectorRef phix) const = 0;

    /// hx = dH/dx (t, x, u, lambda) = L_x + f_x^T lambda.
    virtual void hamiltonianGradientX(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                                      const ConstVectorRef &lambda, VectorRef hx) const = 0;

    /// hu = dH/du (t, x, u, lambda) = L_u + f_u^T lambda.
    virtual void hamiltonianGradientU(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                                      const ConstVectorRef &lambda, VectorRef hu) const = 0;

    /// Both gradients at one point; this is the call the solver makes in its backward sweep.
    /// Override it when dH/dx and dH/du share work (pair distances, rotations); the default
    /// simply calls the two functions above. DerivativeChecker verifies that both paths agree.
    virtual void hamiltonianGradients(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                                      const ConstVectorRef &lambda, VectorRef hx,
                                      VectorRef hu) const
    {
        hamiltonianGradientX(t, x, u, lambda, hx);
        hamiltonianGradientU(t, x, u, lambda, hu);
    }

protected:
    OptimalControlProblem() = default;
    OptimalControlProblem(const OptimalControlProblem &) = default;
    OptimalControlProblem &operator=(const OptimalControlProblem &) = default;
};

} // namespace swarm::control

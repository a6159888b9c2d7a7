#pragma once

// Small nonlinear problems for the derivative checker and the breakdown tests.

#include "control/OptimalControlProblem.h"

#include <Eigen/Core>

#include <cmath>
#include <limits>

namespace swarm::control::test {

/// Damped pendulum, x = [theta, omega], u = [torque]; theta = 0 hangs down, the cost swings it up.
/// A u^2 theta^2 term couples x and u in L so that dH/du depends on x beyond lambda.
class PendulumProblem : public OptimalControlProblem
{
public:
    double gravityOverLength = 9.81, damping = 0.2, inertia = 1.0;
    double q = 2.0, qw = 0.5, r = 0.3, coupling = 0.05, s = 4.0, sw = 1.0;

    Eigen::Index nx() const override { return 2; }
    Eigen::Index nu() const override { return 1; }
    void dynamics(double, const ConstVectorRef &x, const ConstVectorRef &u, VectorRef dx) const override
    {
        dx(0) = x(1);
        dx(1) = -gravityOverLength * std::sin(x(0)) - damping * x(1) + u(0) / inertia;
    }
    double stageCost(double, const ConstVectorRef &x, const ConstVectorRef &u) const override
    {
        return q * (1.0 + std::cos(x(0))) + 0.5 * qw * x(1) * x(1) + 0.5 * r * u(0) * u(0)
               + 0.5 * coupling * u(0) * u(0) * x(0) * x(0);
    }
    double terminalCost(double, const ConstVectorRef &x) const override
    {
        return s * (1.0 + std::cos(x(0))) + 0.5 * sw * x(1) * x(1);
    }
    void terminalGradient(double, const ConstVectorRef &x, VectorRef phix) const override
    {
        phix(0) = -s * std::sin(x(0));
        phix(1) = sw * x(1);
    }
    void hamiltonianGradientX(double, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hx) const override
    {
        hx(0) = -q * std::sin(x(0)) + coupling * u(0) * u(0) * x(0)
                - lambda(1) * gravityOverLength * std::cos(x(0));
        hx(1) = qw * x(1) + lambda(0) - lambda(1) * damping;
    }
    void hamiltonianGradientU(double, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hu) const override
    {
        hu(0) = r * u(0) + coupling * u(0) * x(0) * x(0) + lambda(1) / inertia;
    }
};

/// The pendulum with the lambda^T f_x term of dH/dx forgotten: the checker must catch it.
class WrongPendulumProblem final : public PendulumProblem
{
public:
    void hamiltonianGradientX(double, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hx) const override
    {
        hx(0) = -q * std::sin(x(0)) + coupling * u(0) * u(0) * x(0);
        hx(1) = qw * x(1) + lambda(0) - lambda(1) * damping;
    }
};

/// Unicycle, x = [px, py, heading], u = [speed, turn rate], tracking a point and a heading.
class UnicycleProblem final : public OptimalControlProblem
{
public:
    double px = 1.0, py = -0.5, heading = 0.7;
    double q = 1.0, qh = 0.4, r = 1.0, s = 1.0; // r = 0.2, s = 3 asks 15 m/s at T = 0

    Eigen::Index nx() const override { return 3; }
    Eigen::Index nu() const override { return 2; }
    void dynamics(double, const ConstVectorRef &x, const ConstVectorRef &u, VectorRef dx) const override
    {
        dx(0) = u(0) * std::cos(x(2));
        dx(1) = u(0) * std::sin(x(2));
        dx(2) = u(1);
    }
    double stageCost(double, const ConstVectorRef &x, const ConstVectorRef &u) const override
    {
        const double ex = x(0) - px, ey = x(1) - py;
        return 0.5 * q * (ex * ex + ey * ey) + qh * (1.0 - std::cos(x(2) - heading))
               + 0.5 * r * (u(0) * u(0) + u(1) * u(1));
    }
    double terminalCost(double, const ConstVectorRef &x) const override
    {
        const double ex = x(0) - px, ey = x(1) - py;
        return 0.5 * s * (ex * ex + ey * ey);
    }
    void terminalGradient(double, const ConstVectorRef &x, VectorRef phix) const override
    {
        phix(0) = s * (x(0) - px);
        phix(1) = s * (x(1) - py);
        phix(2) = 0.0;
    }
    void hamiltonianGradientX(double, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hx) const override
    {
        hx(0) = q * (x(0) - px);
        hx(1) = q * (x(1) - py);
        hx(2) = qh * std::sin(x(2) - heading) - lambda(0) * u(0) * std::sin(x(2))
                + lambda(1) * u(0) * std::cos(x(2));
    }
    void hamiltonianGradientU(double, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hu) const override
    {
        hu(0) = r * u(0) + lambda(0) * std::cos(x(2)) + lambda(1) * std::sin(x(2));
        hu(1) = r * u(1) + lambda(2);
    }
};

/// Which function of a PoisonedProblem goes bad, and how.
enum class Poison { HamiltonianUNaN, HamiltonianXInf, DynamicsNaN, TerminalNaN };

/// Wraps a problem and, for t >= poisonTime, makes one function return NaN or Inf.
class PoisonedProblem final : public OptimalControlProblem
{
public:
    PoisonedProblem(const OptimalControlProblem &inner, Poison poison, double poisonTime)
        : m_inner(&inner), m_poison(poison), m_poisonTime(poisonTime)
    {
    }

    Eigen::Index nx() const override { return m_inner->nx(); }
    Eigen::Index nu() const override { return m_inner->nu(); }
    void dynamics(double t, const ConstVectorRef &x, const ConstVectorRef &u, VectorRef dx) const override
    {
        m_inner->dynamics(t, x, u, dx);
        if (active(t, Poison::DynamicsNaN))
            dx(0) = std::numeric_limits<double>::quiet_NaN();
    }
    double stageCost(double t, const ConstVectorRef &x, const ConstVectorRef &u) const override
    {
        return m_inner->stageCost(t, x, u);
    }
    double terminalCost(double t, const ConstVectorRef &x) const override
    {
        return m_inner->terminalCost(t, x);
    }
    void terminalGradient(double t, const ConstVectorRef &x, VectorRef phix) const override
    {
        m_inner->terminalGradient(t, x, phix);
        if (active(t, Poison::TerminalNaN))
            phix(0) = std::numeric_limits<double>::quiet_NaN();
    }
    void hamiltonianGradientX(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hx) const override
    {
        m_inner->hamiltonianGradientX(t, x, u, lambda, hx);
        if (active(t, Poison::HamiltonianXInf))
            hx(hx.size() - 1) = std::numeric_limits<double>::infinity();
    }
    void hamiltonianGradientU(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hu) const override
    {
        m_inner->hamiltonianGradientU(t, x, u, lambda, hu);
        if (active(t, Poison::HamiltonianUNaN))
            hu(0) = std::numeric_limits<double>::quiet_NaN();
    }

private:
    bool active(double t, Poison which) const { return m_poison == which && t >= m_poisonTime; }

    const OptimalControlProblem *m_inner;
    Poison m_poison;
    double m_poisonTime;
};

/// dH/du does not depend on u (a constant): F_U = 0, so the first Arnoldi vector maps to zero.
class InputIndependentProblem final : public OptimalControlProblem
{
public:
    Eigen::Index nx() const override { return 1; }
    Eigen::Index nu() const override { return 1; }
    void dynamics(double, const ConstVectorRef &x, const ConstVectorRef &, VectorRef dx) const override
    {
        dx(0) = -x(0);
    }
    double stageCost(double, const ConstVectorRef &, const ConstVectorRef &u) const override { return u(0); }
    double terminalCost(double, const ConstVectorRef &) const override { return 0.0; }
    void terminalGradient(double, const ConstVectorRef &, VectorRef phix) const override { phix(0) = 0.0; }
    void hamiltonianGradientX(double, const ConstVectorRef &, const ConstVectorRef &,
                              const ConstVectorRef &lambda, VectorRef hx) const override
    {
        hx(0) = -lambda(0);
    }
    void hamiltonianGradientU(double, const ConstVectorRef &, const ConstVectorRef &,
                              const ConstVectorRef &, VectorRef hu) const override
    {
        hu(0) = 1.0;
    }
};

} // namespace swarm::control::test

#include "control/SingleShootingResidual.h"

#include <cassert>

namespace swarm::control {

SingleShootingResidual::SingleShootingResidual(const OptimalControlProblem &problem,
                                               Eigen::Index horizonSteps)
    : m_problem(&problem),
      m_nx(problem.nx()),
      m_nu(problem.nu()),
      m_steps(horizonSteps),
      m_dx(Eigen::VectorXd::Zero(problem.nx())),
      m_lambda(Eigen::VectorXd::Zero(problem.nx())),
      m_hx(Eigen::VectorXd::Zero(problem.nx())),
      m_hu(Eigen::VectorXd::Zero(problem.nu()))
{
    assert(m_nx > 0 && m_nu > 0 && m_steps > 0);
}

void SingleShootingResidual::evaluate(double t, double horizonLength, const ConstVectorRef &x,
                                      const ConstVectorRef &U, VectorRef F,
                                      Eigen::MatrixXd &states)
{
    assert(x.size() == m_nx && U.size() == dimension() && F.size() == dimension());
    assert(states.rows() == m_nx && states.cols() == m_steps + 1);
    const OptimalControlProblem &problem = *m_problem;
    const double dtau = horizonLength / static_cast<double>(m_steps);

    states.col(0) = x;
    for (Eigen::Index i = 0; i < m_steps; ++i) {
        const double ti = t + static_cast<double>(i) * dtau;
        problem.dynamics(ti, states.col(i), U.segment(i * m_nu, m_nu), m_dx);
        states.col(i + 1) = states.col(i) + dtau * m_dx;
    }

    problem.terminalGradient(t + horizonLength, states.col(m_steps), m_lambda);
    for (Eigen::Index i = m_steps - 1; i >= 0; --i) {
        const double ti = t + static_cast<double>(i) * dtau;
        // H_u at grid point i uses lambda_{i+1}, which m_lambda holds before the update below.
        problem.hamiltonianGradients(ti, states.col(i), U.segment(i * m_nu, m_nu), m_lambda, m_hx,
                                     F.segment(i * m_nu, m_nu));
        m_lambda += dtau * m_hx;
    }
}

SingleShootingResidual::Fault SingleShootingResidual::locateNonFinite(
    double t, double horizonLength, const ConstVectorRef &x, const ConstVectorRef &U,
    Eigen::MatrixXd &states)
{
    const OptimalControlProblem &problem = *m_problem;
    const double dtau = horizonLength / static_cast<double>(m_steps);
    if (!x.allFinite() || !U.allFinite())
        return Fault{0, "state"};

    states.col(0) = x;
    for (Eigen::Index i = 0; i < m_steps; ++i) {
        const double ti = t + static_cast<double>(i) * dtau;
        problem.dynamics(ti, states.col(i), U.segment(i * m_nu, m_nu), m_dx);
        if (!m_dx.allFinite())
            return Fault{static_cast<int>(i), "dynamics"};
        states.col(i + 1) = states.col(i) + dtau * m_dx;
        if (!states.col(i + 1).allFinite())
            return Fault{static_cast<int>(i + 1), "state"};
    }
    problem.terminalGradient(t + horizonLength, states.col(m_steps), m_lambda);
    if (!m_lambda.allFinite())
        return Fault{static_cast<int>(m_steps), "terminalGradient"};
    for (Eigen::Index i = m_steps - 1; i >= 0; --i) {
        const double ti = t + static_cast<double>(i) * dtau;
        problem.hamiltonianGradients(ti, states.col(i), U.segment(i * m_nu, m_nu), m_lambda, m_hx,
                                     m_hu);
        if (!m_hx.allFinite() || !m_hu.allFinite())
            return Fault{static_cast<int>(i), "hamiltonianGradients"};
        m_lambda += dtau * m_hx;
        if (!m_lambda.allFinite())
            return Fault{static_cast<int>(i), "hamiltonianGradients"};
    }
    return Fault{};
}

} // namespace swarm::control

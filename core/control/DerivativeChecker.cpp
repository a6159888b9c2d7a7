#include "control/DerivativeChecker.h"

#include <algorithm>
#include <cmath>

namespace swarm::control {

double DerivativeCheckReport::worstRelativeError() const
{
    return std::max({hamiltonianX.relativeError, hamiltonianU.relativeError, terminalX.relativeError,
                     fusedX.relativeError, fusedU.relativeError});
}

QString DerivativeCheckReport::describe() const
{
    auto line = [](const char *name, const GradientComparison &c) {
        return QStringLiteral("%1: relative %2, absolute %3 at component %4\n")
            .arg(QLatin1String(name))
            .arg(c.relativeError, 0, 'g', 3)
            .arg(c.maxAbsoluteError, 0, 'g', 3)
            .arg(c.worstIndex);
    };
    QString text;
    if (!finite)
        text += QStringLiteral("non-finite value in the problem's outputs\n");
    text += line("dH/dx", hamiltonianX);
    text += line("dH/du", hamiltonianU);
    text += line("dphi/dx", terminalX);
    text += line("fused hx", fusedX);
    text += line("fused hu", fusedU);
    return text;
}

DerivativeChecker::DerivativeChecker(const OptimalControlProblem &problem, double relativeStep,
                                     double floor)
    : m_problem(&problem), m_relativeStep(relativeStep), m_floor(floor)
{
}

double DerivativeChecker::hamiltonian(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                                      const ConstVectorRef &lambda) const
{
    Eigen::VectorXd f(m_problem->nx());
    m_problem->dynamics(t, x, u, f);
    return m_problem->stageCost(t, x, u) + lambda.dot(f);
}

GradientComparison DerivativeChecker::compare(const Eigen::VectorXd &analytic,
                                              const Eigen::VectorXd &numeric) const
{
    GradientComparison c;
    if (analytic.size() == 0)
        return c;
    const Eigen::VectorXd difference = (analytic - numeric).cwiseAbs();
    c.maxAbsoluteError = difference.maxCoeff(&c.worstIndex);
    const double scale = std::max({analytic.cwiseAbs().maxCoeff(), numeric.cwiseAbs().maxCoeff(), m_floor});
    c.relativeError = c.maxAbsoluteError / scale;
    return c;
}

DerivativeCheckReport DerivativeChecker::check(double t, const ConstVectorRef &x,
                                               const ConstVectorRef &u,
                                               const ConstVectorRef &lambda) const
{
    const OptimalControlProblem &p = *m_problem;
    const Eigen::Index nx = p.nx();
    const Eigen::Index nu = p.nu();
    DerivativeCheckReport report;

    Eigen::VectorXd hx(nx), hu(nu), phix(nx), fusedHx(nx), fusedHu(nu);
    p.hamiltonianGradientX(t, x, u, lambda, hx);
    p.hamiltonianGradientU(t, x, u, lambda, hu);
    p.terminalGradient(t, x, phix);
    p.hamiltonianGradients(t, x, u, lambda, fusedHx, fusedHu);

    auto stepFor = [this](double value) { return m_relativeStep * std::max(1.0, std::abs(value)); };

    Eigen::VectorXd numericHx(nx), numericPhix(nx), numericHu(nu);
    Eigen::VectorXd xp = x;
    for (Eigen::Index j = 0; j < nx; ++j) {
        const double step = stepFor(x(j));
        xp(j) = x(j) + step;
        const double hPlus = hamiltonian(t, xp, u, lambda);
        const double phiPlus = p.terminalCost(t, xp);
        xp(j) = x(j) - step;
        const double hMinus = hamiltonian(t, xp, u, lambda);
        const double phiMinus = p.terminalCost(t, xp);
        xp(j) = x(j);
        numericHx(j) = (hPlus - hMinus) / (2.0 * step);
        numericPhix(j) = (phiPlus - phiMinus) / (2.0 * step);
    }
    Eigen::VectorXd up = u;
    for (Eigen::Index j = 0; j < nu; ++j) {
        const double step = stepFor(u(j));
        up(j) = u(j) + step;
        const double hPlus = hamiltonian(t, x, up, lambda);
        up(j) = u(j) - step;
        const double hMinus = hamiltonian(t, x, up, lambda);
        up(j) = u(j);
        numericHu(j) = (hPlus - hMinus) / (2.0 * step);
    }

    report.finite = hx.allFinite() && hu.allFinite() && phix.allFinite() && fusedHx.allFinite()
                    && fusedHu.allFinite() && numericHx.allFinite() && numericHu.allFinite()
                    && numericPhix.allFinite();
    report.hamiltonianX = compare(hx, numericHx);
    report.hamiltonianU = compare(hu, numericHu);
    report.terminalX = compare(phix, numericPhix);
    report.fusedX = compare(fusedHx, hx);
    report.fusedU = compare(fusedHu, hu);
    return report;
}

} // namespace swarm::control

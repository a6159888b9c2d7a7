#include "control/CgmresSolver.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace swarm::control {

namespace {

// The zero-horizon problem has only nu unknowns and its own, nu-row Krylov basis; 32 vectors
// are plenty for its block-diagonal Hessian and keep the basis small at 64 drones (nu = 256).
int zeroHorizonIterations(const CgmresSettings &settings, Eigen::Index nu)
{
    const Eigen::Index wanted = settings.zeroHorizonKmax > 0 ? settings.zeroHorizonKmax : 32;
    return static_cast<int>(std::min(wanted, nu));
}

int newtonIterations(const CgmresSettings &settings, Eigen::Index dimension)
{
    const Eigen::Index wanted = settings.newtonKmax > 0 ? settings.newtonKmax : settings.kmax;
    return static_cast<int>(std::min(wanted, dimension));
}

int krylovBudget(const CgmresSettings &settings, Eigen::Index dimension)
{
    const Eigen::Index wanted = std::max(static_cast<Eigen::Index>(settings.kmax),
                                         static_cast<Eigen::Index>(newtonIterations(settings, dimension)));
    return static_cast<int>(std::min(wanted, dimension));
}

} // namespace

Result<CgmresSolver> CgmresSolver::create(const OptimalControlProblem &problem,
                                          const CgmresSettings &settings)
{
    const Status valid = validate(settings);
    if (!valid)
        return valid.error();
    if (problem.nx() < 1 || problem.nu() < 1)
        return makeError(QStringLiteral("OptimalControlProblem"),
                         QStringLiteral("expected nx() >= 1 and nu() >= 1"));
    return CgmresSolver(problem, settings);
}

CgmresSolver::CgmresSolver(const OptimalControlProblem &problem, const CgmresSettings &settings)
    : m_problem(&problem),
      m_settings(settings),
      m_nx(problem.nx()),
      m_nu(problem.nu()),
      m_dimension(problem.nu() * settings.horizonSteps),
      m_horizon(settings.finalHorizon, settings.horizonGrowthRate, 0.0),
      m_residual(problem, settings.horizonSteps),
      m_gmres(problem.nu() * settings.horizonSteps,
              krylovBudget(settings, problem.nu() * settings.horizonSteps)),
      m_zeroGmres(problem.nu(), zeroHorizonIterations(settings, problem.nu())),
      m_solution(Eigen::VectorXd::Zero(m_dimension)),
      m_solutionRate(Eigen::VectorXd::Zero(m_dimension)),
      m_trialSolution(Eigen::VectorXd::Zero(m_dimension)),
      m_trialRate(Eigen::VectorXd::Zero(m_dimension)),
      m_backupSolution(Eigen::VectorXd::Zero(m_dimension)),
      m_residualHere(Eigen::VectorXd::Zero(m_dimension)),
      m_residualShifted(Eigen::VectorXd::Zero(m_dimension)),
      m_residualTrial(Eigen::VectorXd::Zero(m_dimension)),
      m_rhs(Eigen::VectorXd::Zero(m_dimension)),
      m_stateRate(Eigen::VectorXd::Zero(m_nx)),
      m_stateShifted(Eigen::VectorXd::Zero(m_nx)),
      m_predictedStates(Eigen::MatrixXd::Zero(m_nx, settings.horizonSteps + 1)),
      m_workStates(Eigen::MatrixXd::Zero(m_nx, settings.horizonSteps + 1)),
      m_zeroCostate(Eigen::VectorXd::Zero(m_nx)),
      m_zeroInput(Eigen::VectorXd::Zero(m_nu)),
      m_zeroTrialInput(Eigen::VectorXd::Zero(m_nu)),
      m_zeroResidual(Eigen::VectorXd::Zero(m_nu)),
      m_zeroRhs(Eigen::VectorXd::Zero(m_nu)),
      m_zeroStep(Eigen::VectorXd::Zero(m_nu))
{
}

CgmresReport CgmresSolver::finish(CgmresReport report, CgmresStatus status, const char *reason)
{
    report.status = status;
    report.reason = reason;
    return report;
}

CgmresReport CgmresSolver::rejectNonFinite(CgmresReport report, const char *reason, double t,
                                           double horizonLength, const ConstVectorRef &x,
                                           const ConstVectorRef &U)
{
    const SingleShootingResidual::Fault fault =
        m_residual.locateNonFinite(t, horizonLength, x, U, m_workStates);
    report.faultStage = fault.stage;
    report.faultFunction = fault.function;
    // Every problem output finite on the re-run: the overflow happened in the solver's own
    // differences (1/h scaling of huge residuals), not in the problem.
    return finish(report,
                  fault.stage >= 0 ? CgmresStatus::RejectedNonFiniteProblemOutput
                                   : CgmresStatus::RejectedNonFiniteSolution,
                  reason);
}

void CgmresSolver::setSolution(const ConstVectorRef &solution)
{
    assert(solution.size() == m_dimension);
    m_solution = solution;
    m_solutionRate.setZero();
}

void CgmresSolver::setConstantInput(const ConstVectorRef &input)
{
    assert(input.size() == m_nu);
    for (Eigen::Index i = 0; i < m_settings.horizonSteps; ++i)
        m_solution.segment(i * m_nu, m_nu) = input;
    m_solutionRate.setZero();
}

double CgmresSolver::optimalityResidual(double t, const ConstVectorRef &x)
{
    if (x.size() != m_nx)
        return std::numeric_limits<double>::infinity();
    m_residual.evaluate(t, m_horizon.length(t), x, m_solution, m_residualHere, m_predictedStates);
    return m_residualHere.norm();
}

CgmresReport CgmresSolver::update(double t, const ConstVectorRef &x)
{
    return step(t, x, nullptr);
}

CgmresReport CgmresSolver::update(double t, const ConstVectorRef &x, const ConstVectorRef &xdot)
{
    return step(t, x, &xdot);
}

void CgmresSolver::prepareRateGuess(double horizonLength)
{
    const Eigen::Index N = m_settings.horizonSteps;
    switch (m_settings.warmStart) {
    case WarmStart::Zero:
        m_trialRate.setZero();
        return;
    case WarmStart::Previous:
        m_trialRate = m_solutionRate;
        return;
    case WarmStart::ShiftedOneBlock:
        m_trialRate.head(m_dimension - m_nu) = m_solutionRate.tail(m_dimension - m_nu);
        m_trialRate.tail(m_nu).setZero();
        return;
    case WarmStart::ShiftedBySample: {
        if (!(horizonLength > 0.0)) {
            m_trialRate = m_solutionRate;
            return;
        }
        // Grid point i moves to where grid point i + sigma was one sample earlier.
        const double sigma = m_settings.samplingTime * static_cast<double>(N) / horizonLength;
        for (Eigen::Index i = 0; i < N; ++i) {
            const double position = static_cast<double>(i) + sigma;
            const double whole = std::floor(position);
            auto target = m_trialRate.segment(i * m_nu, m_nu);
            if (whole >= static_cast<double>(N - 1)) {
                target = m_solutionRate.tail(m_nu);
                continue;
            }
            const auto j = static_cast<Eigen::Index>(whole);
            const double fraction = position - whole;
            target = (1.0 - fraction) * m_solutionRate.segment(j * m_nu, m_nu)
                     + fraction * m_solutionRate.segment((j + 1) * m_nu, m_nu);
        }
        return;
    }
    }
}

CgmresReport CgmresSolver::step(double t, const ConstVectorRef &x, const ConstVectorRef *xdot)
{
    CgmresReport report;
    report.time = t;
    if (x.size() != m_nx || (xdot != nullptr && xdot->size() != m_nx))
        return finish(report, CgmresStatus::RejectedInvalidArgument,
                      "state or state-derivative vector has the wrong size");
    if (!std::isfinite(t) || !x.allFinite())
        return finish(report, CgmresStatus::RejectedNonFiniteState, "time or state is not finite");
    if (xdot != nullptr && !xdot->allFinite())
        return finish(report, CgmresStatus::RejectedNonFiniteState,
                      "state derivative is not finite");

    const double h = m_settings.finiteDifferenceStep;
    const double zeta = m_settings.zeta;
    const double horizonLength = m_horizon.length(t);
    const double shiftedTime = t + h;
    const double shiftedLength = m_horizon.length(shiftedTime);
    report.horizon = horizonLength;

    if (xdot != nullptr) {
        m_stateRate = *xdot;
    } else {
        m_problem->dynamics(t, x, m_solution.head(m_nu), m_stateRate);
        if (!m_stateRate.allFinite()) {
            report.faultStage = 0;
            report.faultFunction = "dynamics";
            return finish(report, CgmresStatus::RejectedNonFiniteProblemOutput,
                          "dynamics f(t, x, u0) is not finite at the measured state");
        }
    }
    m_stateShifted = x + h * m_stateRate;

    // F(U, x, t): the residual of the solution coming in.
    m_residual.evaluate(t, horizonLength, x, m_solution, m_residualHere, m_predictedStates);
    const double residualNorm = m_residualHere.norm();
    report.optimalityResidual = residualNorm;
    if (!std::isfinite(residualNorm))
        return rejectNonFinite(report, "optimality residual F(U, x, t) is not finite", t,
                               horizonLength, x, m_solution);
    if (residualNorm > m_settings.maxResidual)
        return finish(report, CgmresStatus::RejectedResidualBound,
                      "optimality residual above maxResidual: the continuation is diverging");

    // F(U, x + h x-dot, t + h): the base point of every Jacobian-vector product.
    m_residual.evaluate(shiftedTime, shiftedLength, m_stateShifted, m_solution, m_residualShifted,
                        m_workStates);
    if (!std::isfinite(m_residualShifted.norm()))
        return rejectNonFinite(report, "residual at the shifted point (x + h x-dot, t + h) is not finite",
                               shiftedTime, shiftedLength, m_stateShifted, m_solution);

    // r0 = b - A U-dot_guess with b = -zeta F - F_x x-dot - F_t and A = F_U, all by forward
    // differences; the F(U, x + h x-dot, t + h) terms cancel (as in autogenu-jupyter
    // detail/continuation_gmres.hpp).
    prepareRateGuess(horizonLength);
    m_trialSolution = m_solution + h * m_trialRate;
    m_residual.evaluate(shiftedTime, shiftedLength, m_stateShifted, m_trialSolution, m_residualTrial,
                        m_workStates);
    const double inverseH = 1.0 / h; // multiplications: a division per entry cost ~7 % of an update
    m_rhs = (inverseH - zeta) * m_residualHere - inverseH * m_residualTrial;
    if (!m_rhs.allFinite())
        return rejectNonFinite(report, "residual at the warm-start point is not finite",
                               shiftedTime, shiftedLength, m_stateShifted, m_trialSolution);

    auto jacobianTimes = [this, h, inverseH, shiftedTime, shiftedLength](const ConstVectorRef &v,
                                                                         VectorRef out) {
        m_trialSolution = m_solution + h * v;
        m_residual.evaluate(shiftedTime, shiftedLength, m_stateShifted, m_trialSolution, out,
                            m_workStates);
        out = inverseH * (out - m_residualShifted);
    };
    const GmresResult gmres =
        m_gmres.solve(m_dimension, m_settings.kmax, jacobianTimes, m_rhs, m_trialRate);
    report.gmresInitialResidual = gmres.initialResidual;
    report.gmresResidual = gmres.finalResidual;
    report.gmresIterations = gmres.iterations;
    report.gmresOutcome = gmres.outcome;
    if (gmres.outcome == GmresOutcome::NonFinite)
        return rejectNonFinite(report, "a Jacobian-vector product in GMRES is not finite",
                               shiftedTime, shiftedLength, m_stateShifted, m_trialSolution);
    if (gmres.outcome == GmresOutcome::Breakdown)
        return finish(report, CgmresStatus::RejectedGmresBreakdown,
                      "GMRES breakdown: F_U maps the first Krylov vector to zero (singular Jacobian)");

    m_trialSolution = m_solution + m_settings.samplingTime * m_trialRate;
    if (!m_trialSolution.allFinite() || !m_trialRate.allFinite())
        return finish(report, CgmresStatus::RejectedNonFiniteSolution,
                      "the new input sequence or its rate is not finite");

    m_solution.swap(m_trialSolution);
    m_solutionRate.swap(m_trialRate);

    if (gmres.outcome == GmresOutcome::RankDeficient)
        return finish(report, CgmresStatus::Untrusted,
                      "GMRES least-squares problem lost rank; fewer Krylov vectors were used");
    if (residualNorm > m_settings.trustedResidual)
        return finish(report, CgmresStatus::Untrusted,
                      "optimality residual above trustedResidual");
    return report;
}

CgmresReport CgmresSolver::initializeZeroHorizon(double t0, const ConstVectorRef &x0,
                                                 const ConstVectorRef &inputGuess)
{
    CgmresReport report;
    report.time = t0;
    if (x0.size() != m_nx || inputGuess.size() != m_nu)
        return finish(report, CgmresStatus::RejectedInvalidArgument,
                      "state or input guess has the wrong size");
    if (!std::isfinite(t0) || !x0.allFinite() || !inputGuess.allFinite())
        return finish(report, CgmresStatus::RejectedNonFiniteState,
                      "time, state or input guess is not finite");

    m_horizon.restart(t0);
    report.horizon = m_horizon.length(t0);

    // With T = 0 every grid point sits at (t0, x0) and lambda = phi_x(t0, x0).
    m_problem->terminalGradient(t0, x0, m_zeroCostate);
    if (!m_zeroCostate.allFinite()) {
        report.faultStage = 0;
        report.faultFunction = "terminalGradient";
        return finish(report, CgmresStatus::RejectedNonFiniteProblemOutput,
                      "terminal gradient phi_x(t0, x0) is not finite");
    }

    const double h = m_settings.finiteDifferenceStep;
    const int kmax = zeroHorizonIterations(m_settings, m_nu);
    auto residualAt = [this, t0, &x0](const ConstVectorRef &u, VectorRef out) {
        m_problem->hamiltonianGradientU(t0, x0, u, m_zeroCostate, out);
    };
    const double inverseH = 1.0 / h;
    auto jacobianTimes = [this, h, inverseH, &residualAt](const ConstVectorRef &v, VectorRef out) {
        m_zeroTrialInput = m_zeroInput + h * v;
        residualAt(m_zeroTrialInput, out);
        out = inverseH * (out - m_zeroResidual);
    };

    m_zeroInput = inputGuess;
    residualAt(m_zeroInput, m_zeroResidual);
    double norm = m_zeroResidual.norm();
    for (;;) {
        report.optimalityResidual = norm;
        if (!std::isfinite(norm)) {
            report.faultStage = 0;
            report.faultFunction = "hamiltonianGradientU";
            return finish(report, CgmresStatus::RejectedNonFiniteProblemOutput,
                          "zero-horizon dH/du is not finite");
        }
        if (norm <= m_settings.initTolerance || report.newtonIterations >= m_settings.initMaxIterations)
            break;
        m_zeroRhs = -m_zeroResidual;
        m_zeroStep.setZero();
        const GmresResult gmres = m_zeroGmres.solve(m_nu, kmax, jacobianTimes, m_zeroRhs, m_zeroStep);
        report.gmresInitialResidual = gmres.initialResidual;
        report.gmresResidual = gmres.finalResidual;
        report.gmresIterations += gmres.iterations;
        report.gmresOutcome = gmres.outcome;
        if (gmres.outcome == GmresOutcome::NonFinite) {
            report.faultStage = 0;
            report.faultFunction = "hamiltonianGradientU";
            return finish(report, CgmresStatus::RejectedNonFiniteProblemOutput,
                          "zero-horizon Jacobian-vector product is not finite");
        }
        if (gmres.outcome == GmresOutcome::Breakdown)
            return finish(report, CgmresStatus::RejectedGmresBreakdown,
                          "zero-horizon GMRES breakdown: dH/du has a singular Jacobian in u");
        m_zeroInput += m_zeroStep;
        ++report.newtonIterations;
        residualAt(m_zeroInput, m_zeroResidual);
        norm = m_zeroResidual.norm();
    }

    setConstantInput(m_zeroInput);
    if (norm > m_settings.initTolerance)
        return finish(report, CgmresStatus::Untrusted,
                      "zero-horizon Newton stopped above initTolerance");
    return report;
}

CgmresReport CgmresSolver::initializeNewton(double t, const ConstVectorRef &x)
{
    CgmresReport report;
    report.time = t;
    if (x.size() != m_nx)
        return finish(report, CgmresStatus::RejectedInvalidArgument, "state has the wrong size");
    if (!std::isfinite(t) || !x.allFinite())
        return finish(report, CgmresStatus::RejectedNonFiniteState, "time or state is not finite");

    const double h = m_settings.finiteDifferenceStep;
    const double horizonLength = m_horizon.length(t);
    const int kmax = newtonIterations(m_settings, m_dimension);
    report.horizon = horizonLength;
    m_backupSolution = m_solution;

    const double inverseH = 1.0 / h;
    auto jacobianTimes = [this, h, inverseH, t, horizonLength, &x](const ConstVectorRef &v,
                                                                   VectorRef out) {
        m_trialSolution = m_solution + h * v;
        m_residual.evaluate(t, horizonLength, x, m_trialSolution, out, m_workStates);
        out = inverseH * (out - m_residualHere);
    };
    auto restoreAndFail = [this, &report](CgmresStatus status, const char *reason) {
        m_solution = m_backupSolution;
        return finish(report, status, reason);
    };

    for (;;) {
        m_residual.evaluate(t, horizonLength, x, m_solution, m_residualHere, m_predictedStates);
        const double norm = m_residualHere.norm();
        report.optimalityResidual = norm;
        if (!std::isfinite(norm)) {
            const SingleShootingResidual::Fault fault =
                m_residual.locateNonFinite(t, horizonLength, x, m_solution, m_workStates);
            report.faultStage = fault.stage;
            report.faultFunction = fault.function;
            return restoreAndFail(CgmresStatus::RejectedNonFiniteProblemOutput,
                                    "full-horizon residual is not finite during Newton");
        }
        if (norm > m_settings.maxResidual)
            return restoreAndFail(CgmresStatus::RejectedResidualBound,
                                    "full-horizon Newton diverged above maxResidual");
        if (norm <= m_settings.initTolerance || report.newtonIterations >= m_settings.initMaxIterations)
            break;

        m_rhs = -m_residualHere;
        m_trialRate.setZero();
        const GmresResult gmres = m_gmres.solve(m_dimension, kmax, jacobianTimes, m_rhs, m_trialRate);
        report.gmresInitialResidual = gmres.initialResidual;
        report.gmresResidual = gmres.finalResidual;
        report.gmresIterations += gmres.iterations;
        report.gmresOutcome = gmres.outcome;
        if (gmres.outcome == GmresOutcome::NonFinite)
            return restoreAndFail(CgmresStatus::RejectedNonFiniteProblemOutput,
                                    "full-horizon Jacobian-vector product is not finite");
        if (gmres.outcome == GmresOutcome::Breakdown)
            return restoreAndFail(CgmresStatus::RejectedGmresBreakdown,
                                    "full-horizon GMRES breakdown (singular Jacobian)");
        m_solution += m_trialRate;
        ++report.newtonIterations;
    }

    m_solutionRate.setZero();
    if (report.optimalityResidual > m_settings.initTolerance)
        return finish(report, CgmresStatus::Untrusted,
                      "full-horizon Newton stopped above initTolerance");
    return report;
}

} // namespace swarm::control

#include "control/IpoptFormationSolver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <cassert>

namespace swarm::control {

// Named, not anonymous: IpoptFormationSolver::Impl holds these, and a field of an externally
// linked struct must not have an internal-linkage type (-Wsubobject-linkage in a unity build).
namespace detail {

/// The shooting objective J(U) and its gradient for one (t, T, x); see the class comment.
class ShootingObjective
{
public:
    ShootingObjective(const OptimalControlProblem &problem, int steps)
        : m_problem(&problem),
          m_residual(problem, steps),
          m_steps(steps),
          m_states(problem.nx(), steps + 1),
          m_dx(problem.nx()),
          m_gradient(steps * problem.nu())
    {
    }

    void setProblem(double t, double horizonLength, const ConstVectorRef &x)
    {
        m_t = t;
        m_horizon = horizonLength;
        m_x = x;
    }
    Eigen::Index dimension() const { return m_residual.dimension(); }

    double value(const ConstVectorRef &U)
    {
        const Eigen::Index nu = m_problem->nu();
        const double dtau = m_horizon / m_steps;
        m_states.col(0) = m_x;
        double cost = 0.0;
        for (int i = 0; i < m_steps; ++i) {
            const double ti = m_t + i * dtau;
            const auto ui = U.segment(i * nu, nu);
            cost += dtau * m_problem->stageCost(ti, m_states.col(i), ui);
            m_problem->dynamics(ti, m_states.col(i), ui, m_dx);
            m_states.col(i + 1) = m_states.col(i) + dtau * m_dx;
        }
        return cost + m_problem->terminalCost(m_t + m_horizon, m_states.col(m_steps));
    }

    /// dJ/dU = dtau F (SingleShootingResidual.h).
    const Eigen::VectorXd &gradient(const ConstVectorRef &U)
    {
        m_residual.evaluate(m_t, m_horizon, m_x, U, m_gradient, m_states);
        m_gradient *= m_horizon / m_steps;
        return m_gradient;
    }

private:
    const OptimalControlProblem *m_problem;
    SingleShootingResidual m_residual;
    int m_steps;
    double m_t = 0.0;
    double m_horizon = 0.0;
    Eigen::VectorXd m_x;
    Eigen::MatrixXd m_states;
    Eigen::VectorXd m_dx;
    Eigen::VectorXd m_gradient;
};

/// Ipopt's view: n = N nu free variables, no constraints.
class ShootingNlp final : public Ipopt::TNLP
{
public:
    explicit ShootingNlp(ShootingObjective &objective) : m_objective(&objective) {}

    Eigen::VectorXd start;    ///< starting point of the next solve
    Eigen::VectorXd result;   ///< set by finalize_solution
    double resultObjective = 0.0;

    bool get_nlp_info(Ipopt::Index &n, Ipopt::Index &m, Ipopt::Index &nnzJac, Ipopt::Index &nnzHess,
                      IndexStyleEnum &style) override
    {
        n = static_cast<Ipopt::Index>(m_objective->dimension());
        m = 0;
        nnzJac = 0;
        nnzHess = 0;
        style = C_STYLE;
        return true;
    }
    bool get_bounds_info(Ipopt::Index n, Ipopt::Number *lower, Ipopt::Number *upper, Ipopt::Index,
                         Ipopt::Number *, Ipopt::Number *) override
    {
        for (Ipopt::Index i = 0; i < n; ++i) {
            lower[i] = -1e20; // beyond nlp_lower_bound_inf: unbounded
            upper[i] = 1e20;
        }
        return true;
    }
    bool get_starting_point(Ipopt::Index n, bool initX, Ipopt::Number *x, bool, Ipopt::Number *,
                            Ipopt::Number *, Ipopt::Index, bool, Ipopt::Number *) override
    {
        assert(initX && n == start.size());
        (void)initX;
        for (Ipopt::Index i = 0; i < n; ++i)
            x[i] = start(i);
        return true;
    }
    bool eval_f(Ipopt::Index n, const Ipopt::Number *x, bool, Ipopt::Number &value) override
    {
        value = m_objective->value(Eigen::Map<const Eigen::VectorXd>(x, n));
        return std::isfinite(value);
    }
    bool eval_grad_f(Ipopt::Index n, const Ipopt::Number *x, bool, Ipopt::Number *grad) override
    {
        const Eigen::VectorXd &g = m_objective->gradient(Eigen::Map<const Eigen::VectorXd>(x, n));
        Eigen::Map<Eigen::VectorXd>(grad, n) = g;
        return g.allFinite();
    }
    bool eval_g(Ipopt::Index, const Ipopt::Number *, bool, Ipopt::Index, Ipopt::Number *) override
    {
        return true;
    }
    bool eval_jac_g(Ipopt::Index, const Ipopt::Number *, bool, Ipopt::Index, Ipopt::Index,
                    Ipopt::Index *, Ipopt::Index *, Ipopt::Number *) override
    {
        return true;
    }
    void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number *x,
                           const Ipopt::Number *, const Ipopt::Number *, Ipopt::Index,
                           const Ipopt::Number *, const Ipopt::Number *, Ipopt::Number objective,
                           const Ipopt::IpoptData *, Ipopt::IpoptCalculatedQuantities *) override
    {
        result = Eigen::Map<const Eigen::VectorXd>(x, n);
        resultObjective = objective;
    }

private:
    ShootingObjective *m_objective;
};

} // namespace detail

struct IpoptFormationSolver::Impl
{
    Impl(const OptimalControlProblem &problem, int steps)
        : objective(problem, steps), nlp(new detail::ShootingNlp(objective)),
          application(IpoptApplicationFactory())
    {
    }
    detail::ShootingObjective objective;
    Ipopt::SmartPtr<detail::ShootingNlp> nlp;
    Ipopt::SmartPtr<Ipopt::IpoptApplication> application;
};

Result<IpoptFormationSolver> IpoptFormationSolver::create(const OptimalControlProblem &problem,
                                                          const IpoptFormationSettings &settings)
{
    if (settings.horizonSteps < 1 || settings.horizonSteps > 10000)
        return makeError(QStringLiteral("IpoptFormationSettings.horizonSteps"), QStringLiteral("expected 1-10000"));
    if (!(settings.tolerance > 0.0))
        return makeError(QStringLiteral("IpoptFormationSettings.tolerance"), QStringLiteral("expected > 0"));
    if (settings.maxIterations < 1)
        return makeError(QStringLiteral("IpoptFormationSettings.maxIterations"), QStringLiteral("expected >= 1"));
    if (settings.lbfgsMemory < 1)
        return makeError(QStringLiteral("IpoptFormationSettings.lbfgsMemory"), QStringLiteral("expected >= 1"));
    IpoptFormationSolver solver(problem, settings);
    Ipopt::IpoptApplication &app = *solver.m_impl->application;
    app.Options()->SetIntegerValue("print_level", 0);
    app.Options()->SetStringValue("sb", "yes"); // no banner
    app.Options()->SetStringValue("hessian_approximation", "limited-memory");
    app.Options()->SetIntegerValue("limited_memory_max_history", settings.lbfgsMemory);
    app.Options()->SetNumericValue("tol", settings.tolerance);
    app.Options()->SetIntegerValue("max_iter", settings.maxIterations);
    // The gradient scaling heuristic would rescale J differently from tick to tick.
    app.Options()->SetStringValue("nlp_scaling_method", "none");
    if (app.Initialize() != Ipopt::Solve_Succeeded)
        return makeError(QStringLiteral("IpoptFormationSolver"), QStringLiteral("Ipopt failed to initialise"));
    return solver;
}

IpoptFormationSolver::IpoptFormationSolver(const OptimalControlProblem &problem,
                                           const IpoptFormationSettings &settings)
    : m_settings(settings), m_impl(std::make_unique<Impl>(problem, settings.horizonSteps))
{
}

IpoptFormationSolver::IpoptFormationSolver(IpoptFormationSolver &&) noexcept = default;
IpoptFormationSolver &IpoptFormationSolver::operator=(IpoptFormationSolver &&) noexcept = default;
IpoptFormationSolver::~IpoptFormationSolver() = default;

IpoptSolveReport IpoptFormationSolver::solve(double t, double horizonLength, const ConstVectorRef &x,
                                             Eigen::VectorXd &solution)
{
    Impl &impl = *m_impl;
    assert(solution.size() == impl.objective.dimension());
    impl.objective.setProblem(t, horizonLength, x);
    impl.nlp->start = solution;
    impl.nlp->result = solution;
    const Ipopt::ApplicationReturnStatus status =
        impl.application->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(impl.nlp)));
    IpoptSolveReport report;
    report.ipoptStatus = static_cast<int>(status);
    report.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
    if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl.application->Statistics(); IsValid(stats))
        report.iterations = stats->IterationCount();
    solution = impl.nlp->result;
    report.objective = impl.objective.value(solution);
    report.gradientNorm = impl.objective.gradient(solution).norm();
    return report;
}

double IpoptFormationSolver::objective(double t, double horizonLength, const ConstVectorRef &x,
                                       const ConstVectorRef &solution)
{
    m_impl->objective.setProblem(t, horizonLength, x);
    return m_impl->objective.value(solution);
}

} // namespace swarm::control

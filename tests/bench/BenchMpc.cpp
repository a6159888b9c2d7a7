#include "BenchMpc.h"

#include "control/CgmresSolver.h"
#include "control/FormationProblem.h"
#ifdef SWARM_WITH_IPOPT
#include "control/IpoptFormationSolver.h"
#endif

#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace swarm::bench {

namespace {

using control::FormationProblem;
constexpr int kNx = FormationProblem::kStatesPerDrone;
constexpr int kNu = FormationProblem::kInputsPerDrone;
constexpr double kRampSpeed = 0.5; ///< [m/s] speed of the slot references from line to grid

/// Exact zero-order-hold step of p' = v, v' = a - g e_z, psi' = r.
void plantStep(const FormationProblem &problem, const Eigen::VectorXd &u, double dt, Eigen::VectorXd &x)
{
    const double g = problem.settings().gravity;
    for (int i = 0; i < problem.droneCount(); ++i) {
        double *xi = x.data() + kNx * i;
        const double *ui = u.data() + kNu * i;
        const double acc[3] = {ui[0], ui[1], ui[2] - g};
        for (int k = 0; k < 3; ++k) {
            xi[k] += xi[3 + k] * dt + 0.5 * acc[k] * dt * dt;
            xi[3 + k] += acc[k] * dt;
        }
        xi[6] += ui[3] * dt;
    }
}

double minimumDistance(const Eigen::VectorXd &x, int drones)
{
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < drones; ++i)
        for (int j = i + 1; j < drones; ++j)
            best = std::min(best, (x.segment<3>(kNx * i) - x.segment<3>(kNx * j)).norm());
    return best;
}

double percentile(std::vector<double> samples, double q)
{
    if (samples.empty())
        return 0.0;
    std::sort(samples.begin(), samples.end());
    const auto index = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())) - 1.0);
    return samples[std::min(index, samples.size() - 1)];
}

} // namespace

QJsonObject runMpcBenchmark(const MpcBenchmarkOptions &options, QString *error)
{
    const int n = options.drones;
    control::FormationProblemSettings problemSettings;
    problemSettings.speedReference = options.speedReference;
    Result<FormationProblem> createdProblem = FormationProblem::create(n, problemSettings);
    if (!createdProblem) {
        *error = createdProblem.error().toString();
        return {};
    }
    FormationProblem problem = std::move(createdProblem).value();

    // Line -> grid, both centred on the origin. Each slot reference moves from the drone's start
    // to its grid slot in a straight line at kRampSpeed (what a mission trajectory does), so the
    // predicted speeds stay below FormationProblemSettings::maxSpeed, the bound that pair culling
    // relies on. A step reference across the 29 m line of 50 drones gave 11 m/s.
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    std::vector<Eigen::Vector3d> starts, goals;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(problem.nx());
    for (int i = 0; i < n; ++i) {
        starts.emplace_back(0.6 * (i - 0.5 * (n - 1)), -0.5, 0.5);
        goals.emplace_back((i % side) - 0.5 * (side - 1), (i / side) - 0.5 * ((n - 1) / side), 1.0);
        FormationProblem::packState(i, starts.back(), Eigen::Vector3d::Zero(), 0.0, x);
    }
    const auto setReferences = [&](double time) {
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d path = goals[i] - starts[i];
            const double length = path.norm(), travelled = kRampSpeed * time;
            if (travelled >= length)
                problem.setReference(i, goals[i], Eigen::Vector3d::Zero(), 0.0, time);
            else
                problem.setReference(i, starts[i] + travelled / length * path, kRampSpeed / length * path, 0.0, time);
        }
    };
    setReferences(0.0);

    control::CgmresSettings cgmresSettings;
    cgmresSettings.horizonSteps = options.horizonSteps;
    cgmresSettings.kmax = options.kmax;
    Result<control::CgmresSolver> createdSolver =
        control::CgmresSolver::create(problem, control::formationSolverSettings(cgmresSettings, n));
    if (!createdSolver) {
        *error = createdSolver.error().toString();
        return {};
    }
    control::CgmresSolver cgmres = std::move(createdSolver).value();
    const double dt = cgmresSettings.samplingTime;
    const bool useIpopt = options.solver == QLatin1String("ipopt");

#ifdef SWARM_WITH_IPOPT
    control::IpoptFormationSettings ipoptSettings;
    ipoptSettings.horizonSteps = options.horizonSteps;
    ipoptSettings.tolerance = 1e-8;
    Result<control::IpoptFormationSolver> createdIpopt = control::IpoptFormationSolver::create(problem, ipoptSettings);
    if (!createdIpopt) {
        *error = createdIpopt.error().toString();
        return {};
    }
    control::IpoptFormationSolver ipopt = std::move(createdIpopt).value();
#else
    if (useIpopt) {
        *error = QStringLiteral("--solver ipopt: built without SWARM_WITH_IPOPT");
        return {};
    }
#endif
    Eigen::VectorXd U = Eigen::VectorXd::Zero(cgmres.dimension());
    for (int i = 0; i < options.horizonSteps; ++i)
        U.segment(i * problem.nu(), problem.nu()) = problem.hoverInput();

    problem.updateNeighbours(x);
    const Eigen::VectorXd hover = problem.hoverInput();
    (void)cgmres.initializeZeroHorizon(0.0, x, hover); // also starts the horizon schedule at 0

    std::vector<double> micros;
    micros.reserve(static_cast<std::size_t>(options.updates));
    Eigen::VectorXd u = hover;
    double t = 0.0, cost = 0.0, residualSum = 0.0, minDistance = minimumDistance(x, n), maxSpeed = 0.0;
    double pairSum = 0.0;
    int rejected = 0, untrusted = 0, notConverged = 0;
    long long ipoptIterations = 0;
    for (int k = 0; k < options.updates; ++k) {
        const auto start = std::chrono::steady_clock::now();
        setReferences(t);
        problem.updateNeighbours(x);
        if (!useIpopt) {
            const control::CgmresReport report = cgmres.update(t, x);
            micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
            rejected += report.accepted() ? 0 : 1;
            untrusted += report.status == control::CgmresStatus::Untrusted ? 1 : 0;
            residualSum += report.optimalityResidual;
            u = cgmres.input();
        } else {
#ifdef SWARM_WITH_IPOPT
            const double horizon = cgmres.horizonLength(t);
            const control::IpoptSolveReport report = ipopt.solve(t, horizon, x, U);
            micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
            notConverged += report.converged ? 0 : 1;
            ipoptIterations += report.iterations;
            // ||F|| = ||dJ/dU|| / dtau, the quantity C/GMRES reports.
            residualSum += horizon > 0.0 ? report.gradientNorm * options.horizonSteps / horizon : 0.0;
            u = U.head(problem.nu());
#endif
        }
        pairSum += problem.neighbourPairCount();
        cost += dt * problem.stageCost(t, x, u);
        plantStep(problem, u, dt, x);
        t += dt;
        minDistance = std::min(minDistance, minimumDistance(x, n));
        for (int i = 0; i < n; ++i)
            maxSpeed = std::max(maxSpeed, x.segment<3>(kNx * i + 3).norm());
    }

    double slotError = 0.0;
    for (int i = 0; i < n; ++i)
        slotError = std::max(slotError, (x.segment<3>(kNx * i) - goals[i]).norm());
    double mean = 0.0;
    for (double m : micros)
        mean += m;
    mean /= static_cast<double>(std::max<std::size_t>(1, micros.size()));

    QJsonObject result;
    result[QStringLiteral("benchmark")] = QStringLiteral("mpc");
    result[QStringLiteral("solver")] = useIpopt ? QStringLiteral("ipopt") : QStringLiteral("cgmres");
    result[QStringLiteral("drones")] = n;
    result[QStringLiteral("horizon_steps")] = options.horizonSteps;
    result[QStringLiteral("kmax")] = options.kmax;
    result[QStringLiteral("updates")] = options.updates;
    result[QStringLiteral("speed_reference")] = options.speedReference;
    result[QStringLiteral("median_us")] = percentile(micros, 0.5);
    result[QStringLiteral("p99_us")] = percentile(micros, 0.99);
    result[QStringLiteral("mean_us")] = mean;
    result[QStringLiteral("max_us")] = percentile(micros, 1.0);
    result[QStringLiteral("mean_residual")] = residualSum / std::max(1, options.updates);
    result[QStringLiteral("rejected")] = rejected;
    result[QStringLiteral("untrusted")] = untrusted;
    if (useIpopt) {
        result[QStringLiteral("ipopt_not_converged")] = notConverged;
        result[QStringLiteral("ipopt_mean_iterations")] = static_cast<double>(ipoptIterations) / std::max(1, options.updates);
    }
    result[QStringLiteral("closed_loop_cost")] = cost;
    result[QStringLiteral("final_max_slot_error_m")] = slotError;
    result[QStringLiteral("min_distance_m")] = minDistance;
    result[QStringLiteral("max_speed_mps")] = maxSpeed;
    result[QStringLiteral("mean_neighbour_pairs")] = pairSum / std::max(1, options.updates);
    result[QStringLiteral("total_pairs")] = problem.totalPairCount();
    return result;
}

} // namespace swarm::bench

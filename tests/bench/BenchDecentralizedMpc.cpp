#include "BenchDecentralizedMpc.h"

#include "control/DecentralizedMpcController.h"

#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace swarm::bench {

namespace {

constexpr double kRamp = 0.5; ///< [m/s] as BenchMpc's kRampSpeed

double quantileOf(std::vector<double> &samples, double q)
{
    if (samples.empty())
        return 0.0;
    std::sort(samples.begin(), samples.end());
    const auto index = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())) - 1.0);
    return samples[std::min(index, samples.size() - 1)];
}

struct Case
{
    int drones;
    double sensingRadius;
    int maxNeighbours;
    int pool;
};

QJsonObject runCase(const Case &c, const MpcBenchmarkOptions &options, QString *error)
{
    const int n = c.drones;
    control::FormationProblemSettings problem;
    problem.speedReference = options.speedReference;
    control::CgmresSettings solver;
    solver.horizonSteps = options.horizonSteps;
    solver.kmax = options.kmax;
    control::DecentralizedMpcSettings settings;
    settings.sensingRadius = c.sensingRadius;
    settings.maxNeighbours = c.maxNeighbours;
    settings.workers = c.pool;
    auto created = control::DecentralizedMpcController::create(n, problem, solver, settings);
    if (!created) {
        *error = created.error().toString();
        return {};
    }
    control::DecentralizedMpcController &controller = *created.value();

    // Line -> grid as in BenchMpc (docs/controller.md, 4. Measured).
    const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    std::vector<Eigen::Vector3d> starts, goals;
    std::vector<control::ControlledDrone> drones(static_cast<std::size_t>(n));
    std::vector<control::ControlCommand> commands(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        starts.emplace_back(0.6 * (i - 0.5 * (n - 1)), -0.5, 0.5);
        goals.emplace_back((i % side) - 0.5 * (side - 1), (i / side) - 0.5 * ((n - 1) / side), 1.0);
        drones[static_cast<std::size_t>(i)].position = starts.back();
    }

    const double dt = solver.samplingTime, g = problem.gravity;
    std::vector<double> droneMicros, tickMicros;
    droneMicros.reserve(static_cast<std::size_t>(options.updates) * static_cast<std::size_t>(n));
    tickMicros.reserve(static_cast<std::size_t>(options.updates));
    double minDistance = std::numeric_limits<double>::infinity(), neighbourSum = 0.0;
    int maxNeighbours = 0, rejected = 0, untrusted = 0;
    long long messages = 0, lost = 0;
    for (int k = 0; k < options.updates; ++k) {
        const double t = dt * k;
        for (int i = 0; i < n; ++i) {
            control::ControlledDrone &d = drones[static_cast<std::size_t>(i)];
            const Eigen::Vector3d path = goals[i] - starts[i];
            const double length = path.norm(), travelled = kRamp * t;
            d.referencePosition = travelled >= length ? goals[i] : Eigen::Vector3d(starts[i] + travelled / length * path);
            d.referenceVelocity = travelled >= length ? Eigen::Vector3d::Zero() : Eigen::Vector3d(kRamp / length * path);
        }
        const auto start = std::chrono::steady_clock::now();
        const control::ControllerTick tick = controller.step(t, dt, drones, commands);
        tickMicros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
        messages += tick.shareMessages;
        lost += tick.sharesLost;
        for (int i = 0; i < n; ++i) {
            droneMicros.push_back(controller.droneMicroseconds(i));
            const int neighbours = controller.droneNeighbours(i);
            maxNeighbours = std::max(maxNeighbours, neighbours);
            neighbourSum += neighbours;
            const control::CgmresStatus status = controller.droneReport(i).status;
            rejected += controller.droneReport(i).accepted() ? 0 : 1;
            untrusted += status == control::CgmresStatus::Untrusted ? 1 : 0;
        }
        for (int i = 0; i < n; ++i) {
            control::ControlledDrone &d = drones[static_cast<std::size_t>(i)];
            const control::ControlCommand &u = commands[static_cast<std::size_t>(i)];
            const Eigen::Vector3d a = (u.valid ? Eigen::Vector3d(u.force / problem.mass) : Eigen::Vector3d(0, 0, g))
                                      - Eigen::Vector3d(0.0, 0.0, g);
            d.position += d.velocity * dt + 0.5 * a * dt * dt;
            d.velocity += a * dt;
            d.yaw += u.valid ? u.yawRate * dt : 0.0;
        }
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
                minDistance = std::min(minDistance, (drones[static_cast<std::size_t>(i)].position
                                                     - drones[static_cast<std::size_t>(j)].position).norm());
    }
    double slotError = 0.0;
    for (int i = 0; i < n; ++i)
        slotError = std::max(slotError, (drones[static_cast<std::size_t>(i)].position - goals[i]).norm());

    const double ticks = std::max(1, options.updates);
    QJsonObject result;
    result[QStringLiteral("drones")] = n;
    result[QStringLiteral("sensing_radius_m")] = c.sensingRadius;
    result[QStringLiteral("max_neighbours_setting")] = c.maxNeighbours;
    result[QStringLiteral("pool_size")] = controller.poolSize();
    result[QStringLiteral("drone_update_median_us")] = quantileOf(droneMicros, 0.5);
    result[QStringLiteral("drone_update_p99_us")] = quantileOf(droneMicros, 0.99);
    result[QStringLiteral("tick_median_us")] = quantileOf(tickMicros, 0.5);
    result[QStringLiteral("tick_p99_us")] = quantileOf(tickMicros, 0.99);
    result[QStringLiteral("max_neighbours")] = maxNeighbours;
    result[QStringLiteral("mean_neighbours")] = neighbourSum / (ticks * n);
    result[QStringLiteral("share_messages_per_tick")] = static_cast<double>(messages) / ticks;
    result[QStringLiteral("shares_lost_per_tick")] = static_cast<double>(lost) / ticks;
    result[QStringLiteral("rejected_drone_steps")] = rejected;
    result[QStringLiteral("untrusted_drone_steps")] = untrusted;
    result[QStringLiteral("min_distance_m")] = minDistance;
    result[QStringLiteral("final_max_slot_error_m")] = slotError;
    return result;
}

} // namespace

QJsonObject runDecentralizedMpcBenchmark(const MpcBenchmarkOptions &options, QString *error)
{
    // 1.1 m: the 0.6 m line gives 2 neighbours, the 1 m grid 4 (its diagonals are 1.41 m away);
    // drones crossing between them can sense more, of whom the nearest 6 count.
    const Case cases[] = {{4, 1e4, 0, 1}, {4, 1e4, 0, 2}, {50, 1.1, 6, 1}, {50, 1.1, 6, 2}};
    QJsonArray results;
    for (const Case &c : cases) {
        const QJsonObject one = runCase(c, options, error);
        if (!error->isEmpty())
            return {};
        results.append(one);
    }
    QJsonObject result;
    result[QStringLiteral("benchmark")] = QStringLiteral("mpc");
    result[QStringLiteral("controller")] = QStringLiteral("decentralized_mpc");
    result[QStringLiteral("horizon_steps")] = options.horizonSteps;
    result[QStringLiteral("kmax")] = options.kmax;
    result[QStringLiteral("updates")] = options.updates;
    result[QStringLiteral("speed_reference")] = options.speedReference;
    result[QStringLiteral("cases")] = results;
    // The two goals, from the pool-of-one cases.
    result[QStringLiteral("drone_update_median_us_4_drones")] = results.at(0).toObject().value(QStringLiteral("drone_update_median_us"));
    result[QStringLiteral("tick_median_us_50_drones")] = results.at(2).toObject().value(QStringLiteral("tick_median_us"));
    return result;
}

} // namespace swarm::bench

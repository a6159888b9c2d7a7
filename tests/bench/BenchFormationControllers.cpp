#include "BenchFormationControllers.h"

#include "../control/PointMassSwarm.h"

#include "control/ConsensusController.h"
#include "control/FormationProblemSettings.h"
#include "control/PotentialFieldController.h"

#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

namespace swarm::bench {

// Named, not anonymous: the bench's other files have helpers of the same names in a unity build.
namespace classical {

const control::AccelerationCommand kVehicle{0.029, 9.81, control::FormationProblemSettings{}.maxTilt};
const double kCollisionRadius = control::FormationProblemSettings{}.collisionRadius;
constexpr int kSizes[] = {4, 16, 50};

int gridSide(int drones)
{
    return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(drones))));
}

/// Slot k of a 1 m grid at z = 1 centred on the origin.
Eigen::Vector3d gridSlot(int k, int drones)
{
    const int side = gridSide(drones);
    const double half = 0.5 * (side - 1);
    return {k % side - half, k / side - half, 1.0};
}

/// Nearest-rank quantile q in (0, 1] of `samples` (reordered).
double quantile(std::vector<double> &samples, double q)
{
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
    const auto at = samples.begin() + static_cast<std::ptrdiff_t>(std::clamp<std::size_t>(rank, 1, samples.size()) - 1);
    std::nth_element(samples.begin(), at, samples.end());
    return *at;
}

/// Flies `controller` from the line to the grid for `ticks` and times every step().
QJsonObject flyLineToGrid(control::FormationController &controller, int ticks)
{
    const int n = controller.droneCount();
    std::vector<Eigen::Vector3d> start, targets;
    for (int i = 0; i < n; ++i) {
        start.emplace_back(0.6 * i - 0.3 * (n - 1), -0.5, 0.5);
        targets.push_back(gridSlot(i, n));
    }
    control::test::PointMassSwarm swarm(std::move(start));
    std::vector<control::ControlledDrone> drones(static_cast<std::size_t>(n));
    std::vector<control::ControlCommand> out(static_cast<std::size_t>(n));
    std::vector<double> tickMicros;
    tickMicros.reserve(static_cast<std::size_t>(ticks));
    double closest = std::numeric_limits<double>::infinity();
    for (int tick = 0; tick < ticks; ++tick) {
        swarm.observe(drones, targets);
        const auto begin = std::chrono::steady_clock::now();
        controller.step(0.01 * tick, 0.01, drones, out);
        tickMicros.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count());
        swarm.advance(out, 0.01);
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
                closest = std::min(closest, (swarm.position[i] - swarm.position[j]).norm());
    }
    const double tickMedian = quantile(tickMicros, 0.5);
    const double tickP99 = quantile(tickMicros, 0.99);
    return {{QStringLiteral("drones"), n},
            {QStringLiteral("median_us"), tickMedian / n},
            {QStringLiteral("p99_us"), tickP99 / n},
            {QStringLiteral("tick_median_us"), tickMedian},
            {QStringLiteral("tick_p99_us"), tickP99},
            {QStringLiteral("final_worst_error_m"), swarm.worstError(targets)},
            {QStringLiteral("min_distance_m"), closest}};
}

/// Undirected 4-neighbour graph of the grid slots (weight 1).
Eigen::MatrixXd gridGraph(int drones)
{
    const int side = gridSide(drones);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(drones, drones);
    for (int k = 0; k < drones; ++k) {
        if (k % side + 1 < side && k + 1 < drones)
            a(k, k + 1) = a(k + 1, k) = 1.0;
        if (k + side < drones)
            a(k, k + side) = a(k + side, k) = 1.0;
    }
    return a;
}

/// One run per size; the top level repeats the 4-drone run's per-drone median and p99.
QJsonObject runSizes(const QString &controller, const MpcBenchmarkOptions &options, QString *error,
                     const std::function<Result<std::unique_ptr<control::FormationController>>(int)> &make)
{
    if (options.updates < 1) {
        *error = QStringLiteral("--updates: expected at least 1 tick");
        return {};
    }
    QJsonArray runs;
    for (const int n : kSizes) {
        Result<std::unique_ptr<control::FormationController>> created = make(n);
        if (!created) {
            *error = created.error().toString();
            return {};
        }
        runs.append(flyLineToGrid(*created.value(), options.updates));
    }
    const QJsonObject four = runs.first().toObject();
    return {{QStringLiteral("controller"), controller},
            {QStringLiteral("updates"), options.updates},
            {QStringLiteral("median_us"), four.value(QStringLiteral("median_us"))},
            {QStringLiteral("p99_us"), four.value(QStringLiteral("p99_us"))},
            {QStringLiteral("runs"), runs}};
}

template <typename Controller>
Result<std::unique_ptr<control::FormationController>> asController(Result<std::unique_ptr<Controller>> created)
{
    if (!created)
        return created.error();
    return std::unique_ptr<control::FormationController>(std::move(created).value());
}

} // namespace classical

QJsonObject runPotentialFieldBenchmark(const MpcBenchmarkOptions &options, QString *error)
{
    return classical::runSizes(QStringLiteral("potential_field"), options, error, [](int n) {
        return classical::asController(control::PotentialFieldController::create(
            n, control::PotentialFieldSettings{}, classical::kVehicle, classical::kCollisionRadius));
    });
}

QJsonObject runConsensusBenchmark(const MpcBenchmarkOptions &options, QString *error)
{
    QJsonObject result;
    for (const control::ConsensusForm form : {control::ConsensusForm::Continuous, control::ConsensusForm::Discrete}) {
        control::ConsensusSettings settings;
        settings.form = form;
        const QJsonObject one = classical::runSizes(QStringLiteral("consensus"), options, error, [&](int n) {
            const Eigen::VectorXd everyone = Eigen::VectorXd::Constant(n, settings.referenceWeight);
            return classical::asController(
                control::ConsensusController::create(classical::gridGraph(n), everyone, settings, classical::kVehicle));
        });
        if (!error->isEmpty())
            return {};
        if (form == control::ConsensusForm::Continuous)
            result = one;
        result.insert(control::consensusFormName(form), one.value(QStringLiteral("runs")));
    }
    result.remove(QStringLiteral("runs"));
    return result;
}

} // namespace swarm::bench

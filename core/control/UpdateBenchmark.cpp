#include "control/UpdateBenchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace swarm::control {

UpdateTiming benchmarkClosedLoop(CgmresSolver &solver, const ConstVectorRef &x0, double t0,
                                 int updates, const PlantStep &plant)
{
    using Clock = std::chrono::steady_clock;
    UpdateTiming timing;
    if (updates <= 0)
        return timing;

    const OptimalControlProblem &problem = solver.problem();
    const double dt = solver.settings().samplingTime;
    std::vector<double> samples(static_cast<std::size_t>(updates));
    Eigen::VectorXd x = x0;
    Eigen::VectorXd dx(problem.nx());
    double t = t0;
    double residualSum = 0.0;

    for (int k = 0; k < updates; ++k) {
        const auto start = Clock::now();
        const CgmresReport report = solver.update(t, x);
        const auto stop = Clock::now();
        samples[static_cast<std::size_t>(k)] =
            std::chrono::duration<double, std::micro>(stop - start).count();

        if (!report.accepted())
            ++timing.rejected;
        else if (!report.trusted())
            ++timing.untrusted;
        residualSum += report.optimalityResidual;
        timing.maxResidual = std::max(timing.maxResidual, report.optimalityResidual);
        timing.finalResidual = report.optimalityResidual;

        if (plant) {
            plant(t, solver.input(), x);
        } else {
            problem.dynamics(t, x, solver.input(), dx);
            x += dt * dx;
        }
        t += dt;
    }

    timing.updates = updates;
    timing.finalState = x;
    timing.meanResidual = residualSum / updates;
    double sum = 0.0;
    for (double s : samples)
        sum += s;
    timing.meanMicroseconds = sum / updates;
    std::sort(samples.begin(), samples.end());
    auto quantile = [&samples](double q) {
        const auto index = static_cast<std::size_t>(std::floor(q * static_cast<double>(samples.size() - 1)));
        return samples[index];
    };
    timing.medianMicroseconds = quantile(0.5);
    timing.p99Microseconds = quantile(0.99);
    timing.maxMicroseconds = samples.back();
    return timing;
}

} // namespace swarm::control

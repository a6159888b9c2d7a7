#pragma once

#include "BenchMpc.h"

#include <QJsonObject>
#include <QString>

namespace swarm::bench {

/**
 * The classical formation controllers of thesis §4.3 in closed loop on point masses (the plant
 * they are designed on, tests/control/PointMassSwarm.h): drones start at rest on a line 0.6 m apart at
 * z = 0.5 and fly to a 1 m grid at z = 1 (the MPC benchmark's case, docs/controller.md), 100 Hz,
 * for options.updates ticks, at 4, 16 and 50 drones (options.drones is not used). Each tick times
 * the controller's step(); per drone is the tick's time divided by the drone count. Each size
 * reports median_us and p99_us per drone and per tick, the worst final slot error and the
 * minimum inter-drone distance over the flight; the top level repeats the 4-drone figures
 * (median_us, p99_us) for the smoke test and summaries.
 */
QJsonObject runPotentialFieldBenchmark(const MpcBenchmarkOptions &options, QString *error);

/// The same for the Laplacian consensus, both forms (continuous, discrete), on the grid's
/// 4-neighbour graph (undirected, weight 1) with every drone seeing the reference (weight 2, the
/// default), so the offsets converge; the top level has the continuous form's 4-drone figures.
QJsonObject runConsensusBenchmark(const MpcBenchmarkOptions &options, QString *error);

} // namespace swarm::bench

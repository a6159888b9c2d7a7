#pragma once

#include "BenchMpc.h"

#include <QJsonObject>
#include <QString>

namespace swarm::bench {

/**
 * `swarmstation-bench mpc --controller decentralized_mpc` (docs/controller.md, "Decentralized MPC"):
 * the closed loop of BenchMpc (line -> grid along references ramping at 0.5 m/s, 100 Hz, the
 * formation model integrated exactly) flown by control::DecentralizedMpcController, for two cases:
 * 4 drones with unlimited sensing, and 50 drones with a 1.1 m sensing radius and at most 6
 * neighbours each (maxNeighbours; the largest count seen is reported), each
 * with a worker pool of 1 and of 2 threads. Per case: the per-drone update time (sense, receive,
 * solve, publish; median and p99 over drones and ticks), the whole tick (median, p99), neighbour
 * and share counts, rejected and untrusted drone steps, and the formation figures. Uses
 * options.horizonSteps, options.kmax, options.updates and options.speedReference.
 */
QJsonObject runDecentralizedMpcBenchmark(const MpcBenchmarkOptions &options, QString *error);

} // namespace swarm::bench

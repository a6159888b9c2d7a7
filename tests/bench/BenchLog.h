#pragma once

#include <QStringList>

namespace swarm::bench {

/// `swarmstation-bench store`: the two run-store timings that used to be asserts in tst_runstore and
/// tst_formationmetrics (docs/building.md: timing goals live in the benchmarks). Parses its own
/// options, prints the figures (one JSON object with --json) and returns the exit code.
///  - metrics: computeRunMetrics over a 60 s run of 4 drones at 100 Hz (24,000 sample rows and
///    6,000 timing rows, the size docs/metrics.md quotes), milliseconds per call.
///  - visibility: how long after record() ten sample rows become visible to another connection
///    when nobody flushes (the logger's batch latency, RunStoreOptions::maxBatchLatency).
int runStoreBenchmark(const QStringList &arguments);

} // namespace swarm::bench

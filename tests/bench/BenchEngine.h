#pragma once

#include "util/Result.h"

#include <QJsonObject>

#include <cstdint>
#include <optional>

namespace swarm::bench {

/// What `swarmstation-bench engine` runs.
struct EngineBenchmarkOptions
{
    bool realTime = false;
    /// Duration of the figure-eight [s]; none keeps the default mission's (30 s). The
    /// figure-eight is cut to the same share of its loops, so the formation flies at the
    /// default mission's speed; beyond an hour (a mission phase's limit) it is flown as one-hour
    /// legs of whole loops and a remainder. The drones' batteries are sized for the flight.
    std::optional<double> trajectorySeconds;
    std::uint64_t seed = 1;
};

/**
 * The default mission (Mission::builtInDefault) flown by the whole engine on the simulated
 * world through session::SimulatedSession, recording into a temporary run store, as
 * `swarmstation-cli simulate` does.
 *  - Virtual time: wall_seconds, simulated_seconds, realtime_factor, wall_seconds_per_60_s, ticks,
 *    and the process CPU time (cpu_seconds, realtime_factor_cpu), which a loaded machine inflates
 *    less than the wall time.
 *  - Real time (the engine thread paced by the steady clock): the loop period's deviation from
 *    the control period, |period - 0.01 s|, read back from the run's timing table: median, p99
 *    and max in ms, and the overruns (periods longer than two control periods).
 *  - completed: the run finished (its script ran to its end and every drone landed) with no
 *    safety event; status, ended_early and safety_events say which. Memory stays bounded however long the flight: the timing table is streamed into
 *    fixed histograms (1 us bins) rather than read whole.
 * Errors come from the session (mission, store) or from reading the run back.
 */
Result<QJsonObject> runEngineBenchmark(const EngineBenchmarkOptions &options);

} // namespace swarm::bench

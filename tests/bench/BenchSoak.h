#pragma once

#include "util/Result.h"

#include <QJsonObject>

#include <cstdint>

namespace swarm::bench {

struct SoakBenchmarkOptions
{
    double minutes = 60.0; ///< simulated flight, take-off to touchdown, 1-60 (a mission phase's limit)
    std::uint64_t seed = 1;
};

/**
 * A long flight with faults through the whole engine on virtual time: the default mission's
 * figure-eight stretched to fill `minutes`, batteries sized for it, and every simulated minute a
 * mocap dropout of one drone (0.15 s, under the mocap timeout), a radio blackout of every dongle
 * (0.3 s, under the radio timeout), and every fifth minute a mocap loss long enough for the
 * mocap-lost rule (0.5 s: blind descent, recovery, rejoin). The session (world, engine, run store
 * in a temporary file) runs through SimulatedSession::run, the path of `swarmstation-cli
 * simulate`. Reports the peak resident set at every ten simulated minutes and at the end, the
 * non-finite values among the commands sent, the engine's estimates and references and the
 * simulator's true states, and the rejected controller steps. Progress goes to stderr once per
 * simulated minute.
 */
Result<QJsonObject> runSoakBenchmark(const SoakBenchmarkOptions &options);

} // namespace swarm::bench

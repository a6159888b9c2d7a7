#pragma once

#include <QStringList>

namespace swarm::cli {

/// `swarmstation-cli simulate [--mission FILE] [--db FILE] [--realtime] [--seed N] [--json]
/// [--no-packets]`: flies a mission on the simulated world with the engine, records it in the
/// run store and prints the run's formation metrics. arguments[0] is the program name.
/// Exit code 0 when the mission completed and every drone landed, 1 when it flew but did not,
/// kExitFailure (2) on bad input (options, mission file, run store).
int runSimulate(const QStringList &arguments);

} // namespace swarm::cli

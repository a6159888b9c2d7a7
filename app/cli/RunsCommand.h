#pragma once

#include <QStringList>

namespace swarm::cli {

/// `swarmstation-cli runs [--db FILE] [--json]`: the runs of a store; arguments[0] is the program name.
int runRuns(const QStringList &arguments);

} // namespace swarm::cli

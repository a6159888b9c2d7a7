#pragma once

#include <QStringList>

namespace swarm::cli {

/// `swarmstation-cli metrics --run ID [--db FILE] [--threshold M] [--window S] [--json]`: the
/// formation metrics of one run (docs/metrics.md); arguments[0] is the program name.
int runMetrics(const QStringList &arguments);

} // namespace swarm::cli

#pragma once

#include <QStringList>

namespace swarm::cli {

/// `swarmstation-cli simulate ...`; arguments[0] is the program name.
int runSimulate(const QStringList &arguments);

} // namespace swarm::cli

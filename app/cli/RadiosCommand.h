#pragma once

#include <QStringList>

namespace swarm::cli {

/// `swarmstation-cli radios [--json]`: the Crazyradio dongles on this machine (docs/radio.md);
/// arguments[0] is the program name.
int runRadios(const QStringList &arguments);

} // namespace swarm::cli

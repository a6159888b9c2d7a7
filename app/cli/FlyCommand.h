#pragma once

#include "radio/CrazyradioLink.h"

#include <QStringList>

#include <cstdio>

namespace swarm::cli {

/// `swarmstation-cli fly --mission FILE (--server HOST [Motive options] | --simulate) [--db FILE]
/// [--yes] [--json]`: connects the mission's Crazyradios and the Motive server (or the simulated
/// world), prints every drone's pre-flight checklist, asks the operator to authorise the drones
/// that passed (or takes --yes), flies the mission with them, records it in the run store and
/// prints the run's formation metrics as `simulate` does. Ctrl-C lands every drone, a second one
/// stops the motors. Exit code 0 when the run finished, 1 when it flew but did not, 2 when
/// nothing took off (a failed check, the operator's no) or on bad input.
int runFly(const QStringList &arguments);

/// What fly talks to besides its options; tests put emulated dongles and captured output here.
struct FlyEnvironment
{
    radio::CrazyradioLink::TransportFactory transports; ///< empty: the real Crazyradios through libusb
    std::FILE *out = stdout;
    std::FILE *err = stderr;
    int input = 0; ///< file descriptor of the operator's answer (standard input)
};

int runFly(const QStringList &arguments, const FlyEnvironment &environment);

} // namespace swarm::cli

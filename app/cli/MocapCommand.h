#pragma once

#include <QStringList>

namespace swarm::cli {

/// `swarmstation-cli mocap listen --server HOST [--local ADDR] [--multicast|--unicast]
/// [--command-port N] [--data-port N] [--seconds S] [--timeout MS] [--json]`: connects to a
/// Motive server with the NatNet client (docs/mocap.md) and prints the server info, the frame
/// rate and every rigid body's pose (z-up world frame, metres) once per second, or one JSON
/// object at the end. arguments[0] is the program name. Exit code 0 when frames arrived, 1 when
/// the server did not answer or sent no frames, kExitFailure (2) on bad usage.
int runMocap(const QStringList &arguments);

} // namespace swarm::cli

#pragma once

// The Motive server's options, the same for `mocap listen` and `fly`: --server, --local,
// --multicast/--unicast, --command-port, --data-port, --timeout (docs/mocap.md).

#include "mocap/NatNetSettings.h"
#include "util/Result.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QList>

namespace swarm::cli {

QList<QCommandLineOption> natNetOptions();

/// The settings those options give; --server is required. Errors name the option.
Result<mocap::NatNetSettings> readNatNetSettings(const QCommandLineParser &parser);

} // namespace swarm::cli

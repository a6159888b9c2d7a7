#pragma once

#include <QStringList>

namespace swarm::cli {

/// `swarmstation-cli import-crazyswarm FILE --out MISSION [--rigid-body-ids name|address|order]
/// [--force] [--json]`: a Crazyswarm2 swarm file (crazyflies.yaml) becomes a mission file
/// (mission::CrazyswarmImport, docs/missions.md); arguments[0] is the program name.
int runImportCrazyswarm(const QStringList &arguments);

} // namespace swarm::cli

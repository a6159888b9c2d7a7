#pragma once

#include <QString>

namespace swarm::session {

/// Where the run store lives unless a file is given: one per user, shared by the GUI and the CLI
/// (QStandardPaths::GenericDataLocation + "/swarmstation/runs.db", e.g.
/// ~/.local/share/swarmstation/runs.db; $XDG_DATA_HOME moves it).
QString defaultRunStorePath();

/// Where reports of the runs in the store at `runStorePath` are written: a "reports" folder
/// beside it, ~/.local/share/swarmstation/reports for the default store.
QString reportDirectoryFor(const QString &runStorePath);

} // namespace swarm::session

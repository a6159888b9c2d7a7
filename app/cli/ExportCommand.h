#pragma once

#include <QStringList>

namespace swarm::cli {

/// `swarmstation-cli export --run ID --csv DIR [--db FILE] [--force] [--json]`: one CSV file
/// per table of the run, for pandas, Matlab or a spreadsheet; arguments[0] is the program name.
int runExport(const QStringList &arguments);

} // namespace swarm::cli

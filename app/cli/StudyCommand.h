#pragma once

#include <QStringList>

namespace swarm::cli {

/// `swarmstation-cli study --missions F... --controllers K... --drones 4,9,16,25,50 --seeds N
/// [--faults] [--db FILE] [--out report.html] [--threads N] [--name NAME] [--json]`: flies every cell of the
/// comparison study (docs/study.md) in virtual time on parallel worker threads, records each as a
/// run of the study in the run store, prints one line per cell and the study id, and writes the report
/// (report::writeStudyReport). arguments[0] is the program name. Exit code 0 when every cell that could fly finished, 1
/// when some cell did not, kExitFailure (2) on bad input (options, mission files, run store).
int runStudy(const QStringList &arguments);

} // namespace swarm::cli

#include "report/ReportLogging.h"

namespace swarm::report {

// Warnings by default: the CLI prints one line; QT_LOGGING_RULES="swarm.report=true" shows more.
Q_LOGGING_CATEGORY(lcReport, "swarm.report", QtWarningMsg)

} // namespace swarm::report

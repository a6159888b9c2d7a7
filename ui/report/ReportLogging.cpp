#include "report/ReportLogging.h"

namespace swarm::report {

Q_LOGGING_CATEGORY(lcReport, "swarm.report")

} // namespace swarm::report

#pragma once

#include <QLoggingCategory>

namespace swarm::report {

Q_DECLARE_LOGGING_CATEGORY(lcReport) ///< "swarm.report"

} // namespace swarm::report

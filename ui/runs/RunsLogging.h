#pragma once

#include <QLoggingCategory>

namespace swarm::ui {

Q_DECLARE_LOGGING_CATEGORY(lcRuns) ///< "swarm.ui.runs"

} // namespace swarm::ui

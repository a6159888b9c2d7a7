#include "runs/RunsLogging.h"

namespace swarm::ui {

Q_LOGGING_CATEGORY(lcRuns, "swarm.ui.runs")

} // namespace swarm::ui

#include "main/UiLogging.h"

namespace swarm::ui {

Q_LOGGING_CATEGORY(lcUi, "swarm.ui")

} // namespace swarm::ui

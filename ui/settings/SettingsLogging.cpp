#include "settings/SettingsLogging.h"

namespace swarm::ui {

Q_LOGGING_CATEGORY(lcSettings, "swarm.ui.settings")

} // namespace swarm::ui

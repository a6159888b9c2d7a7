#pragma once

#include <QLoggingCategory>

namespace swarm::ui {

Q_DECLARE_LOGGING_CATEGORY(lcSettings) ///< "swarm.ui.settings"

} // namespace swarm::ui

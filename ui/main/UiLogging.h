#pragma once

#include <QLoggingCategory>

namespace swarm::ui {

Q_DECLARE_LOGGING_CATEGORY(lcUi) ///< "swarm.ui": the main window and its session

} // namespace swarm::ui

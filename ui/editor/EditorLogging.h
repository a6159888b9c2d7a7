#pragma once

#include <QLoggingCategory>

namespace swarm::ui {

Q_DECLARE_LOGGING_CATEGORY(lcEditor) ///< "swarm.ui.editor"

} // namespace swarm::ui

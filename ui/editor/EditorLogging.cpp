#include "editor/EditorLogging.h"

namespace swarm::ui {

Q_LOGGING_CATEGORY(lcEditor, "swarm.ui.editor")

} // namespace swarm::ui

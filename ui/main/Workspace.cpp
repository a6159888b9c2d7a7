#include "main/Workspace.h"

#include "main/SessionController.h"

namespace swarm::ui {

Workspace::Workspace(SessionController &controller, QWidget *parent) : QTabWidget(parent), m_controller(controller)
{
    setObjectName(QStringLiteral("workspace"));
    setDocumentMode(true);
}

} // namespace swarm::ui

#include "main/Workspace.h"

#include "editor/FormationEditor.h"
#include "main/SessionController.h"

#include <QScrollArea>

namespace swarm::ui {

Workspace::Workspace(SessionController &controller, QWidget *parent)
    : QTabWidget(parent), m_controller(controller), m_editor(new FormationEditor(this))
{
    setObjectName(QStringLiteral("workspace"));
    setDocumentMode(true);
    addView(m_editor, QStringLiteral("Formation editor"));

    // On the ground the applied formation is the one the next go-to-formation flies; in flight
    // the engine re-assigns the slots and the MPC's collision terms keep the drones apart.
    connect(m_editor, &FormationEditor::applyRequested, &m_controller, &SessionController::changeFormation);
    connect(&m_controller, &SessionController::sessionStarted, this, &Workspace::sessionStarted);
    connect(&m_controller, &SessionController::sessionStopped, this, &Workspace::sessionStopped);
    if (m_controller.running())
        sessionStarted();
}

void Workspace::addView(QWidget *view, const QString &title)
{
    auto *scroll = new QScrollArea(this);
    scroll->setObjectName(view->objectName() + QStringLiteral("Scroll"));
    scroll->setWidget(view);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    addTab(scroll, title);
}

void Workspace::sessionStarted()
{
    const mission::Mission &mission = m_controller.mission();
    QStringList names;
    for (const mission::DroneEntry &d : mission.drones)
        names << d.name;
    m_editor->setDroneNames(names);
    m_editor->setGeofence(mission.safety.geofence);
    m_editor->setFormation(m_controller.formation());
    m_editor->setDroneCount(static_cast<int>(mission.drones.size()));
    m_editor->setApplyAllowed(true);
}

void Workspace::sessionStopped()
{
    m_editor->setApplyAllowed(false, QStringLiteral("The simulation is stopped: Run > Restart simulation starts a new one."));
}

} // namespace swarm::ui

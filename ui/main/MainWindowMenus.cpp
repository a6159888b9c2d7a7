// MainWindow: the menu bar (File, Run, View) and the controller settings it opens. The Run menu shows the same actions as the flight
// controls, so a command is enabled, and explained, the same way in both places.

#include "main/ConnectionStrip.h"
#include "main/EmergencyStopButton.h"
#include "main/SessionController.h"
#include "editor/FormationEditor.h"
#include "settings/ControllerSettingsDialog.h"
#include "main/FlightActions.h"
#include "main/MainWindow.h"
#include "main/Workspace.h"

#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QStatusBar>

namespace swarm::ui {

void MainWindow::updateGroundOnlyActions()
{
    bool flying = false;
    for (const engine::DroneSample &d : m_controller.snapshot().drones)
        flying = flying || engine::isAirborne(d.state);
    // In flight Space and Esc stop from any dialog too (StopKeys).
    m_stop->setSwarmActive(flying);
    // A new mission or backend restarts the session: on the ground only.
    m_openAction->setEnabled(!flying);
    m_strip->setBackendChangeAllowed(!flying, QStringLiteral("Not now: land first; another backend starts a new run."));
    m_openAction->setToolTip(flying ? QStringLiteral("Not now: land first; a new mission restarts the simulation.")
                                    : QStringLiteral("Load a mission JSON file and restart the simulation on it."));
    const bool available = m_controller.running();
    m_settingsAction->setEnabled(available);
    m_settingsAction->setToolTip(available
            ? QStringLiteral("MPC parameters and formation taxonomy: applied at the next go-to-formation, or at once "
                             "while the formation flies.")
            : QStringLiteral("Not now: the simulation is stopped."));
}

void MainWindow::editControllerSettings()
{
    ControllerSettingsDialog dialog(this);
    dialog.setSettings(m_controller.mission().controller);
    dialog.setTaxonomy(m_controller.formation().taxonomy);
    if (dialog.exec() != QDialog::Accepted)
        return;
    if (Status applied = m_controller.applyController(dialog.settings(), dialog.taxonomy()); !applied) {
        showError(QStringLiteral("Cannot apply the controller settings"), applied.error().toString());
        return;
    }
    // The editor checks slots with the mission's one collision radius, R_r.
    m_workspace->formationEditor()->setCollisionRadius(dialog.settings().problem.collisionRadius);
    // The engine says in the event log whether they apply now or at the next go-to-formation
    // (command.set_controller), or why not (command.refused).
    statusBar()->showMessage(QStringLiteral("Controller settings sent to the engine: see the event log."));
}

void MainWindow::createMenus()
{
    QMenu *file = m_menuBar->addMenu(QStringLiteral("&File"));
    file->setToolTipsVisible(true);
    m_openAction = file->addAction(QStringLiteral("&Open mission…"));
    m_openAction->setObjectName(QStringLiteral("openMissionAction"));
    m_openAction->setShortcut(QKeySequence::Open);
    m_openAction->setStatusTip(QStringLiteral("Load a mission JSON file and restart the simulation on it."));
    connect(m_openAction, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, QStringLiteral("Open mission"), QString(),
            QStringLiteral("Missions (*.json);;All files (*)"));
        if (!path.isEmpty())
            openMission(path);
    });
    file->addSeparator();
    QAction *quit = file->addAction(QStringLiteral("&Quit"));
    quit->setObjectName(QStringLiteral("quitAction"));
    quit->setShortcut(QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &QWidget::close);

    QMenu *run = m_menuBar->addMenu(QStringLiteral("&Run"));
    run->setToolTipsVisible(true); // the "why not" of a disabled command
    run->addAction(m_actions->connectAction());
    run->addAction(m_actions->disconnectAction());
    run->addAction(m_actions->authoriseAction());
    run->addAction(m_actions->armAction());
    run->addAction(m_actions->disarmAction());
    run->addAction(m_actions->takeOffAction());
    run->addAction(m_actions->goToFormationAction());
    run->addSeparator();
    run->addAction(m_actions->holdAction());
    run->addAction(m_actions->landAction());
    run->addAction(m_actions->stopAction());
    run->addAction(m_actions->restartAction());
    run->addSeparator();
    QAction *stop = run->addAction(QStringLiteral("&Emergency stop (Space, Esc)"));
    stop->setObjectName(QStringLiteral("emergencyStopAction"));
    // No shortcut here: Space and Esc belong to the button's application-wide shortcuts.
    connect(stop, &QAction::triggered, m_stop, &EmergencyStopButton::emergencyStopRequested);
    run->addSeparator();
    m_settingsAction = run->addAction(QStringLiteral("Controller &settings…"));
    m_settingsAction->setObjectName(QStringLiteral("controllerSettingsAction"));
    connect(m_settingsAction, &QAction::triggered, this, &MainWindow::editControllerSettings);
    QAction *restart = run->addAction(QStringLiteral("&Restart simulation"));
    restart->setObjectName(QStringLiteral("restartAction"));
    restart->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    restart->setStatusTip(QStringLiteral("Finish this run and start the mission again on a fresh simulated swarm "
                                         "(asks first while drones fly)."));
    connect(restart, &QAction::triggered, this, &MainWindow::restartSimulation);

    QMenu *view = m_menuBar->addMenu(QStringLiteral("&View"));
    view->addAction(m_flightDock->toggleViewAction());
    view->addAction(m_checklistDock->toggleViewAction());
    view->addAction(m_eventDock->toggleViewAction());
}

} // namespace swarm::ui

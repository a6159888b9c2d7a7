#include "main/Workspace.h"

#include "editor/FormationEditor.h"
#include "main/SessionController.h"
#include "plots/LivePlots.h"
#include "runs/RunsBrowser.h"
#include "scene/SceneView.h"

#include <QResizeEvent>
#include <QScrollArea>

namespace swarm::ui {

namespace {

/// A view's frame inside its scroll area. QScrollArea gives a height-for-width widget (a layout
/// with a word-wrapped label is one) its preferred height for the width, not the viewport's: the
/// formation editor then scrolled in a tab it fits. This frame has no layout and no
/// height-for-width, so it gets the viewport's size, at least the view's minimum, and passes it on.
class ViewFrame : public QWidget
{
public:
    explicit ViewFrame(QWidget *view) : m_view(view) { view->setParent(this); }

    QSize minimumSizeHint() const override { return m_view->minimumSizeHint(); }
    QSize sizeHint() const override { return m_view->sizeHint(); }

protected:
    void resizeEvent(QResizeEvent *event) override { m_view->setGeometry(QRect(QPoint(0, 0), event->size())); }

private:
    QWidget *m_view;
};

} // namespace

Workspace::Workspace(SessionController &controller, QWidget *parent)
    : QTabWidget(parent), m_controller(controller), m_scene(new SceneView(this)), m_plots(new LivePlots(this)),
      m_editor(new FormationEditor(this)), m_runs(new RunsBrowser(this))
{
    setObjectName(QStringLiteral("workspace"));
    setDocumentMode(true);
    addView(m_scene, QStringLiteral("Scene"), QStringLiteral("The swarm from above (x-y) and from the side (x-z), live."));
    addView(m_plots, QStringLiteral("Live plots"), QStringLiteral("Positions against references, deviations, commands and controller timing."));
    addView(m_editor, QStringLiteral("Formation editor"), QStringLiteral("Design a formation and apply it to the swarm."));
    addView(m_runs, QStringLiteral("Runs"), QStringLiteral("The recorded runs with their formation metrics, reports and exports."));

    connect(&m_controller, &SessionController::snapshotUpdated, this, [this](const engine::EngineSnapshot &snapshot) {
        m_scene->setSnapshot(snapshot);
        m_plots->append(snapshot);
    });
    connect(&m_controller, &SessionController::formationChanged, m_scene, &SceneView::setFormation);
    // On the ground the applied formation is the one the next go-to-formation flies; in flight
    // the engine re-assigns the slots and the MPC's collision terms keep the drones apart.
    connect(m_editor, &FormationEditor::applyRequested, &m_controller, &SessionController::changeFormation);
    connect(&m_controller, &SessionController::sessionStarted, this, &Workspace::sessionStarted);
    connect(&m_controller, &SessionController::sessionStopped, this, &Workspace::sessionStopped);
    if (m_controller.running())
        sessionStarted();
}

void Workspace::addView(QWidget *view, const QString &title, const QString &toolTip)
{
    auto *scroll = new QScrollArea(this);
    scroll->setObjectName(view->objectName() + QStringLiteral("Scroll"));
    scroll->setWidget(new ViewFrame(view));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    setTabToolTip(addTab(scroll, title), toolTip);
}

void Workspace::sessionStarted()
{
    const mission::Mission &mission = m_controller.mission();
    QStringList names;
    for (const mission::DroneEntry &d : mission.drones)
        names << d.name;

    m_scene->setDroneNames(names);
    m_scene->setGeofence(mission.safety.geofence);
    m_scene->setCollisionRadius(mission.controller.problem.collisionRadius);
    m_scene->setFormation(m_controller.formation());

    m_plots->clear();
    m_plots->setDroneNames(names);

    m_editor->setDroneNames(names);
    m_editor->setGeofence(mission.safety.geofence);
    m_editor->setCollisionRadius(mission.controller.problem.collisionRadius);
    m_editor->setFormation(m_controller.formation());
    m_editor->setDroneCount(static_cast<int>(mission.drones.size()));
    m_editor->setApplyAllowed(true);

    const QString db = m_controller.databasePath();
    if (db.isEmpty())
        return;
    if (m_runs->database() != db)
        m_runs->setDatabase(db);
    else
        m_runs->refresh(); // the new run appears
}

void Workspace::sessionStopped()
{
    m_editor->setApplyAllowed(false, QStringLiteral("The simulation is stopped: Run > Restart simulation starts a new one."));
    // The run just finished: its final metrics. setDatabase, not refresh: RunsBrowser keeps the
    // metrics it computed while the run was still recording, and refresh would show those.
    if (!m_runs->database().isEmpty())
        m_runs->setDatabase(m_runs->database());
}

} // namespace swarm::ui

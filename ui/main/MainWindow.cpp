#include "main/MainWindow.h"

#include "main/ConnectionStrip.h"
#include "main/EmergencyStopButton.h"
#include "main/EventLogModel.h"
#include "main/EventLogView.h"
#include "main/FlightActions.h"
#include "main/FlightControls.h"
#include "main/HardwareSettings.h"
#include "main/HardwareSetupDialog.h"
#include "main/PreflightChecklist.h"
#include "main/SortieReport.h"
#include "main/SortieWatch.h"
#include "main/SessionController.h"
#include "main/SwarmPanel.h"
#include "main/SwarmStatusLine.h"
#include "main/SwarmTableModel.h"
#include "main/UiLogging.h"
#include "main/WindowSettings.h"
#include "main/Workspace.h"
#include "runs/RunsBrowser.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace swarm::ui {

MainWindow::MainWindow(SessionController &controller, QWidget *parent)
    : QMainWindow(parent), m_controller(controller), m_swarmModel(new SwarmTableModel(this)),
      m_eventModel(new EventLogModel(this)), m_actions(new FlightActions(controller, *m_swarmModel, this)),
      m_sortie(new SortieWatch(this))
{
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(QGuiApplication::applicationDisplayName());
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    // The menu bar and the top bar (connection strip, emergency stop) are the menu widget, so
    // they span the whole width above the docks and no dock or toolbar menu can hide the stop.
    auto *top = new QWidget(this);
    auto *topLayout = new QVBoxLayout(top);
    topLayout->setContentsMargins(0, 0, 0, 0);
    topLayout->setSpacing(2);
    m_menuBar = new QMenuBar(top);
    topLayout->addWidget(m_menuBar);
    topLayout->addWidget(createTopBar());
    topLayout->addWidget(new SwarmStatusLine(m_controller, *m_swarmModel, top));
    setMenuWidget(top);

    auto *central = new QWidget(this);
    auto *layout = new QVBoxLayout(central);
    layout->setContentsMargins(6, 6, 6, 0);
    m_workspace = new Workspace(m_controller, central);
    m_swarmPanel = new SwarmPanel(*m_swarmModel, central);
    m_splitter = new QSplitter(Qt::Vertical, central);
    m_splitter->setObjectName(QStringLiteral("mainSplitter"));
    m_splitter->setChildrenCollapsible(false);
    m_splitter->addWidget(m_workspace);
    m_splitter->addWidget(m_swarmPanel);
    m_splitter->setStretchFactor(0, 3);
    m_splitter->setStretchFactor(1, 1);
    // No views built yet: the swarm table takes the whole middle rather than an empty tab bar.
    m_workspace->setVisible(m_workspace->count() > 0);
    layout->addWidget(m_splitter, 1);
    setCentralWidget(central);

    createDocks();
    createMenus();
    wireSession();
    // Keyboard shortcuts of the actions work with the menus closed and from any dock.
    for (QAction *action : m_actions->all())
        addAction(action);
    for (QAction *action : m_swarmPanel->actions())
        addAction(action);

    m_firstStart = !windowSettings::restore(*this, *m_splitter);
    if (m_firstStart)
        windowSettings::applyFirstStartGeometry(*this);
    m_flightControls->takeOffHeight()->setValue(windowSettings::takeOffHeight(m_actions->takeOffHeight()));
    statusBar()->showMessage(QStringLiteral("Simulated swarm. Space or Esc: emergency stop."));
    if (m_controller.running())
        sessionStarted();
}

MainWindow::~MainWindow() = default;

QWidget *MainWindow::createTopBar()
{
    auto *bar = new QWidget(this);
    auto *layout = new QHBoxLayout(bar);
    layout->setContentsMargins(6, 0, 6, 4);
    m_strip = new ConnectionStrip(bar);
    m_stop = new EmergencyStopButton(bar);
    layout->addWidget(m_strip, 1);
    layout->addWidget(m_stop);
    return bar;
}

void MainWindow::createDocks()
{
    m_flightControls = new FlightControls(*m_actions, this);
    auto *scroll = new QScrollArea(this);
    scroll->setObjectName(QStringLiteral("flightControlsScroll"));
    scroll->setWidget(m_flightControls);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    // Never sideways: wide enough for the buttons' texts and a vertical scroll bar, which only
    // a window lower than 800 px needs.
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_flightDock = new QDockWidget(QStringLiteral("Flight controls"), this);
    m_flightDock->setObjectName(QStringLiteral("flightControlsDock"));
    m_flightDock->setWidget(scroll);
    m_flightDock->setMinimumWidth(m_flightControls->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width() + 4);
    addDockWidget(Qt::RightDockWidgetArea, m_flightDock);
    // The flight controls take the right side from the top bar to the status bar: every flight
    // button in view at 800 px high, the event log under the workspace only.
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

    m_checklist = new PreflightChecklist(m_actions->authoriseAction(), this);
    m_checklistDock = new QDockWidget(QStringLiteral("Pre-flight checklist"), this);
    m_checklistDock->setObjectName(QStringLiteral("preflightDock"));
    m_checklistDock->setWidget(m_checklist);
    // On the left, wide enough for the measured values and their limits; the flight controls
    // stay on the right, so the screen reads checklist, swarm, buttons.
    addDockWidget(Qt::LeftDockWidgetArea, m_checklistDock);

    m_eventLog = new EventLogView(*m_eventModel, this);
    m_eventDock = new QDockWidget(QStringLiteral("Event log"), this);
    m_eventDock->setObjectName(QStringLiteral("eventLogDock"));
    m_eventDock->setWidget(m_eventLog);
    addDockWidget(Qt::BottomDockWidgetArea, m_eventDock);
}

void MainWindow::wireSession()
{
    connect(&m_controller, &SessionController::sessionStarted, this, &MainWindow::sessionStarted);
    connect(&m_controller, &SessionController::sessionStopped, this, &MainWindow::sessionStopped);
    connect(&m_controller, &SessionController::snapshotUpdated, this, [this](const engine::EngineSnapshot &snapshot) {
        m_swarmModel->setSnapshot(snapshot);
        m_strip->setSnapshot(snapshot);
        m_checklist->setSnapshot(snapshot);
        m_sortie->setSnapshot(snapshot);
        m_actions->update();
        updateGroundOnlyActions();
        restartWhenLanded();
    });
    connect(&m_controller, &SessionController::eventsArrived, m_eventModel, &EventLogModel::append);
    connect(&m_controller, &SessionController::eventsArrived, this, &MainWindow::reportArming);
    connect(m_strip, &ConnectionStrip::hardwareSetupRequested, this, &MainWindow::showHardwareSetup);
    connect(m_strip, &ConnectionStrip::backendRequested, this, &MainWindow::switchBackend);
    connect(m_swarmModel, &SwarmTableModel::enabledChanged, m_actions, &FlightActions::update);

    connect(m_stop, &EmergencyStopButton::emergencyStopRequested, this, [this] {
        m_controller.emergencyStop();
        // Their firmware supervisor is locked now, on a real Crazyflie as in the simulation:
        // connecting again does not clear it, only a restart does (docs/gui.md, "Restart").
        statusBar()->showMessage(QStringLiteral("EMERGENCY STOP sent to every drone: their firmware is locked. Press Restart drones "
                                                "to reboot them (they reconnect by themselves), then check the pre-flight checklist "
                                                "and Authorise before Take off."));
    });
    connect(m_sortie, &SortieWatch::sortieEnded, this, [this](const std::vector<int> &drones) { sortieEnded(drones); });
    connect(m_swarmPanel, &SwarmPanel::armRequested, this, [this](const std::vector<int> &drones) { m_controller.arm(drones, true); });
    connect(m_swarmPanel, &SwarmPanel::disarmRequested, this, [this](const std::vector<int> &drones) { m_controller.arm(drones, false); });
    connect(m_swarmPanel, &SwarmPanel::takeOffRequested, this,
        [this](const std::vector<int> &drones) { m_controller.takeOff(drones, m_actions->takeOffHeight()); });
    connect(m_swarmPanel, &SwarmPanel::holdRequested, this, [this](const std::vector<int> &drones) { m_controller.hold(drones); });
    connect(m_swarmPanel, &SwarmPanel::landRequested, this, [this](const std::vector<int> &drones) { m_controller.land(drones); });
    connect(m_swarmPanel, &SwarmPanel::stopRequested, this, [this](const std::vector<int> &drones) { m_controller.stopMotors(drones); });
    connect(m_swarmPanel, &SwarmPanel::restartRequested, this, [this](const std::vector<int> &drones) {
        m_controller.restartDrones(drones);
        statusBar()->showMessage(QStringLiteral("Restarting %1 drone(s) over the radio: they connect again by themselves; "
                                                "then Authorise.").arg(drones.size()));
    });
    connect(m_swarmPanel, &SwarmPanel::emergencyStopRequested, this, [this](const std::vector<int> &drones) {
        // An empty selection would mean "every drone" to the engine: never from a per-drone button.
        if (!drones.empty())
            m_controller.emergencyStop(drones);
    });
}

void MainWindow::sessionStarted()
{
    const mission::Mission &mission = m_controller.mission();
    m_swarmModel->setMission(mission);
    m_restartAfterLanding = false;
    m_eventModel->startSession(m_swarmModel->names(), QStringLiteral("— new run %1 —").arg(m_controller.runId()));
    m_checklist->setDrones(m_swarmModel->names());
    m_checklist->setSortieSummary({});
    m_sortie->reset();
    m_strip->setSession(mission, m_controller.databasePath(), m_controller.runId());
    m_actions->update();
    updateGroundOnlyActions();
    const bool hardware = m_controller.backend() == SessionBackend::Hardware;
    m_strip->setHardware(hardware);
    // The application's name last and once: Qt appends the display name to a title that does
    // not end with it (QPlatformWindow::formatWindowTitle), which is where the platforms put it.
    setWindowTitle(QStringLiteral("%1 — run %2 (%3) — %4")
                       .arg(mission.name)
                       .arg(m_controller.runId())
                       .arg(hardware ? QStringLiteral("hardware") : QStringLiteral("simulation"), QGuiApplication::applicationDisplayName()));
}

void MainWindow::reportArming(const std::vector<engine::EngineEvent> &events)
{
    // The firmware's answer to Arm / Disarm, or the engine's refusal with its reason, in the
    // status bar as well as the event log: the operator pressed a button and waits for it.
    for (const engine::EngineEvent &e : events) {
        const bool answer = e.kind == QLatin1String("supervisor.armed") || e.kind == QLatin1String("supervisor.disarmed")
            || e.kind == QLatin1String("supervisor.arming_refused");
        const bool refused = e.kind == QLatin1String("command.refused")
            && (e.message.startsWith(QLatin1String("arm:")) || e.message.startsWith(QLatin1String("disarm:")));
        if (answer || refused)
            statusBar()->showMessage(QStringLiteral("%1: %2").arg(m_swarmModel->names().value(e.drone), e.message));
    }
}

void MainWindow::sessionStopped(const session::SessionResult &result)
{
    m_strip->setStopped(result.runId);
    m_actions->update();
    updateGroundOnlyActions();
}

void MainWindow::sortieEnded(const std::vector<int> &drones)
{
    const QString db = m_controller.databasePath();
    const qint64 run = m_controller.runId();
    if (db.isEmpty() || run <= 0)
        return;
    QStringList flown;
    for (int d : drones)
        flown << m_swarmModel->names().value(d);
    // Bounded, on the logger thread: the landing's last samples must be in the store before the
    // metrics read it. The engine goes on ticking meanwhile.
    if (Status flushed = m_controller.flushRecording(std::chrono::milliseconds(1000)); !flushed)
        qCWarning(lcUi).noquote() << "sortie metrics without the last samples:" << flushed.error().toString();
    Result<log::RunMetrics> metrics = sortieReport::compute(db, run);
    const QString text = metrics ? sortieReport::text(metrics.value(), flown)
                                 : QStringLiteral("Sortie over; no metrics: %1").arg(metrics.error().toString());
    qCInfo(lcUi).noquote() << text;
    m_checklist->setSortieSummary(text);
    // After a stop the status bar keeps what to do next (restart, connect); the summary is
    // under the checklist all the same.
    const bool allLanded = std::all_of(drones.begin(), drones.end(),
        [this](int d) { return m_swarmModel->state(d) == engine::FlightState::Landed; });
    if (allLanded)
        statusBar()->showMessage(text);
    // The runs browser shows the same numbers: setDatabase drops the metrics it cached earlier.
    if (ui::RunsBrowser *runs = m_workspace->runs(); runs && runs->database() == db) {
        runs->setDatabase(db);
        runs->selectRuns({run});
    }
}

bool MainWindow::openMission(const QString &path)
{
    Result<mission::Mission> mission = mission::Mission::fromJsonFile(path);
    if (!mission) {
        showError(QStringLiteral("Cannot open the mission"), mission.error().toString());
        return false;
    }
    if (Status started = m_controller.start(mission.value()); !started) {
        showError(QStringLiteral("Cannot start the mission"), started.error().toString());
        return false;
    }
    statusBar()->showMessage(QStringLiteral("Mission %1 loaded from %2").arg(mission->name, path));
    return true;
}

void MainWindow::restartSimulation()
{
    const int flying = airborneCount();
    if (flying > 0) {
        // A restart drops the swarm where it is: in flight the operator chooses (docs/gui.md,
        // "Restart simulation"). Land all itself never asks: it is an abort level.
        QMessageBox box(QMessageBox::Warning, QStringLiteral("Restart the simulation?"),
            QStringLiteral("%1 of %2 drones are in the air. Restarting now ends this run with them in flight (it is recorded "
                           "as aborted) and starts a fresh swarm on the ground.")
                .arg(flying)
                .arg(m_controller.snapshot().drones.size()),
            QMessageBox::NoButton, this);
        box.setObjectName(QStringLiteral("restartConfirmBox"));
        QPushButton *landFirst = box.addButton(QStringLiteral("Land all, then restart"), QMessageBox::AcceptRole);
        landFirst->setObjectName(QStringLiteral("landThenRestartButton"));
        QPushButton *now = box.addButton(QStringLiteral("Restart now"), QMessageBox::DestructiveRole);
        now->setObjectName(QStringLiteral("restartNowButton"));
        box.addButton(QMessageBox::Cancel)->setObjectName(QStringLiteral("cancelRestartButton"));
        box.setDefaultButton(landFirst);
        box.exec();
        if (box.clickedButton() == landFirst) {
            m_restartAfterLanding = true;
            m_controller.land();
            statusBar()->showMessage(QStringLiteral("Landing every drone; the simulation restarts once they are down."));
            return;
        }
        if (box.clickedButton() != now)
            return;
    }
    restartNow();
}

int MainWindow::airborneCount() const
{
    const std::vector<engine::DroneSample> &drones = m_controller.snapshot().drones;
    return static_cast<int>(std::count_if(drones.begin(), drones.end(), [](const engine::DroneSample &d) {
        return engine::isAirborne(d.state) || d.state == engine::FlightState::Lost;
    }));
}

void MainWindow::restartWhenLanded()
{
    if (!m_restartAfterLanding || airborneCount() > 0)
        return;
    m_restartAfterLanding = false;
    // Not from inside the snapshot's signal: the restart replaces the session that emits it.
    QTimer::singleShot(0, this, &MainWindow::restartNow);
}

void MainWindow::restartNow()
{
    if (Status started = m_controller.restart(); !started)
        showError(QStringLiteral("Cannot restart the simulation"), started.error().toString());
    else
        statusBar()->showMessage(QStringLiteral("Simulation restarted: a fresh swarm, a new run."));
}

void MainWindow::showHardwareSetup()
{
    if (!m_hardwareSetup) {
        m_hardwareSetup = new HardwareSetupDialog(m_controller.mission(), this);
        m_hardwareSetup->setAttribute(Qt::WA_DeleteOnClose);
    }
    m_hardwareSetup->show();
    m_hardwareSetup->raise();
    m_hardwareSetup->activateWindow();
}

void MainWindow::switchBackend(bool hardware)
{
    const mission::Mission mission = m_controller.mission();
    if (!hardware) {
        if (Status started = m_controller.start(mission); !started)
            showError(QStringLiteral("Cannot start the simulation"), started.error().toString());
        return;
    }
    if (Status started = m_controller.startHardware(mission, loadMocapSettings()); !started) {
        // The simulated session has ended already: start it again, so the window keeps a swarm.
        const Status simulated = m_controller.start(mission);
        showError(QStringLiteral("Cannot fly the hardware"),
            started.error().toString() + QStringLiteral("\n\nSetup… checks the radios and the Motive server. ") +
                (simulated ? QStringLiteral("The simulation runs again.") : simulated.error().toString()));
        return;
    }
    statusBar()->showMessage(QStringLiteral("Hardware: run %1 over the Crazyradios, positions from Motive. Connect to fly.")
                                 .arg(m_controller.runId()));
}

void MainWindow::showError(const QString &title, const QString &text)
{
    qCWarning(lcUi).noquote() << title << ":" << text;
    QMessageBox box(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box.setObjectName(QStringLiteral("errorMessageBox"));
    box.exec();
}

void MainWindow::showEvent(QShowEvent *event)
{
    QMainWindow::showEvent(event);
    if (!m_firstStart)
        return;
    m_firstStart = false;
    arrangeDocksForSize();
}

void MainWindow::arrangeDocksForSize()
{
    // First start, at the size the window really got (docs/gui.md, "Layout"). The flight
    // controls keep the right side at the width of their buttons. A window as wide as 1600 px
    // has room for three columns: the checklist on the left, a quarter of the width. Narrower
    // (1280 x 800), the checklist's measured values and limits would be cut there and the
    // workspace squeezed, and side by side with the event log under the workspace both would
    // cut their texts: it shares the event log's place as a tab, in front (a session starts on
    // the ground, with connect, checklist and authorise), the event log one click away. Both
    // are read rather than clicked in flight; the flight buttons stay in view.
    const int controls = m_flightDock->minimumWidth();
    resizeDocks({m_flightDock}, {controls}, Qt::Horizontal);
    if (width() < kThreeColumnWidth) {
        addDockWidget(Qt::BottomDockWidgetArea, m_checklistDock);
        tabifyDockWidget(m_eventDock, m_checklistDock);
        m_checklistDock->raise();
    } else {
        resizeDocks({m_checklistDock}, {std::clamp(width() / 4, 300, 480)}, Qt::Horizontal);
    }
    // The event log a fifth of the height, the swarm table what shows every drone, the
    // workspace the rest.
    resizeDocks({m_eventDock}, {std::clamp(height() / 5, 140, 220)}, Qt::Vertical);
    m_splitter->setSizes({m_splitter->height(), 0});
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    windowSettings::save(*this, *m_splitter);
    windowSettings::saveTakeOffHeight(m_actions->takeOffHeight());
    QMainWindow::closeEvent(event);
}

} // namespace swarm::ui

#pragma once

#include <QMainWindow>
#include <QPointer>

#include <vector>

class QDockWidget;
class QMenuBar;
class QSplitter;

namespace swarm::engine {
struct EngineEvent;
}

namespace swarm::session {
struct SessionResult;
}

namespace swarm::ui {

class ConnectionStrip;
class EmergencyStopButton;
class EventLogModel;
class EventLogView;
class FlightActions;
class FlightControls;
class HardwareSetupDialog;
class PreflightChecklist;
class SortieWatch;
class SessionController;
class SwarmPanel;
class SwarmTableModel;
class Workspace;

/// The operator's window. It only assembles: the connection strip and the emergency stop on
/// top, the workspace tabs (scene, plots, editor, runs) over the swarm table in the middle,
/// flight controls, the pre-flight checklist and the event log in docks. Each piece is its own widget; the window wires
/// them to the SessionController and keeps the layout in QSettings.
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(SessionController &controller, QWidget *parent = nullptr);
    ~MainWindow() override;

    /// Reads a mission file and restarts the session on it; a bad file is shown in a message box
    /// naming the file and the field, and the current session goes on. True when it started.
    bool openMission(const QString &path);
    /// Finishes the session and starts a fresh one of the same mission. While a drone is in the
    /// air it asks first (restartConfirmBox): land all, then restart; restart now; or cancel.
    void restartSimulation();
    /// Runs the controller settings dialog; accepted settings go to the engine, which applies
    /// them at the next go-to-formation or at once while the formation flies.
    void editControllerSettings();
    /// Shows the hardware setup (mocap server, radios), not modal; raises it when already open.
    void showHardwareSetup();
    /// Flies the mission on the other backend (a new run, on the ground only). When the hardware
    /// cannot be reached the reason is shown and the simulation starts again.
    void switchBackend(bool hardware);

protected:
    void closeEvent(QCloseEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    QWidget *createTopBar();
    void createDocks();
    void createMenus();
    void wireSession();
    void sessionStarted();
    void sessionStopped(const session::SessionResult &result);
    /// Shows the firmware's answer to an arming request, or its refusal, in the status bar.
    void reportArming(const std::vector<engine::EngineEvent> &events);
    void showError(const QString &title, const QString &text);
    /// Open mission is on only while every drone is on the ground; the stop keys follow too.
    void updateGroundOnlyActions();
    /// Every drone that flew is down: the run's metrics so far, shown under the checklist and
    /// in the runs browser.
    void sortieEnded(const std::vector<int> &drones);
    /// Drones in the air or lost there.
    int airborneCount() const;
    /// After "Land all, then restart": restarts once every drone is down.
    void restartWhenLanded();
    void restartNow();
    /// The docks' places and sizes for the window's size, at the first start.
    void arrangeDocksForSize();
    /// From this width the pre-flight checklist has a column of its own on the left.
    static constexpr int kThreeColumnWidth = 1500;

    SessionController &m_controller;
    SwarmTableModel *m_swarmModel;
    EventLogModel *m_eventModel;
    FlightActions *m_actions;
    QMenuBar *m_menuBar = nullptr;
    ConnectionStrip *m_strip = nullptr;
    EmergencyStopButton *m_stop = nullptr;
    Workspace *m_workspace = nullptr;
    SwarmPanel *m_swarmPanel = nullptr;
    QSplitter *m_splitter = nullptr;
    FlightControls *m_flightControls = nullptr;
    EventLogView *m_eventLog = nullptr;
    PreflightChecklist *m_checklist = nullptr;
    SortieWatch *m_sortie = nullptr;
    QDockWidget *m_checklistDock = nullptr;
    QDockWidget *m_flightDock = nullptr;
    QDockWidget *m_eventDock = nullptr;
    QAction *m_settingsAction = nullptr;
    QAction *m_openAction = nullptr;
    QPointer<HardwareSetupDialog> m_hardwareSetup;
    bool m_restartAfterLanding = false;
    bool m_firstStart = false; ///< nothing saved: size the docks for the screen when first shown
};

} // namespace swarm::ui

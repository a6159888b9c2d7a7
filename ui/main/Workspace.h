#pragma once

#include <QTabWidget>

namespace swarm::ui {

class FormationEditor;
class LivePlots;
class RunsBrowser;
class SceneView;
class SessionController;

/// The central tabs: the views other parts of ui/ provide (scene, live plots, formation editor,
/// runs browser), each fed from the session: snapshots at the controller's 30 Hz, the drones,
/// formation and geofence at each new session, the run store's runs after each run.
class Workspace : public QTabWidget
{
    Q_OBJECT

public:
    explicit Workspace(SessionController &controller, QWidget *parent = nullptr);

    SceneView *scene() const { return m_scene; }
    LivePlots *plots() const { return m_plots; }
    FormationEditor *formationEditor() const { return m_editor; }
    RunsBrowser *runs() const { return m_runs; }

private:
    /// Adds a view as a tab, inside a scroll area: a view wider or taller than the window's share
    /// scrolls instead of forcing the window past a 1280 x 800 screen.
    void addView(QWidget *view, const QString &title, const QString &toolTip);
    /// A new session: its drones, formation and geofence go to every view.
    void sessionStarted();
    void sessionStopped();

    SessionController &m_controller;
    SceneView *m_scene;
    LivePlots *m_plots;
    FormationEditor *m_editor;
    RunsBrowser *m_runs;
};

} // namespace swarm::ui

#pragma once

#include <QTabWidget>

namespace swarm::ui {

class FormationEditor;
class SessionController;

/// The central tabs: the views other parts of ui/ provide (scene, live plots, formation editor,
/// runs browser), each fed from the session. A view is only here once its part is built; the
/// main window hides the tabs while there are none.
class Workspace : public QTabWidget
{
    Q_OBJECT

public:
    explicit Workspace(SessionController &controller, QWidget *parent = nullptr);

    FormationEditor *formationEditor() const { return m_editor; }

private:
    /// Adds a view as a tab, inside a scroll area: a view wider or taller than the window's share
    /// scrolls instead of forcing the window past a 1280 x 800 screen.
    void addView(QWidget *view, const QString &title);
    /// A new session: its drones, formation and geofence go to every view.
    void sessionStarted();
    void sessionStopped();

    SessionController &m_controller;
    FormationEditor *m_editor;
};

} // namespace swarm::ui

#pragma once

#include <QTabWidget>

namespace swarm::ui {

class SessionController;

/// The central tabs: the views other parts of ui/ provide (scene, live plots, formation editor,
/// runs browser), each fed from the session. A view is only here once its part is built; the
/// main window hides the tabs while there are none.
class Workspace : public QTabWidget
{
    Q_OBJECT

public:
    explicit Workspace(SessionController &controller, QWidget *parent = nullptr);

private:
    SessionController &m_controller;
};

} // namespace swarm::ui

#pragma once

#include "main/FlightPreconditions.h"

#include <Eigen/Core>
#include <QAction>
#include <QObject>

#include <vector>

namespace swarm::ui {

class SessionController;
class SwarmTableModel;

/// The swarm commands as QActions, shared by the flight-control buttons and the Run menu so they
/// are enabled together and carry the same "why not" tooltip. Enabled state follows the latest
/// snapshot (FlightPreconditions); triggering one sends the command to the session.
class FlightActions : public QObject
{
    Q_OBJECT

public:
    FlightActions(SessionController &controller, SwarmTableModel &swarm, QObject *parent = nullptr);

    /// Connect opens the links that are closed; Disconnect closes them all, on the ground only
    /// (engine::DisconnectCommand). Each is on according to the links' state, else says why.
    QAction *connectAction() const { return m_connect; }
    QAction *disconnectAction() const { return m_disconnect; }
    /// Authorise the enabled drones whose pre-flight checklist passed (AuthoriseCommand).
    QAction *authoriseAction() const { return m_authorise; }
    /// Arm the enabled drones on the ground / disarm every drone on the ground (ArmCommand):
    /// firmware that needs an explicit arm (Crazyflie 2.1 Brushless) spins only when armed.
    QAction *armAction() const { return m_arm; }
    QAction *disarmAction() const { return m_disarm; }
    QAction *takeOffAction() const { return m_takeOff; }
    QAction *goToFormationAction() const { return m_goToFormation; }
    QAction *holdAction() const { return m_hold; }
    QAction *landAction() const { return m_land; }
    /// Stop all: every drone's motors off now, the supervisor not locked (abort level 3).
    QAction *stopAction() const { return m_stop; }
    /// Restart the drones that are down (on the ground, stopped, locked, crashed) over the radio.
    QAction *restartAction() const { return m_restart; }
    QAction *circleAction() const { return m_circle; }
    QAction *figureEightAction() const { return m_figureEight; }
    /// "Go to point": the formation's reference point to the waypoint of setWaypoint().
    QAction *goToPointAction() const { return m_goToPoint; }
    void setWaypoint(const Eigen::Vector3d &point) { m_waypoint = point; }
    /// Move-pad steps: +x, -x, +y, -y, +z, -z (keys Right, Left, Up, Down, PageUp, PageDown); a
    /// press is one step, a held key moves on until it is let go (JogKeys).
    const std::vector<QAction *> &stepActions() const { return m_steps; }
    /// Every action that needs a keyboard shortcut to work while its menu is closed.
    std::vector<QAction *> all() const;

    double takeOffHeight() const { return m_takeOffHeight; }
    void setTakeOffHeight(double metres)
    {
        m_takeOffHeight = metres;
        update(); // the take-off tooltip names the height
    }

    /// Re-evaluates every precondition (after a snapshot, a change of the enabled drones, or a
    /// new or stopped session).
    void update();

private:
    FlightPreconditions preconditions() const;
    QAction *make(const QString &text, const QString &objectName, const QString &whatItDoes);
    void apply(QAction *action, const Availability &availability);
    void addStep(const QString &text, const QString &objectName, const Eigen::Vector3d &direction, const QKeySequence &key);

    SessionController &m_controller;
    SwarmTableModel &m_swarm;
    QAction *m_connect, *m_disconnect, *m_authorise, *m_arm, *m_disarm, *m_takeOff, *m_goToFormation, *m_hold, *m_land, *m_stop, *m_restart, *m_circle,
        *m_figureEight, *m_goToPoint;
    Eigen::Vector3d m_waypoint = Eigen::Vector3d(0.0, 0.0, 1.0);
    std::vector<QAction *> m_steps;
    std::vector<Eigen::Vector3d> m_stepDirections; ///< of m_steps
    double m_takeOffHeight = 1.0;
};

} // namespace swarm::ui

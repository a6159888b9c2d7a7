#pragma once

#include <QWidget>

class QDoubleSpinBox;
class QToolButton;

namespace swarm::ui {

class FlightActions;

/// The operator's flight buttons, in the order of a flight: connect, arm / disarm all, take off (with its height),
/// go to formation; the abort levels for all drones (hold, land, stop) and restart; the move pad,
/// a waypoint and the trajectory primitives below. Authorise is on the pre-flight checklist
/// (PreflightChecklist). Every button
/// shows one of FlightActions' actions, so its enabled state and tooltip are the action's.
/// Emergency stop is not here: it has its own, always visible button (EmergencyStopButton).
class FlightControls : public QWidget
{
    Q_OBJECT

public:
    explicit FlightControls(FlightActions &actions, QWidget *parent = nullptr);

    QDoubleSpinBox *takeOffHeight() const { return m_height; }

private:
    QWidget *createSequence();
    /// Hold all, land all, stop all, restart drones.
    QWidget *createAbort();
    QWidget *createMovePad();
    /// x, y, z of a waypoint and "Go to point".
    QWidget *createWaypoint();
    QWidget *createTrajectories();
    QToolButton *button(QAction *action, const QString &objectName);

    FlightActions &m_actions;
    QDoubleSpinBox *m_height = nullptr;
    QDoubleSpinBox *m_waypoint[3] = {}; ///< x, y, z; FlightActions holds the point they show
};

} // namespace swarm::ui

#pragma once

#include <QPushButton>

namespace swarm::ui {

class StopKeys;

/// The big red stop: one click, Space or Esc stops every drone's motors at once (one deliberate
/// gesture, no dialog: mavlink/qgroundcontrol#2669). The keys are caught application-wide before
/// any widget or dialog (StopKeys). It lives in the main window itself, never in a dock that could
/// be closed.
class EmergencyStopButton : public QPushButton
{
    Q_OBJECT

public:
    explicit EmergencyStopButton(QWidget *parent = nullptr);

    /// A drone is airborne: Space and Esc then stop even from text fields and
    /// dialogs (StopKeys).
    void setSwarmActive(bool active);

signals:
    /// Clicked, or Space / Esc pressed (StopKeys says where).
    void emergencyStopRequested();

private:
    StopKeys *m_keys;
};

} // namespace swarm::ui

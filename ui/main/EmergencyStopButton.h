#pragma once

#include <QPushButton>

namespace swarm::ui {

/// The big red stop: one click, Space or Esc stops every drone's motors at once (operator UX
/// §4.2: one deliberate gesture, no dialog). The keys are application-wide shortcuts, and they win
/// over the focused widget: a text field or button with focus must not swallow a panic key.
/// It lives in the main window itself, never in a dock that could be closed.
class EmergencyStopButton : public QPushButton
{
    Q_OBJECT

public:
    explicit EmergencyStopButton(QWidget *parent = nullptr);

signals:
    /// Clicked, or Space / Esc pressed anywhere in the application.
    void emergencyStopRequested();

private:
    void installShortcuts();
};

} // namespace swarm::ui

#include "main/EmergencyStopButton.h"

#include "main/StopKeys.h"

namespace swarm::ui {

EmergencyStopButton::EmergencyStopButton(QWidget *parent) : QPushButton(parent), m_keys(new StopKeys(this))
{
    setObjectName(QStringLiteral("emergencyStopButton"));
    setText(QStringLiteral("EMERGENCY STOP\nSpace / Esc"));
    setToolTip(QStringLiteral("Stops every drone's motors now; they fall. Space or Esc does the same from anywhere "
                              "in the application (on the ground, text fields and dialogs keep those keys). "
                              "Afterwards the firmware is locked until each drone is restarted (power-cycled)."));
    setFocusPolicy(Qt::NoFocus); // Space must stop, not "click the focused button" on release
    setSizePolicy(QSizePolicy::Minimum, QSizePolicy::Expanding);
    setMinimumHeight(64); // the width follows the text: never clipped
    // A fixed red that stays red in every desktop theme.
    setStyleSheet(QStringLiteral(
        "QPushButton { background-color: #c62828; color: white; font-weight: bold; font-size: 15pt;"
        " border: 3px solid #8e0000; border-radius: 8px; padding: 6px 18px; }"
        "QPushButton:hover { background-color: #e53935; }"
        "QPushButton:pressed { background-color: #8e0000; }"));
    connect(this, &QPushButton::clicked, this, &EmergencyStopButton::emergencyStopRequested);
    connect(m_keys, &StopKeys::stopRequested, this, &EmergencyStopButton::emergencyStopRequested);
}

void EmergencyStopButton::setSwarmActive(bool active)
{
    m_keys->setSwarmActive(active);
}

} // namespace swarm::ui

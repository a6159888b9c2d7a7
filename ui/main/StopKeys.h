#pragma once

#include <QObject>

class QKeyEvent;

namespace swarm::ui {

/**
 * Space and Esc as the emergency stop, seen by an application-wide event filter before any
 * widget, dialog or shortcut gets the key (the stop is one gesture, always:
 * mavlink/qgroundcontrol#2669).
 *
 * - While any drone is in the air, both keys stop from anywhere in the
 *   application, even from a text field or a modal dialog: a panic key must never type a space
 *   or merely close a dialog.
 * - On the ground they stop everywhere except where they have their usual meaning: in a text
 *   field Space types a space, and in a modal dialog Esc closes it and Space presses its button.
 *
 * Shortcuts (QShortcut) would not do: Qt disables application shortcuts of a window a modal
 * dialog shadows, and lets a focused line edit claim Space.
 */
class StopKeys : public QObject
{
    Q_OBJECT

public:
    explicit StopKeys(QObject *parent = nullptr);
    ~StopKeys() override;

    /// A drone is airborne: the keys then stop from everywhere.
    void setSwarmActive(bool active) { m_swarmActive = active; }
    bool swarmActive() const { return m_swarmActive; }

signals:
    void stopRequested();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    bool stopsHere(const QKeyEvent &key) const;

    bool m_swarmActive = false;
};

} // namespace swarm::ui

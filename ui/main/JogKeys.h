#pragma once

#include <Eigen/Core>
#include <QObject>

#include <vector>

class QAction;
class QKeyEvent;

namespace swarm::ui {

/**
 * The move pad's keys held down (docs/gui.md, "Keys"). A press is one step: the step action's
 * own shortcut. While the key is held its auto-repeat keeps the formation moving, and the
 * release stops it. A shortcut sees neither a repeat as such nor the release, so an
 * application-wide event filter watches the step keys.
 *
 * The keys are the jog's only where the step action's shortcut would fire: the action is
 * enabled, no modal dialog is up, and the focus widget does not claim the key for itself (a spin
 * box's Up/Down, a line edit's Left/Right), which it says by accepting a ShortcutOverride.
 */
class JogKeys : public QObject
{
    Q_OBJECT

public:
    struct Key
    {
        QAction *action;           ///< the step action, whose shortcut is the key
        Eigen::Vector3d direction; ///< its unit axis
    };
    explicit JogKeys(std::vector<Key> keys, QObject *parent = nullptr);
    ~JogKeys() override;

signals:
    /// An auto-repeat of a held step key.
    void held(const Eigen::Vector3d &direction);
    /// The held key let go.
    void released();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    const Key *find(const QKeyEvent &key) const;
    bool jogsHere(const QKeyEvent &key);

    std::vector<Key> m_keys;
    int m_heldKey = 0; ///< Qt::Key of the key whose repeats move the formation, 0 when none
    bool m_probing = false;
};

} // namespace swarm::ui

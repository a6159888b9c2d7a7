#include "main/EmergencyStopButton.h"

#include <QApplication>
#include <QKeyEvent>
#include <QShortcut>

namespace swarm::ui {

namespace {

bool isStopKey(const QKeyEvent *key)
{
    return (key->key() == Qt::Key_Space || key->key() == Qt::Key_Escape) && key->modifiers() == Qt::NoModifier;
}

/// Before a shortcut fires, Qt asks the focused widget whether it wants the key itself
/// (QEvent::ShortcutOverride); a line edit claims Space, a combo box's popup Esc. For the stop
/// keys the answer is always "no", so the shortcut fires wherever the focus is.
class StopKeysWinOverFocus : public QObject
{
public:
    using QObject::QObject;

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (event->type() == QEvent::ShortcutOverride && isStopKey(static_cast<QKeyEvent *>(event))) {
            event->ignore();
            return true;
        }
        return QObject::eventFilter(watched, event);
    }
};

} // namespace

EmergencyStopButton::EmergencyStopButton(QWidget *parent) : QPushButton(parent)
{
    setObjectName(QStringLiteral("emergencyStopButton"));
    setText(QStringLiteral("EMERGENCY STOP\nSpace / Esc"));
    setToolTip(QStringLiteral("Stops every drone's motors now; they fall. Space or Esc does the same from anywhere "
                              "in the application. Afterwards, Connect brings them back to ready."));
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
    installShortcuts();
}

void EmergencyStopButton::installShortcuts()
{
    for (const Qt::Key key : {Qt::Key_Space, Qt::Key_Escape}) {
        auto *shortcut = new QShortcut(QKeySequence(key), this);
        shortcut->setObjectName(key == Qt::Key_Space ? QStringLiteral("emergencyStopSpace") : QStringLiteral("emergencyStopEscape"));
        shortcut->setContext(Qt::ApplicationShortcut);
        connect(shortcut, &QShortcut::activated, this, &EmergencyStopButton::emergencyStopRequested);
    }
    if (qApp)
        qApp->installEventFilter(new StopKeysWinOverFocus(this));
}

} // namespace swarm::ui

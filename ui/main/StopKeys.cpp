#include "main/StopKeys.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

namespace swarm::ui {

namespace {

bool isStopKey(const QKeyEvent &key)
{
    return (key.key() == Qt::Key_Space || key.key() == Qt::Key_Escape) && key.modifiers() == Qt::NoModifier;
}

/// Widgets where Space is text.
bool takesText(const QWidget *w)
{
    if (!w)
        return false;
    if (const auto *combo = qobject_cast<const QComboBox *>(w))
        return combo->isEditable();
    if (const auto *edit = qobject_cast<const QLineEdit *>(w))
        return !edit->isReadOnly();
    if (const auto *text = qobject_cast<const QTextEdit *>(w))
        return !text->isReadOnly();
    if (const auto *plain = qobject_cast<const QPlainTextEdit *>(w))
        return !plain->isReadOnly();
    return qobject_cast<const QAbstractSpinBox *>(w) != nullptr;
}

} // namespace

StopKeys::StopKeys(QObject *parent) : QObject(parent)
{
    if (qApp)
        qApp->installEventFilter(this);
}

StopKeys::~StopKeys()
{
    if (qApp)
        qApp->removeEventFilter(this);
}

bool StopKeys::stopsHere(const QKeyEvent &key) const
{
    if (m_swarmActive)
        return true;
    if (QApplication::activeModalWidget())
        return false;
    return !(key.key() == Qt::Key_Space && takesText(QApplication::focusWidget()));
}

bool StopKeys::eventFilter(QObject *watched, QEvent *event)
{
    const QEvent::Type type = event->type();
    if (type != QEvent::KeyPress && type != QEvent::ShortcutOverride && type != QEvent::KeyRelease)
        return QObject::eventFilter(watched, event);
    const auto &key = *static_cast<QKeyEvent *>(event);
    if (!isStopKey(key) || !stopsHere(key))
        return QObject::eventFilter(watched, event);
    // The key is ours. An accepted ShortcutOverride keeps every shortcut off it and turns it
    // into a key press; the press is consumed here, before any widget (a focused button would
    // click on the release, a line edit would type, a dialog would close). One stop per press,
    // not per auto-repeat.
    event->accept();
    if (type == QEvent::KeyPress && !key.isAutoRepeat())
        emit stopRequested();
    return true;
}

} // namespace swarm::ui

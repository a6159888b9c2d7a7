#include "main/JogKeys.h"

#include <QAction>
#include <QApplication>
#include <QKeyEvent>
#include <QWidget>

namespace swarm::ui {

JogKeys::JogKeys(std::vector<Key> keys, QObject *parent) : QObject(parent), m_keys(std::move(keys))
{
    if (qApp)
        qApp->installEventFilter(this);
}

JogKeys::~JogKeys()
{
    if (qApp)
        qApp->removeEventFilter(this);
}

const JogKeys::Key *JogKeys::find(const QKeyEvent &key) const
{
    for (const Key &k : m_keys) {
        if (!k.action->shortcut().isEmpty() && k.action->shortcut()[0] == key.keyCombination())
            return &k;
    }
    return nullptr;
}

bool JogKeys::jogsHere(const QKeyEvent &key)
{
    if (QApplication::activeModalWidget())
        return false;
    QWidget *focus = QApplication::focusWidget();
    if (!focus)
        return true;
    // Ask the focus widget as the shortcut map does (QShortcutMap::tryShortcut): a widget that
    // accepts the ShortcutOverride keeps the key from the step shortcut, and so from the jog.
    QKeyEvent probe(QEvent::ShortcutOverride, key.key(), key.modifiers(), key.text(), key.isAutoRepeat());
    probe.ignore();
    m_probing = true;
    QCoreApplication::sendEvent(focus, &probe);
    m_probing = false;
    return !probe.isAccepted();
}

bool JogKeys::eventFilter(QObject *watched, QEvent *event)
{
    const QEvent::Type type = event->type();
    if (m_probing || (type != QEvent::KeyPress && type != QEvent::ShortcutOverride && type != QEvent::KeyRelease))
        return QObject::eventFilter(watched, event);
    const auto &key = *static_cast<QKeyEvent *>(event);
    const Key *step = find(key);
    if (!step)
        return QObject::eventFilter(watched, event);
    if (!key.isAutoRepeat()) {
        // The first press is the step action's shortcut; the real release ends a held jog.
        if (type == QEvent::KeyRelease && key.key() == m_heldKey) {
            m_heldKey = 0;
            emit released();
        }
        return QObject::eventFilter(watched, event);
    }
    if (type == QEvent::KeyRelease) // X11 pairs every repeat with a release: not the end
        return key.key() == m_heldKey;
    if (!step->action->isEnabled() || !jogsHere(key))
        return QObject::eventFilter(watched, event);
    // An accepted ShortcutOverride keeps the step shortcut from firing once per repeat (the
    // actions do not auto-repeat) and turns the repeat into a key press, consumed here.
    event->accept();
    if (type == QEvent::KeyPress) {
        m_heldKey = key.key();
        emit held(step->direction);
    }
    return true;
}

} // namespace swarm::ui

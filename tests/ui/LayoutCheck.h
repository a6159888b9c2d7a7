// Whether a window's widgets fit: no button, label, line edit or spin box squeezed below the size
// its text needs, none cut off by the window or by a parent, no horizontal scroll bar. Each
// problem names the widget (objectName, else class and text) and its sizes, so a failure says
// what to fix without a screenshot.

#pragma once

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QScrollBar>
#include <QStringList>
#include <QWidget>

#include <algorithm>

namespace swarm::testing {

namespace layoutCheck {

inline QString sizeText(QSize s)
{
    return QStringLiteral("%1x%2").arg(s.width()).arg(s.height());
}

/// "QToolButton connectButton" or "QLabel \"Motion capture\" in flightControls".
inline QString describe(const QWidget *w)
{
    QString text;
    if (const auto *button = qobject_cast<const QAbstractButton *>(w))
        text = button->text();
    else if (const auto *label = qobject_cast<const QLabel *>(w))
        text = label->text();
    else if (const auto *edit = qobject_cast<const QLineEdit *>(w))
        text = edit->text();
    else if (const auto *spin = qobject_cast<const QAbstractSpinBox *>(w))
        text = spin->text();
    text.replace(QLatin1Char('\n'), QLatin1Char(' '));
    if (text.size() > 40)
        text = text.left(37) + QStringLiteral("...");
    QString name = QLatin1String(w->metaObject()->className());
    if (!w->objectName().isEmpty())
        name += QLatin1Char(' ') + w->objectName();
    if (!text.isEmpty())
        name += QStringLiteral(" \"%1\"").arg(text);
    for (const QWidget *p = w->parentWidget(); p && w->objectName().isEmpty(); p = p->parentWidget()) {
        if (!p->objectName().isEmpty() && !p->objectName().startsWith(QLatin1String("qt_"))) {
            name += QStringLiteral(" in ") + p->objectName();
            break;
        }
    }
    return name;
}

/// The viewport of a scroll area that scrolls vertically: what lies below or above it is a
/// scroll away, not cut.
inline bool scrollsVertically(const QWidget *viewport)
{
    const auto *area = viewport ? qobject_cast<const QAbstractScrollArea *>(viewport->parentWidget()) : nullptr;
    return area && area->viewport() == viewport && area->verticalScrollBar()->isVisible();
}

/// Where `w` is cut by its window or by a parent (vertical clipping inside a vertically
/// scrolling viewport excepted); empty when whole.
inline QString clipping(const QWidget *w)
{
    const QWidget *window = w->window();
    QRect r(QPoint(0, 0), w->size());
    const QWidget *child = w;
    for (const QWidget *p = w->parentWidget(); p; child = p, p = p->parentWidget()) {
        r.translate(child->pos());
        const QRect inside = p->rect();
        const bool horizontal = r.left() >= inside.left() && r.right() <= inside.right();
        const bool vertical = r.top() >= inside.top() && r.bottom() <= inside.bottom();
        if (horizontal && !vertical && scrollsVertically(p)) {
            // A scroll away: the part in view is what the parents further up must show.
            r.setTop(std::max(r.top(), inside.top()));
            r.setBottom(std::min(r.bottom(), inside.bottom()));
            if (r.height() <= 0)
                return {};
        } else if (!horizontal || !vertical) {
            return QStringLiteral("cut by %1: at (%2, %3) %4 in its %5")
                .arg(describe(p))
                .arg(r.x())
                .arg(r.y())
                .arg(sizeText(r.size()), sizeText(inside.size()));
        }
        if (p == window)
            break;
    }
    return {};
}

/// The size a widget needs for its text: a button's and a one-line label's size hint, a
/// wrapped label's height for its width, an edit's and a spin box's minimum size hint.
inline QSize needed(const QWidget *w)
{
    if (const auto *label = qobject_cast<const QLabel *>(w)) {
        if (label->wordWrap())
            return QSize(0, label->heightForWidth(label->width()));
        return label->minimumSizeHint();
    }
    if (qobject_cast<const QAbstractButton *>(w))
        return w->sizeHint();
    return w->minimumSizeHint();
}

inline bool checked(const QWidget *w)
{
    // The float and close buttons of a dock's title bar are Qt's, drawn within their own margins.
    if (w->objectName().startsWith(QLatin1String("qt_dockwidget_")))
        return false;
    if (qobject_cast<const QAbstractButton *>(w) || qobject_cast<const QLabel *>(w) || qobject_cast<const QAbstractSpinBox *>(w))
        return true;
    // A spin box's or combo box's own line edit is the box's to size.
    return qobject_cast<const QLineEdit *>(w) && !qobject_cast<const QAbstractSpinBox *>(w->parentWidget())
        && !qobject_cast<const QComboBox *>(w->parentWidget());
}

/// A dock tabified behind another: Qt leaves it visible, moved out of the window, until its
/// tab is clicked.
inline bool inTabbedAwayDock(const QWidget *w)
{
    for (const QWidget *p = w; p; p = p->parentWidget()) {
        if (const auto *dock = qobject_cast<const QDockWidget *>(p)) {
            const QWidget *window = dock->window();
            return !dock->isFloating() && !QRect(dock->mapTo(window, QPoint(0, 0)), dock->size()).intersects(window->rect());
        }
    }
    return false;
}

} // namespace layoutCheck

/// Every layout problem of the visible widgets under `root`, one line each.
inline QStringList layoutProblems(const QWidget *root)
{
    QStringList problems;
    const QList<QWidget *> widgets = root->findChildren<QWidget *>();
    for (const QWidget *w : widgets) {
        if (!w->isVisible() || layoutCheck::inTabbedAwayDock(w))
            continue;
        if (const auto *bar = qobject_cast<const QScrollBar *>(w)) {
            if (bar->orientation() == Qt::Horizontal) {
                const QWidget *area = bar->parentWidget() ? bar->parentWidget()->parentWidget() : nullptr;
                problems << QStringLiteral("horizontal scroll bar of %1 (range %2 px)")
                                .arg(area ? layoutCheck::describe(area) : QStringLiteral("?"))
                                .arg(bar->maximum() - bar->minimum());
            }
            continue;
        }
        if (!layoutCheck::checked(w))
            continue;
        const QSize need = layoutCheck::needed(w);
        if (w->width() < need.width() || w->height() < need.height())
            problems << QStringLiteral("%1: %2 px, needs %3").arg(layoutCheck::describe(w), layoutCheck::sizeText(w->size()), layoutCheck::sizeText(need));
        if (const QString cut = layoutCheck::clipping(w); !cut.isEmpty())
            problems << QStringLiteral("%1: %2").arg(layoutCheck::describe(w), cut);
    }
    return problems;
}

/// Whether `w` is shown whole: visible, and inside its window and every parent, not scrolled out
/// of view either (the emergency stop and the flight buttons must always be).
inline bool fullyShown(const QWidget *w)
{
    if (!w->isVisible())
        return false;
    QRect r(QPoint(0, 0), w->size());
    const QWidget *child = w;
    for (const QWidget *p = w->parentWidget(); p; child = p, p = p->parentWidget()) {
        r.translate(child->pos());
        if (!p->rect().contains(r))
            return false;
        if (p == w->window())
            break;
    }
    return true;
}

} // namespace swarm::testing

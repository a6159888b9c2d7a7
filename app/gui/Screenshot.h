#pragma once

#include <QObject>
#include <QString>

class QWidget;

namespace swarm::gui {

/// --screenshot: grabs `widget` (the window, or one of its widgets: --grab) `afterSeconds` after
/// the start into a PNG, then closes `window` and quits the
/// application (exit code 0, or 1 if the file could not be written). For scripts/screenshots,
/// which renders the window in flight under Xvfb for the README.
class Screenshot : public QObject
{
    Q_OBJECT

public:
    Screenshot(QWidget &window, QWidget &widget, QString path, double afterSeconds, QObject *parent = nullptr);

private:
    void take();

    QWidget &m_window;
    QWidget &m_widget;
    QString m_path;
};

} // namespace swarm::gui

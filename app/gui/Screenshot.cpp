#include "Screenshot.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QPixmap>
#include <QTextStream>
#include <QTimer>
#include <QWidget>

namespace swarm::gui {

Screenshot::Screenshot(QWidget &window, QWidget &widget, QString path, double afterSeconds, QObject *parent)
    : QObject(parent), m_window(window), m_widget(widget), m_path(std::move(path))
{
    QTimer::singleShot(static_cast<int>(afterSeconds * 1000.0), this, &Screenshot::take);
}

void Screenshot::take()
{
    QDir().mkpath(QFileInfo(m_path).absolutePath());
    const QPixmap image = m_widget.grab();
    const bool saved = image.save(m_path, "PNG");
    QTextStream(saved ? stdout : stderr) << (saved ? "screenshot: " : "screenshot: cannot write ") << m_path << " ("
                                         << image.width() << "x" << image.height() << ")\n";
    // close() first: the window saves nothing in screenshot mode, but the session finishes cleanly.
    m_window.close();
    QApplication::exit(saved ? 0 : 1);
}

} // namespace swarm::gui

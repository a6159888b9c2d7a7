#pragma once

#include <QByteArray>

class QMainWindow;
class QSplitter;

namespace swarm::ui {

/// What the main window remembers between starts (QSettings, group "mainWindow"): geometry,
/// dock layout, splitter sizes and the last take-off height. A first start, with nothing saved,
/// gets a size that fits the screen (1600 x 1000 at most) and the default layout.
namespace windowSettings {

/// Restores geometry and dock state; false when nothing was saved (a first start).
bool restore(QMainWindow &window, QSplitter &splitter);
void save(const QMainWindow &window, const QSplitter &splitter);

double takeOffHeight(double fallback);
void saveTakeOffHeight(double metres);

/// The first-start size: 1600 x 1000, shrunk to 90 % of the available screen.
void applyFirstStartGeometry(QMainWindow &window);

} // namespace windowSettings

} // namespace swarm::ui

#pragma once

#include <QCoreApplication>
#include <QStringList>

#include <memory>

namespace swarm::cli {

/// `swarmstation-cli report ...` (docs/reports.md); arguments[0] is "swarmstation-cli report".
int runReport(const QStringList &arguments);

/// The application object the report needs: a QApplication, because its figures are QCustomPlot
/// widgets drawn offscreen. Without a display (no DISPLAY or WAYLAND_DISPLAY) and with no
/// QT_QPA_PLATFORM chosen, it selects the offscreen platform first, so the report renders on a
/// headless machine. The other commands keep their QCoreApplication.
std::unique_ptr<QCoreApplication> makeReportApplication(int &argc, char **argv);

} // namespace swarm::cli

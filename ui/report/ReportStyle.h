#pragma once

#include <QColor>
#include <QFont>
#include <QSize>

namespace swarm::report::style {

/// Logical figure sizes in CSS pixels. 600 px at 96 dpi is 15.9 cm, inside A4's 17 cm text
/// width (QTextDocument::print keeps 2 cm margins).
constexpr int kFigureWidth = 600;
constexpr QSize kWide{kFigureWidth, 300};
constexpr QSize kStacked2{kFigureWidth, 460};
constexpr QSize kStacked3{kFigureWidth, 620};
constexpr QSize kSquare{kFigureWidth, 480};
constexpr QSize kSide{kFigureWidth, 340};
/// Images are rendered at twice the logical size so text stays crisp when zoomed or printed.
constexpr double kRenderScale = 2.0;

// The drone and run colours and the flight-state colours are ui/style's (droneColor,
// flightStateColor): one look in the reports and the live views.
QColor shadeColor(); ///< formation episodes
QColor alertColor(); ///< thresholds, nominal lines, safety events

/// The figures' fonts (ui::pixelFont, a size of their own: printed, not on a screen).
QFont tickFont();
QFont labelFont();
QFont legendFont();

} // namespace swarm::report::style

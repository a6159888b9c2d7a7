#pragma once

#include "log/RunRecords.h"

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

/// Colour of drone `index` (and of run `index` in a comparison): the Tableau 10 palette, which
/// stays distinguishable for the common colour-vision deficiencies.
QColor seriesColor(int index);
/// Colour of a flight state in the timeline.
QColor flightStateColor(log::FlightState state);
QColor shadeColor(); ///< formation episodes
QColor alertColor(); ///< thresholds, nominal lines, safety events

/// Fonts in pixels, not points, so the figures look the same whatever DPI the platform claims
/// (the offscreen platform and a desktop differ). 12 px at 96 dpi is 9 pt.
QFont tickFont();
QFont labelFont();
QFont legendFont();

} // namespace swarm::report::style

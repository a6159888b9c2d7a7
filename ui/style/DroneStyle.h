#pragma once

#include "engine/FlightState.h"

#include <QColor>
#include <QFont>
#include <QString>

namespace swarm::ui {

/// Colour of drone `index` (and of run `index` in a report's comparison): the Tableau 10
/// palette, which stays distinguishable for the common colour-vision deficiencies. One colour
/// per drone in the scene, the live plots and the reports.
QColor droneColor(int index);

/// Colour of a flight state: a drone's marker in the scene, the swarm table's state cell
/// (lightened) and the report's flight-state timeline. Green in formation, red in emergency,
/// greys on the ground.
QColor flightStateColor(engine::FlightState state);

/// "in formation", "taking off": the flight state as an operator reads it.
QString flightStateLabel(engine::FlightState state);

/// What a drone is called when the main window gave no name: its engine index.
QString fallbackDroneName(int index);

/// DejaVu Sans in pixels, not points, so views and figures look the same whatever DPI the
/// platform claims (offscreen and a desktop differ). 12 px at 96 dpi is 9 pt.
QFont pixelFont(int pixels, bool bold = false);

/// The fonts of the live views (scene, plots).
QFont tickFont();
QFont labelFont();
QFont titleFont();

} // namespace swarm::ui

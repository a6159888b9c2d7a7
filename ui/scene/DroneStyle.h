#pragma once

#include "engine/FlightState.h"

#include <QColor>
#include <QFont>
#include <QString>

namespace swarm::ui {

/// Colour of drone `index`: the Tableau 10 palette of the run reports (report::style::seriesColor),
/// so a drone has one colour in the scene, the live plots and its report. It stays
/// distinguishable for the common colour-vision deficiencies.
QColor droneColor(int index);

/// Fill of a drone's marker by flight state: green in formation, red in emergency, greys on the
/// ground (the report's flight-state timeline uses the same colours).
QColor flightStateColor(engine::FlightState state);

/// "in formation", "taking off": the flight state as an operator reads it.
QString flightStateLabel(engine::FlightState state);

/// What a drone is called when the main window gave no name: its engine index.
QString fallbackDroneName(int index);

/// Fonts in pixels, not points, so the views look the same whatever DPI the platform claims
/// (offscreen and a desktop differ).
QFont tickFont();
QFont labelFont();
QFont titleFont();

} // namespace swarm::ui

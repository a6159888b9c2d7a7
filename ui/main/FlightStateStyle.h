#pragma once

#include "engine/FlightState.h"

#include <QColor>
#include <QString>

namespace swarm::ui {

/// How a flight state reads in the swarm table: words an operator uses ("in formation", not
/// "in_formation"; the stops in capitals) on the state's colour from the scene (DroneStyle),
/// lightened for text, so the table shows the state at a glance.
QString stateCellText(engine::FlightState state);
QColor stateCellColour(engine::FlightState state);

} // namespace swarm::ui

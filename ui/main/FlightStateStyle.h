#pragma once

#include "engine/FlightState.h"

#include <QColor>
#include <QString>

namespace swarm::ui {

/// How a flight state reads on screen: words an operator uses ("in formation", not
/// "in_formation") and one background colour per kind of state, so the swarm table shows the
/// state at a glance: grey on the ground, blue climbing or landing, green flying, red stopped.
QString stateCellText(engine::FlightState state);
QColor stateCellColour(engine::FlightState state);

} // namespace swarm::ui

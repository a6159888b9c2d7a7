#pragma once

#include "engine/FlightState.h"
#include "radio/SupervisorInfo.h"

#include <QColor>
#include <QString>

namespace swarm::ui {

/// How a flight state reads in the swarm table: words an operator uses ("in formation", not
/// "in_formation"; the stops in capitals) on the state's colour (ui/style's flightStateColor),
/// lightened for text, so the table shows the state at a glance.
QString stateCellText(engine::FlightState state);
QColor stateCellColour(engine::FlightState state);
/// A drone in FlightState::InFormation still on its way to its slot (FormationConvergence), on a
/// pale amber: under way, not yet the formation's green.
QString convergingCellText();
QColor convergingCellColour();

/// The firmware supervisor's state (supervisor.info) as the swarm table and the pre-flight
/// checklist show it: red where only a restart or a recovery helps (locked, crashed, tumbled),
/// orange for "not armed", green for ready or flying; no colour (invalid) while unknown.
QColor supervisorColour(const radio::SupervisorInfo &supervisor);

/// The checklist's colours of a passed and a failed line.
QColor passedColour();
QColor failedColour();

} // namespace swarm::ui

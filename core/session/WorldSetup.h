#pragma once

#include "mission/DroneEntry.h"
#include "mission/FaultEntry.h"
#include "mission/Mission.h"
#include "mission/SimulationEntry.h"
#include "sim/Fault.h"
#include "sim/SimulatedCrazyflie.h"
#include "sim/SimulationSettings.h"

#include <vector>

namespace swarm::session {

// What a mission asks of the simulated world, in the simulator's types. The mission library only
// describes the operator's wishes; the session, which builds the world, translates them here.

/// The simulated Crazyflie a drone entry describes (full charge, default attitude gains).
sim::DroneSetup droneSetup(const mission::DroneEntry &drone);
/// One setup per drone of the mission, in its order.
std::vector<sim::DroneSetup> droneSetups(const mission::Mission &mission);
sim::SimulationSettings simulationSettings(const mission::SimulationEntry &simulation);
sim::Fault simulatedFault(const mission::FaultEntry &fault);

} // namespace swarm::session

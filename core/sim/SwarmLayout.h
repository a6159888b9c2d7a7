#pragma once

#include "sim/SimulatedCrazyflie.h"

#include <vector>

namespace swarm::sim {

/// How the built-in simulated swarm stands on the floor before take-off.
struct SwarmLayout
{
    int drones = 4;
    int perRow = 4;          ///< drones along x before the next row (along y)
    double spacing = 0.5;    ///< m between neighbours (Crazyswarm's default grid spacing)
    int perDongle = 4;       ///< drones sharing one simulated Crazyradio (the thesis: 4 on 2 dongles)
};

/// Drones cf1..cfN on a grid at z = 0, radio address bytes and rigid-body ids 1..N (Crazyswarm's
/// E7E7E7E7xx scheme), default vehicle and firmware.
std::vector<DroneSetup> droneGrid(const SwarmLayout &layout);

} // namespace swarm::sim

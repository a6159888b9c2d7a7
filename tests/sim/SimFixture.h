#pragma once

#include "../support/HoverStation.h"
#include "sim/SimulatedWorld.h"
#include "sim/SwarmLayout.h"

#include <functional>
#include <memory>

namespace swarm::testsupport {

/// n drones 0.5 m apart on the x axis, on the floor, four per dongle.
inline std::vector<sim::DroneSetup> lineOfDrones(int n)
{
    return sim::droneGrid({n, n, 0.5, 4});
}

/// A world plus a bare hover station (HoverStation) closing the loop at 100 Hz through mocap and radio.
struct ClosedLoop
{
    explicit ClosedLoop(std::vector<sim::DroneSetup> setups, const sim::SimulationSettings &settings = {})
        : world(setups, settings), controller(rigidBodies(setups), setups.front().vehicle, setups.front().firmware.version)
    {
        for (std::size_t i = 0; i < setups.size(); ++i)
            controller.setTarget(i, {setups[i].initialPosition + Eigen::Vector3d(0, 0, 1.0), true});
    }

    /// Runs control ticks every 10 ms until time t; onTick is called after each world advance.
    void runUntil(double t, const std::function<void(double)> &onTick = {})
    {
        while (world.time() + 1e-9 < t) {
            world.advanceBy(0.01);
            if (onTick)
                onTick(world.time());
            if (controlling)
                controller.tick(world.time(), world.mocap(), world.radio());
        }
    }

    static std::vector<int> rigidBodies(const std::vector<sim::DroneSetup> &setups)
    {
        std::vector<int> ids;
        for (const sim::DroneSetup &s : setups)
            ids.push_back(s.rigidBodyId);
        return ids;
    }

    sim::SimulatedWorld world;
    HoverStation controller;
    bool controlling = true;
};

} // namespace swarm::testsupport

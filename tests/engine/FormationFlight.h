#pragma once

#include "engine/FormationLoop.h"
#include "engine/HoverLoop.h"
#include "formation/SlotAssigner.h"
#include "formation/VirtualStructure.h"
#include "sim/SimulatedWorld.h"
#include "sim/SwarmLayout.h"

#include <QtTest>

#include <functional>
#include <limits>

namespace swarm::testsupport {

/// Formation figures of thesis §6.2 from one closed-loop flight, measured on the true states.
struct FlightFigures
{
    double timeToFormation = std::numeric_limits<double>::infinity(); ///< s from the formation command
    double meanDeviationAfter = 0.0; ///< m, over drones and ticks in the window after formation
    double maxDeviationAfter = 0.0;  ///< m
    double minPairDistance = std::numeric_limits<double>::infinity(); ///< m, whole formation phase
    std::uint64_t rejected = 0;
    std::uint64_t untrusted = 0;
    double maxSolveMicroseconds = 0.0;
};

/// Drones start on the floor at 'start', take off to 1 m with the hover loop, then the formation
/// loop flies them to the offsets (assigned by minimum travel unless 'slotOfDrone' is given) around a
/// virtual point that follows 'mission'.
inline FlightFigures flyFormation(const std::vector<Eigen::Vector3d> &start, const std::vector<Eigen::Vector3d> &formationOffsets,
    double seconds, const std::function<formation::MissionReference(double)> &mission,
    std::vector<int> slotOfDrone = {}, const sim::SimulationSettings &settings = {},
    const engine::FormationLoop::Settings &loopSettings = {}, double window = 5.0)
{
    const int n = static_cast<int>(start.size());
    std::vector<sim::DroneSetup> setups = sim::droneGrid({n, n, 0.5, 4});
    std::vector<int> bodies;
    for (std::size_t i = 0; i < start.size(); ++i) {
        setups[i].initialPosition = start[i];
        bodies.push_back(setups[i].rigidBodyId);
    }
    sim::SimulatedWorld world(setups, settings);
    engine::HoverLoop hover(bodies, setups.front().vehicle, setups.front().firmware.version);
    for (std::size_t i = 0; i < start.size(); ++i)
        hover.setTarget(i, {start[i] + Eigen::Vector3d(0, 0, 1.0), true});
    while (world.time() < 3.0 - 1e-9) {
        hover.tick(world.time(), world.mocap(), world.radio());
        world.advanceBy(0.01);
    }

    // Slots relative to the virtual point at the formation command.
    const formation::MissionReference first = mission(0.0);
    if (slotOfDrone.empty()) {
        std::vector<Eigen::Vector3d> positions;
        for (std::size_t i = 0; i < start.size(); ++i)
            positions.push_back(world.drone(i).state().body.position);
        std::vector<Eigen::Vector3d> absolute;
        for (const Eigen::Vector3d &s : formationOffsets)
            absolute.push_back(first.position + s);
        slotOfDrone = formation::SlotAssigner::assign(positions, absolute).value();
    }
    std::vector<Eigen::Vector3d> offsets = formation::SlotAssigner::slotsForDrones(formationOffsets, slotOfDrone);
    auto structure = std::make_unique<formation::VirtualStructure>(formation::VirtualStructure::create(offsets).value());
    auto created = engine::FormationLoop::create(bodies, setups.front().vehicle, setups.front().firmware.version,
        loopSettings, std::move(structure));
    if (!created.ok())
        qFatal("%s", qPrintable(created.error().toString()));
    engine::FormationLoop &loop = *created.value();

    FlightFigures figures;
    double sum = 0.0;
    long samples = 0;
    const double commandTime = world.time();
    while (world.time() < commandTime + seconds - 1e-9) {
        const double since = world.time() - commandTime;
        loop.setMission(mission(since));
        const engine::FormationTick &tick = loop.tick(world.time(), world.mocap(), world.radio());
        figures.maxSolveMicroseconds = std::max(figures.maxSolveMicroseconds, tick.solveMicroseconds);
        world.advanceBy(0.01);
        double maxError = 0.0;
        for (std::size_t i = 0; i < start.size(); ++i) {
            const Eigen::Vector3d p = world.drone(i).state().body.position;
            const double error = (p - loop.reference(i).position).norm();
            maxError = std::max(maxError, error);
            if (std::isfinite(figures.timeToFormation) && since <= figures.timeToFormation + window) {
                sum += error;
                ++samples;
                figures.maxDeviationAfter = std::max(figures.maxDeviationAfter, error);
            }
            for (std::size_t j = i + 1; j < start.size(); ++j)
                figures.minPairDistance = std::min(figures.minPairDistance, (p - world.drone(j).state().body.position).norm());
        }
        if (!std::isfinite(figures.timeToFormation) && maxError < 0.05)
            figures.timeToFormation = since;
    }
    figures.meanDeviationAfter = samples > 0 ? sum / static_cast<double>(samples) : std::numeric_limits<double>::infinity();
    figures.rejected = loop.rejectedSteps();
    figures.untrusted = loop.untrustedSteps();
    return figures;
}

inline formation::MissionReference hoverAt(const Eigen::Vector3d &p)
{
    return formation::MissionReference::hover(p);
}

} // namespace swarm::testsupport

#pragma once

// The engine on the simulated world for the engine's integration tests: an event log and a rig
// that ticks the engine and the world together.

#include "UplinkTap.h"

#include "engine/EngineRunner.h"
#include "engine/SwarmEngine.h"
#include "formation/Shape.h"
#include "sim/SimulatedWorld.h"
#include "sim/SwarmLayout.h"

#include <algorithm>
#include <functional>
#include <memory>

namespace swarm::testing {

using engine::FlightState;

/// Collects the events for assertions.
class EventLog : public engine::EngineObserver
{
public:
    void tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample>) override
    {
        ++ticks;
        solverStatus = QLatin1String(timing.solverStatus);
    }
    void eventRaised(const engine::EngineEvent &event) override { events.push_back(event); }
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override { ++telemetry; }
    void packetExchanged(double, int, bool up, const crtp::Packet &) override { ++(up ? up_ : down); }

    int count(const QString &kind) const
    {
        return static_cast<int>(std::count_if(events.begin(), events.end(), [&](const engine::EngineEvent &e) { return e.kind == kind; }));
    }
    const engine::EngineEvent *last(const QString &kind) const
    {
        for (auto it = events.rbegin(); it != events.rend(); ++it) {
            if (it->kind == kind)
                return &*it;
        }
        return nullptr;
    }

    std::vector<engine::EngineEvent> events;
    QString solverStatus; ///< of the last tick
    int ticks = 0, telemetry = 0, up_ = 0, down = 0;
};

/// Drones on the simulated world's floor (by default four 0.5 m apart on one dongle), the
/// engine ticking the world at 100 Hz through its radio (tapped: `uplink`) and mocap.
struct Rig
{
    explicit Rig(std::vector<sim::DroneSetup> drones = sim::droneGrid({4, 4, 0.5, 4}),
                 const std::function<void(engine::EngineSettings &)> &adjust = {})
        : setups(std::move(drones)), world(setups, sim::SimulationSettings{}), uplink(world.radio(), world.clock())
    {
        engine::EngineSettings s;
        for (const sim::DroneSetup &d : setups)
            s.drones.push_back({d.name, d.rigidBodyId, d.vehicle, d.firmware.version, d.initialYaw});
        // The thesis diamond for four drones; a grid, which takes any count, otherwise.
        const bool four = setups.size() == 4;
        s.formation.shape = formation::Shape::builtIn(four ? formation::ShapeKind::Diamond : formation::ShapeKind::Grid, 0.5);
        s.formation.shape.centre = Eigen::Vector2d(0.75, 0.0);
        s.controller.problem.speedReference = true;
        if (adjust)
            adjust(s);
        engine = engine::SwarmEngine::create(s, uplink, world.mocap()).value();
        engine->addObserver(&log);
        runner = std::make_unique<engine::EngineRunner>(*engine, [this](double t) { world.advanceTo(t); });
    }

    /// Runs until `done` or `seconds` more of simulated time; true if done.
    bool runUntil(const std::function<bool()> &done, double seconds)
    {
        const double until = runner->time() + seconds;
        bool reached = false;
        runner->runVirtual(until, [&](double) { return reached = done(); });
        return reached;
    }
    bool all(FlightState s) const
    {
        for (std::size_t i = 0; i < engine->droneCount(); ++i) {
            if (engine->state(i) != s)
                return false;
        }
        return true;
    }
    bool reach(FlightState s, double seconds = 10.0) { return runUntil([&] { return all(s); }, seconds); }
    /// The largest distance of a drone from its nearest slot of `spec`.
    double worstSlotError(const formation::FormationSpec &spec) const
    {
        const std::vector<Eigen::Vector3d> slotList = spec.shape.slotPositions(static_cast<int>(setups.size())).value();
        double worst = 0.0;
        for (std::size_t i = 0; i < setups.size(); ++i) {
            double nearest = 10.0;
            for (const Eigen::Vector3d &slot : slotList)
                nearest = std::min(nearest, (world.drone(i).state().body.position - slot).norm());
            worst = std::max(worst, nearest);
        }
        return worst;
    }

    std::vector<sim::DroneSetup> setups;
    sim::SimulatedWorld world;
    UplinkTap uplink;
    std::unique_ptr<engine::SwarmEngine> engine;
    std::unique_ptr<engine::EngineRunner> runner;
    EventLog log;
};

} // namespace swarm::testing

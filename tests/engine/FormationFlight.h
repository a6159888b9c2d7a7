#pragma once

#include "EngineRig.h"

#include <QtTest>

#include <cstring>
#include <functional>
#include <limits>

namespace swarm::testsupport {

/// Formation figures of thesis §6.2 from one closed-loop flight, measured on the simulator's true
/// states against the references the engine flew.
struct FlightFigures
{
    double timeToFormation = std::numeric_limits<double>::infinity(); ///< s from the formation command
    double meanDeviationAfter = 0.0; ///< m, over drones and ticks in the window after formation
    double maxDeviationAfter = 0.0;  ///< m
    double minPairDistance = std::numeric_limits<double>::infinity(); ///< m, whole formation phase
    std::uint64_t formationTicks = 0; ///< control ticks from the formation command to the end
    std::uint64_t rejected = 0;       ///< of those, ticks whose C/GMRES step was rejected
    std::uint64_t untrusted = 0;      ///< of those, ticks with a step taken but not trusted
    QString failure;                  ///< empty when the drones connected, took off and stayed in formation
};

/// Counts the ticks by the formation controller's status (TickTiming::solverStatus).
class SolverTally : public engine::EngineObserver
{
public:
    void tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample>) override
    {
        if (!counting)
            return;
        ++ticks;
        rejected += std::strcmp(timing.solverStatus, "rejected") == 0;
        untrusted += std::strcmp(timing.solverStatus, "untrusted") == 0;
    }
    void eventRaised(const engine::EngineEvent &) override {}
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}

    bool counting = false;
    std::uint64_t ticks = 0, rejected = 0, untrusted = 0;
};

/// One closed-loop formation flight through the engine's tick (SwarmEngine on the simulated
/// world, tests/engine/EngineRig.h).
struct FormationFlight
{
    std::vector<Eigen::Vector3d> start; ///< m, on the floor
    formation::Shape shape;             ///< its reference point is where go-to-formation flies
    double seconds = 12.0;              ///< flown from the formation command
    double window = 5.0;                ///< s after reaching the formation, for the deviations
    /// Pushed this many seconds after the formation command (negative: none).
    double moveAt = -1.0;
    engine::MoveFormationCommand move;
    /// Engine (controller, safety) and simulated vehicles, adjusted before the flight.
    std::function<void(engine::EngineSettings &)> adjustEngine;
    std::function<void(sim::DroneSetup &)> adjustDrone;
};

/// Connect, take off to 1 m above the start, go to formation, then fly `flight.seconds`.
inline FlightFigures fly(const FormationFlight &flight)
{
    const int n = static_cast<int>(flight.start.size());
    std::vector<sim::DroneSetup> setups = sim::droneGrid({n, n, 0.5, 4});
    for (std::size_t i = 0; i < setups.size(); ++i) {
        setups[i].initialPosition = flight.start[i];
        if (flight.adjustDrone)
            flight.adjustDrone(setups[i]);
    }
    testing::Rig rig(std::move(setups), [&](engine::EngineSettings &s) {
        s.formation.shape = flight.shape;
        s.controller = engine::FormationLoop::Settings{};
        if (flight.adjustEngine)
            flight.adjustEngine(s);
    });
    SolverTally tally;
    rig.engine->addObserver(&tally);

    FlightFigures figures;
    rig.engine->commands().push(engine::ConnectCommand{});
    if (!rig.reach(engine::FlightState::Ready, 3.0)) {
        figures.failure = QStringLiteral("the drones did not connect");
        return figures;
    }
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    if (!rig.reach(engine::FlightState::Hovering, 8.0)) {
        figures.failure = QStringLiteral("the drones did not take off");
        return figures;
    }
    rig.engine->commands().push(engine::GoToFormationCommand{});
    const double commandTime = rig.runner->time();
    tally.counting = true;

    double sum = 0.0;
    long samples = 0;
    bool moved = false;
    rig.runUntil(
        [&] {
            const double since = rig.runner->time() - commandTime;
            if (!moved && flight.moveAt >= 0.0 && since >= flight.moveAt - 1e-9) {
                rig.engine->commands().push(flight.move);
                moved = true;
            }
            double maxError = 0.0;
            for (std::size_t i = 0; i < rig.setups.size(); ++i) {
                const Eigen::Vector3d p = rig.world.drone(i).state().body.position;
                const double error = (p - rig.engine->sample(i).referencePosition).norm();
                maxError = std::max(maxError, error);
                if (std::isfinite(figures.timeToFormation) && since <= figures.timeToFormation + flight.window) {
                    sum += error;
                    ++samples;
                    figures.maxDeviationAfter = std::max(figures.maxDeviationAfter, error);
                }
                for (std::size_t j = i + 1; j < rig.setups.size(); ++j)
                    figures.minPairDistance =
                        std::min(figures.minPairDistance, (p - rig.world.drone(j).state().body.position).norm());
            }
            if (!std::isfinite(figures.timeToFormation) && maxError < 0.05)
                figures.timeToFormation = since;
            return false;
        },
        flight.seconds);
    if (!rig.all(engine::FlightState::InFormation))
        figures.failure = QStringLiteral("a drone left the formation");
    figures.meanDeviationAfter = samples > 0 ? sum / static_cast<double>(samples) : std::numeric_limits<double>::infinity();
    figures.formationTicks = tally.ticks;
    figures.rejected = tally.rejected;
    figures.untrusted = tally.untrusted;
    return figures;
}

} // namespace swarm::testsupport

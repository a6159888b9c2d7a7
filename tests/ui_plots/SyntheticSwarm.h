#pragma once

// A swarm of four flying a diamond around a circle, as the engine's snapshots would show it:
// the tests, the screenshots and swarmstation-plotbench feed the widgets from here.

#include "engine/EngineSnapshot.h"
#include "formation/FormationSpec.h"

#include <QStringList>

#include <array>
#include <cmath>
#include <numbers>

namespace swarm::ui::test {

inline QStringList syntheticNames() { return {QStringLiteral("cf1"), QStringLiteral("cf2"), QStringLiteral("cf3"), QStringLiteral("cf4")}; }

/// Diamond of 0.6 m, neighbour-referenced around an undirected ring.
inline formation::FormationSpec syntheticFormation()
{
    formation::FormationSpec spec;
    spec.shape = formation::Shape::builtIn(formation::ShapeKind::Diamond, 0.6);
    spec.shape.altitude = 1.0;
    spec.taxonomy = formation::Taxonomy::NeighbourReferenced;
    spec.graph = formation::InteractionGraph::cycle(4);
    spec.anchors = {0};
    return spec;
}

/// Tick at time t: the formation centre moves on a 1 m circle (period 20 s) at 1 m, each drone
/// lags its slot by a few centimetres, drone 3 is still climbing (taking off). Commands and
/// timing vary smoothly so every plotted series moves.
inline engine::EngineSnapshot syntheticSnapshot(double t, std::uint64_t sequence, int droneCount = 4)
{
    static const std::array<Eigen::Vector2d, 4> offsets = {
        Eigen::Vector2d(0.42, 0.0), Eigen::Vector2d(0.0, 0.42), Eigen::Vector2d(-0.42, 0.0), Eigen::Vector2d(0.0, -0.42)};
    const double w = 2.0 * std::numbers::pi / 20.0;
    const Eigen::Vector2d centre(std::cos(w * t), std::sin(w * t));
    const Eigen::Vector2d centreVelocity(-w * std::sin(w * t), w * std::cos(w * t));

    engine::EngineSnapshot s;
    s.sequence = sequence;
    s.timing.tick = static_cast<std::int64_t>(sequence);
    s.timing.t = t;
    s.timing.loopPeriod = 0.010 + 0.0004 * std::sin(7.0 * t);
    s.timing.controllerTime = 0.000015 + 0.000004 * (1.0 + std::sin(3.0 * t));
    s.timing.residual = 1e-3 * (1.5 + std::sin(0.5 * t));
    s.timing.solverStatus = "ok";
    for (int i = 0; i < droneCount; ++i) {
        engine::DroneSample d;
        d.drone = i;
        const Eigen::Vector2d &o = offsets[static_cast<std::size_t>(i % 4)];
        const double climbing = i == 3 ? std::min(1.0, 0.3 + 0.05 * t) : 1.0;
        d.referencePosition = Eigen::Vector3d(centre.x() + o.x(), centre.y() + o.y(), climbing);
        d.referenceVelocity = Eigen::Vector3d(centreVelocity.x(), centreVelocity.y(), 0.0);
        const double lag = 0.05 + 0.02 * std::sin(1.3 * t + i);
        d.estimate.position = d.referencePosition - lag * Eigen::Vector3d(centreVelocity.x(), centreVelocity.y(), 0.0) / w
            + Eigen::Vector3d(0.0, 0.0, 0.03 * std::sin(2.0 * t + i));
        d.estimate.velocity = d.referenceVelocity;
        d.estimate.valid = true;
        d.tracked = true;
        d.state = i == 3 && climbing < 1.0 ? engine::FlightState::TakingOff : engine::FlightState::InFormation;
        d.setpoint.roll = static_cast<float>(3.0 * std::sin(w * t + i));
        d.setpoint.pitch = static_cast<float>(-3.0 * std::cos(w * t + i));
        d.setpoint.yawRate = static_cast<float>(5.0 * std::sin(0.7 * t));
        d.setpoint.thrust = static_cast<std::uint16_t>(38000 + 1500 * std::sin(2.0 * t + i));
        s.drones.push_back(d);
        s.telemetry.push_back(engine::DroneTelemetry{3.9, 98.0, 0});
    }
    return s;
}

} // namespace swarm::ui::test

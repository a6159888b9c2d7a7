#include "BenchSim.h"

#include "../support/HoverStation.h"
#include "sim/SimulatedWorld.h"
#include "sim/SwarmLayout.h"

#include <QJsonObject>

#include <chrono>

namespace swarm::bench {

QJsonObject runSimBenchmark(int drones, double seconds, std::uint64_t seed)
{
    // 100 Hz unicast RPYT per drone within a 1000 packets/s dongle budget: 8 per dongle.
    const std::vector<sim::DroneSetup> setups = sim::droneGrid({drones, 8, 0.5, 8});
    std::vector<int> rigidBodies;
    for (const sim::DroneSetup &s : setups)
        rigidBodies.push_back(s.rigidBodyId);
    sim::SimulationSettings settings;
    settings.seed = seed;
    sim::SimulatedWorld world(setups, settings);
    testsupport::HoverStation controller(rigidBodies, setups.front().vehicle, setups.front().firmware.version);
    for (int i = 0; i < drones; ++i)
        controller.setTarget(static_cast<std::size_t>(i), {setups[static_cast<std::size_t>(i)].initialPosition + Eigen::Vector3d(0, 0, 1), true});

    // Time only the simulation and the 100 Hz ticks, not the set-up.
    const auto start = std::chrono::steady_clock::now();
    while (world.time() + 1e-9 < seconds) {
        world.advanceBy(0.01);
        controller.tick(world.time(), world.mocap(), world.radio());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    double maxError = 0.0;
    for (int i = 0; i < drones; ++i) {
        const auto idx = static_cast<std::size_t>(i);
        maxError = std::max(maxError,
            (world.drone(idx).state().body.position - (setups[idx].initialPosition + Eigen::Vector3d(0, 0, 1))).norm());
    }
    QJsonObject result;
    result[QStringLiteral("benchmark")] = QStringLiteral("sim");
    result[QStringLiteral("drones")] = drones;
    result[QStringLiteral("sim_seconds")] = seconds;
    result[QStringLiteral("wall_seconds")] = wall;
    result[QStringLiteral("realtime_factor")] = seconds / wall;
    result[QStringLiteral("drone_seconds_per_second")] = seconds * drones / wall;
    result[QStringLiteral("physics_steps")] = static_cast<double>(world.physicsSteps());
    result[QStringLiteral("radio_attempts")] = static_cast<double>(world.radio().attempts());
    result[QStringLiteral("mocap_frames")] = static_cast<double>(world.mocap().framesCaptured());
    result[QStringLiteral("final_max_hover_error_m")] = maxError;
    return result;
}

} // namespace swarm::bench

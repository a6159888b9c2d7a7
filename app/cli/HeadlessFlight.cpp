#include "HeadlessFlight.h"

#include "engine/HoverLoop.h"
#include "sim/SimulatedWorld.h"
#include "sim/SwarmLayout.h"

#include <QJsonArray>

#include <chrono>
#include <cmath>

namespace swarm::app {

namespace {

constexpr double kControlPeriod = 0.01; // 100 Hz, thesis §2
constexpr double kTakeOffSeconds = 4.0;
constexpr double kLandSeconds = 3.0;
// Zero thrust streamed after touchdown for longer than the supervisor's 2 s "is flying"
// hysteresis, so stopping the stream afterwards does not lock the Crazyflies (firmware#1297).
constexpr double kDisarmSeconds = 2.5;

} // namespace

QJsonObject flyHeadless(const HeadlessFlightOptions &options, const std::function<void(double)> &progress)
{
    // The thesis set-up (§2): drones 0.5 m apart, four per Crazyradio.
    const std::vector<sim::DroneSetup> setups = sim::droneGrid({options.drones, 4, 0.5, 4});
    sim::SimulationSettings settings;
    settings.seed = options.seed;
    sim::SimulatedWorld world(setups, settings);
    std::vector<int> rigidBodies;
    for (const sim::DroneSetup &s : setups)
        rigidBodies.push_back(s.rigidBodyId);
    engine::HoverLoop loop(rigidBodies, setups.front().vehicle, setups.front().firmware.version);

    const double hoverEnd = kTakeOffSeconds + options.hoverSeconds;
    const double landEnd = hoverEnd + kLandSeconds;
    const double end = landEnd + kDisarmSeconds;
    std::vector<double> hoverErrorSum(setups.size(), 0.0), hoverErrorMax(setups.size(), 0.0);
    int hoverSamples = 0;
    const auto wallStart = std::chrono::steady_clock::now();

    while (world.time() + 1e-9 < end) {
        const double t = world.time();
        for (std::size_t i = 0; i < setups.size(); ++i) {
            Eigen::Vector3d target = setups[i].initialPosition;
            if (t < hoverEnd)
                target.z() = options.height;
            else
                target.z() = std::max(0.0, options.height * (1.0 - (t - hoverEnd) / (kLandSeconds - 0.5)));
            const bool motorsOn = t < hoverEnd || (t < landEnd && loop.estimate(i).position.z() > 0.03);
            loop.setTarget(i, {target, motorsOn});
        }
        loop.tick(t, world.mocap(), world.radio());
        world.advanceBy(kControlPeriod);
        if (world.time() > kTakeOffSeconds && world.time() <= hoverEnd) {
            ++hoverSamples;
            for (std::size_t i = 0; i < setups.size(); ++i) {
                const Eigen::Vector3d slot = setups[i].initialPosition + Eigen::Vector3d(0, 0, options.height);
                const double error = (world.drone(i).state().body.position - slot).norm();
                hoverErrorSum[i] += error;
                hoverErrorMax[i] = std::max(hoverErrorMax[i], error);
            }
        }
        if (progress)
            progress(world.time() / end);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

    QJsonArray drones;
    bool allLanded = true;
    for (std::size_t i = 0; i < setups.size(); ++i) {
        const sim::SimulatedCrazyflie &cf = world.drone(i);
        const bool landed = cf.state().body.position.z() < 0.01;
        allLanded = allLanded && landed;
        QJsonObject d;
        d[QStringLiteral("name")] = setups[i].name;
        d[QStringLiteral("hover_mean_error_m")] = hoverErrorSum[i] / std::max(1, hoverSamples);
        d[QStringLiteral("hover_max_error_m")] = hoverErrorMax[i];
        d[QStringLiteral("landed")] = landed;
        d[QStringLiteral("battery_v")] = cf.batteryVoltage();
        d[QStringLiteral("link_quality_pct")] = world.radio().statistics(static_cast<int>(i)).linkQuality();
        d[QStringLiteral("ack_rate")] = world.radio().statistics(static_cast<int>(i)).ackRate();
        d[QStringLiteral("packets_rejected")] = static_cast<double>(cf.packetsRejected());
        d[QStringLiteral("supervisor")] = QString::fromLatin1(vehicle::toString(cf.firmware().commander().state()));
        drones.append(d);
    }
    QJsonObject result;
    result[QStringLiteral("drones")] = drones;
    result[QStringLiteral("all_landed")] = allLanded;
    result[QStringLiteral("simulated_s")] = world.time();
    result[QStringLiteral("wall_s")] = wall;
    result[QStringLiteral("seed")] = static_cast<double>(options.seed);
    result[QStringLiteral("phases")] = QJsonArray{
        QJsonObject{{QStringLiteral("phase"), QStringLiteral("take off")}, {QStringLiteral("until_s"), kTakeOffSeconds}},
        QJsonObject{{QStringLiteral("phase"), QStringLiteral("hover")}, {QStringLiteral("until_s"), hoverEnd}},
        QJsonObject{{QStringLiteral("phase"), QStringLiteral("land")}, {QStringLiteral("until_s"), landEnd}},
        QJsonObject{{QStringLiteral("phase"), QStringLiteral("disarm")}, {QStringLiteral("until_s"), end}}};
    return result;
}

} // namespace swarm::app

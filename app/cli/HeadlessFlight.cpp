#include "HeadlessFlight.h"

#include "engine/FormationLoop.h"
#include "engine/HoverLoop.h"
#include "formation/Shape.h"
#include "formation/SlotAssigner.h"
#include "formation/VirtualStructure.h"
#include "sim/SimulatedWorld.h"
#include "sim/SwarmLayout.h"

#include <QJsonArray>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace swarm::app {

namespace {

constexpr double kControlPeriod = 0.01; // 100 Hz, thesis §2
constexpr double kTakeOffSeconds = 4.0;
constexpr double kFormationSeconds = 6.0;
constexpr double kLandSeconds = 3.0;
// Zero thrust streamed after touchdown for longer than the supervisor's 2 s "is flying"
// hysteresis, so stopping the stream afterwards does not lock the Crazyflies (firmware#1297).
constexpr double kDisarmSeconds = 2.5;
constexpr double kFigureEightSize = 0.75; // m, half-width of the lemniscate

/// A figure-eight (Gerono lemniscate) of the formation's reference point over 'period' seconds.
formation::MissionReference figureEight(const Eigen::Vector3d &centre, double t, double period)
{
    const double w = 2.0 * M_PI / period, a = w * t;
    formation::MissionReference m = formation::MissionReference::hover(centre);
    m.position += Eigen::Vector3d(kFigureEightSize * std::sin(a), 0.5 * kFigureEightSize * std::sin(2 * a), 0.0);
    m.velocity = Eigen::Vector3d(kFigureEightSize * w * std::cos(a), kFigureEightSize * w * std::cos(2 * a), 0.0);
    return m;
}

struct Phase
{
    const char *name;
    double until;
};

} // namespace

QJsonObject flyHeadless(const HeadlessFlightOptions &options, const std::function<void(double)> &progress)
{
    // The thesis set-up (§2): drones 0.5 m apart, four per Crazyradio.
    const std::vector<sim::DroneSetup> setups = sim::droneGrid({options.drones, 4, 0.5, 4});
    const std::size_t n = setups.size();
    sim::SimulationSettings settings;
    settings.seed = options.seed;
    sim::SimulatedWorld world(setups, settings);
    std::vector<int> rigidBodies;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const sim::DroneSetup &s : setups) {
        rigidBodies.push_back(s.rigidBodyId);
        centre += s.initialPosition / static_cast<double>(n);
    }
    centre.z() = options.height;
    engine::HoverLoop hover(rigidBodies, setups.front().vehicle, setups.front().firmware.version);

    // The formation: a 1 m diamond for four, a grid otherwise, slots by minimum travel.
    const formation::ShapeKind kind = n == 4 ? formation::ShapeKind::Diamond : formation::ShapeKind::Grid;
    const std::vector<Eigen::Vector3d> offsets = formation::Shape::builtIn(kind, 1.0).slotOffsets(static_cast<int>(n)).value();

    const Phase phases[] = {{"take off", kTakeOffSeconds},
        {"formation", kTakeOffSeconds + kFormationSeconds},
        {"figure-eight", kTakeOffSeconds + kFormationSeconds + options.figureEightSeconds},
        {"hold", kTakeOffSeconds + 2 * kFormationSeconds + options.figureEightSeconds},
        {"land", kTakeOffSeconds + 2 * kFormationSeconds + options.figureEightSeconds + kLandSeconds},
        {"disarm", kTakeOffSeconds + 2 * kFormationSeconds + options.figureEightSeconds + kLandSeconds + kDisarmSeconds}};
    const double formationStart = phases[0].until, eightStart = phases[1].until, eightEnd = phases[2].until;
    const double landStart = phases[3].until, landEnd = phases[4].until, end = phases[5].until;

    std::unique_ptr<engine::FormationLoop> mpc;
    std::vector<double> deviationSum(n, 0.0), deviationMax(n, 0.0), solveTimes;
    double minDistance = std::numeric_limits<double>::infinity();
    int samples = 0;
    std::vector<Eigen::Vector3d> landingSpots(n);
    const auto wallStart = std::chrono::steady_clock::now();

    while (world.time() + 1e-9 < end) {
        const double t = world.time();
        if (t < formationStart || t >= landStart) {
            for (std::size_t i = 0; i < n; ++i) {
                Eigen::Vector3d target = setups[i].initialPosition + Eigen::Vector3d(0, 0, options.height);
                bool motorsOn = true;
                if (t >= landStart) {
                    target = landingSpots[i];
                    target.z() = std::max(0.0, options.height * (1.0 - (t - landStart) / (kLandSeconds - 0.5)));
                    motorsOn = t < landEnd && hover.estimate(i).position.z() > 0.03;
                }
                hover.setTarget(i, {target, motorsOn});
            }
            hover.tick(t, world.mocap(), world.radio());
        } else {
            if (!mpc) {
                std::vector<Eigen::Vector3d> positions, slotPositions;
                for (std::size_t i = 0; i < n; ++i) {
                    positions.push_back(hover.estimate(i).position);
                    slotPositions.push_back(centre + offsets[i]);
                }
                const std::vector<int> slotOfDrone = formation::SlotAssigner::assign(positions, slotPositions).value();
                engine::FormationLoop::Settings loopSettings;
                loopSettings.problem.speedReference = true; // thesis §6.9: the figure-eight is a moving reference
                auto structure = std::make_unique<formation::VirtualStructure>(
                    formation::VirtualStructure::create(formation::SlotAssigner::slotsForDrones(offsets, slotOfDrone)).value());
                mpc = engine::FormationLoop::create(rigidBodies, setups.front().vehicle, setups.front().firmware.version,
                    loopSettings, std::move(structure)).value();
            }
            mpc->setMission(t >= eightStart && t < eightEnd ? figureEight(centre, t - eightStart, options.figureEightSeconds)
                                                            : formation::MissionReference::hover(centre));
            const engine::FormationTick &tick = mpc->tick(t, world.mocap(), world.radio());
            solveTimes.push_back(tick.solveMicroseconds);
            minDistance = std::min(minDistance, tick.minPairDistance);
            if (t >= eightStart && t < eightEnd) {
                ++samples;
                for (std::size_t i = 0; i < n; ++i) {
                    const double error = (world.drone(i).state().body.position - mpc->reference(i).position).norm();
                    deviationSum[i] += error;
                    deviationMax[i] = std::max(deviationMax[i], error);
                }
            }
            for (std::size_t i = 0; i < n; ++i)
                landingSpots[i] = mpc->reference(i).position;
        }
        world.advanceBy(kControlPeriod);
        if (progress)
            progress(world.time() / end);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

    QJsonArray drones;
    bool allLanded = true;
    for (std::size_t i = 0; i < n; ++i) {
        const sim::SimulatedCrazyflie &cf = world.drone(i);
        const bool landed = cf.state().body.position.z() < 0.01;
        allLanded = allLanded && landed;
        QJsonObject d;
        d[QStringLiteral("name")] = setups[i].name;
        d[QStringLiteral("formation_mean_error_m")] = deviationSum[i] / std::max(1, samples);
        d[QStringLiteral("formation_max_error_m")] = deviationMax[i];
        d[QStringLiteral("landed")] = landed;
        d[QStringLiteral("battery_v")] = cf.batteryVoltage();
        d[QStringLiteral("link_quality_pct")] = world.radio().statistics(static_cast<int>(i)).linkQuality();
        d[QStringLiteral("ack_rate")] = world.radio().statistics(static_cast<int>(i)).ackRate();
        d[QStringLiteral("packets_rejected")] = static_cast<double>(cf.packetsRejected());
        d[QStringLiteral("supervisor")] = QString::fromLatin1(vehicle::toString(cf.firmware().commander().state()));
        drones.append(d);
    }
    std::sort(solveTimes.begin(), solveTimes.end());
    QJsonObject controller;
    controller[QStringLiteral("median_solve_us")] = solveTimes.empty() ? 0.0 : solveTimes[solveTimes.size() / 2];
    controller[QStringLiteral("rejected_steps")] = static_cast<double>(mpc ? mpc->rejectedSteps() : 0);
    controller[QStringLiteral("min_pair_distance_m")] = minDistance;
    QJsonArray phaseList;
    for (const Phase &p : phases)
        phaseList.append(QJsonObject{{QStringLiteral("phase"), QString::fromLatin1(p.name)}, {QStringLiteral("until_s"), p.until}});

    QJsonObject result;
    result[QStringLiteral("drones")] = drones;
    result[QStringLiteral("controller")] = controller;
    result[QStringLiteral("all_landed")] = allLanded;
    result[QStringLiteral("simulated_s")] = world.time();
    result[QStringLiteral("wall_s")] = wall;
    result[QStringLiteral("seed")] = static_cast<double>(options.seed);
    result[QStringLiteral("phases")] = phaseList;
    return result;
}

} // namespace swarm::app

#include "BenchSoak.h"

#include "engine/EngineObserver.h"
#include "mission/Mission.h"
#include "session/SimulatedSession.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTextStream>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>

namespace swarm::bench {

namespace {

/// A 29 g Crazyflie hovers 7.0 min on its 250 mAh cell (docs/simulation.md, "Onboard firmware").
constexpr double kStockCellHoverSeconds = 420.0;
constexpr double kLegSeconds = 600.0;        ///< s of figure-eight per mission phase
constexpr double kCheckpointSeconds = 600.0; ///< the peak resident set is read every 10 simulated minutes

/// Peak and current resident set of this process [MB] (VmHWM, VmRSS of /proc/self/status,
/// proc(5)); negative when not readable.
struct Memory
{
    double peakMb = -1.0, currentMb = -1.0;
};

Memory readMemory()
{
    Memory m;
    QFile file(QStringLiteral("/proc/self/status"));
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return m;
    for (QByteArray line = file.readLine(); !line.isEmpty(); line = file.readLine()) {
        const auto kilobytes = [&] { return line.mid(6).trimmed().split(' ').value(0).toDouble() / 1024.0; };
        if (line.startsWith("VmHWM:"))
            m.peakMb = kilobytes();
        else if (line.startsWith("VmRSS:"))
            m.currentMb = kilobytes();
    }
    return m;
}

mission::FaultEntry soakFault(mission::FaultEntry::Kind kind, int target, double start, double length)
{
    mission::FaultEntry f;
    f.kind = kind;
    f.target = target;
    f.start = start;
    f.end = start + length;
    return f;
}

struct SoakMission
{
    mission::Mission mission;
    int mocapDropouts = 0, radioBursts = 0, mocapLosses = 0;
};

/// The default mission with its figure-eight stretched (same speed: loops grow with the
/// duration) so take-off to touchdown lasts `minutes`, the faults of runSoakBenchmark, and the
/// batteries sized so the flight uses at most half their charge (a real cell would trip the
/// low-battery rule after about six minutes).
Result<SoakMission> soakMission(double minutes)
{
    SoakMission soak;
    mission::Mission &m = soak.mission;
    m = mission::Mission::builtInDefault();
    m.name += QStringLiteral("-soak");
    const auto eight = std::find_if(m.phases.begin(), m.phases.end(),
                                    [](const mission::Phase &p) { return p.kind == mission::Phase::Kind::Trajectory; });
    if (eight == m.phases.end())
        return makeError(m.name, QStringLiteral("the default mission has no trajectory phase to stretch"));
    double others = 0.0, before = 0.0;
    for (auto p = m.phases.begin(); p != m.phases.end(); ++p) {
        if (p != eight)
            others += p->duration;
        if (p < eight)
            before += p->duration;
    }
    const double total = minutes * 60.0;
    if (total <= others)
        return makeError(
            m.name,
            QStringLiteral("%1 min is shorter than the mission's other phases (%2 s)").arg(minutes).arg(others));
    // Ten-minute legs of whole loops (each ends where the next starts), the rest in the last: a
    // phase flies at most 100 loops (MissionValidator).
    const mission::Phase prototype = *eight;
    const double loopsPerSecond = prototype.trajectory.loops / prototype.duration;
    const double eightSeconds = total - others;
    std::vector<mission::Phase> legs;
    for (double left = eightSeconds; left > 1e-9;) {
        mission::Phase leg = prototype;
        leg.duration = std::min(left, kLegSeconds);
        leg.trajectory.loops = leg.duration * loopsPerSecond;
        legs.push_back(leg);
        left -= leg.duration;
    }
    m.phases.insert(m.phases.erase(eight), legs.begin(), legs.end());

    // Faults while the figure-eight flies, one slot per minute from 10 s into it; a slot is used
    // only if all of it (its last fault starts 40 s in) ends 10 s before the figure-eight does.
    const double first = before + 10.0, last = before + eightSeconds - 10.0;
    for (int k = 0; first + 60.0 * k + 45.0 < last; ++k) {
        const double slot = first + 60.0 * k;
        const int drone = k % static_cast<int>(m.drones.size());
        m.faults.push_back(soakFault(mission::FaultEntry::Kind::MocapLoss, drone, slot, 0.15));
        ++soak.mocapDropouts;
        m.faults.push_back(soakFault(mission::FaultEntry::Kind::RadioBlackout, -1, slot + 20.0, 0.3));
        ++soak.radioBursts;
        if (k % 5 == 4) {
            m.faults.push_back(soakFault(mission::FaultEntry::Kind::MocapLoss,
                                         (drone + 1) % static_cast<int>(m.drones.size()), slot + 40.0, 0.5));
            ++soak.mocapLosses;
        }
    }
    const double capacityScale = std::max(1.0, 2.0 * total / kStockCellHoverSeconds);
    for (mission::DroneEntry &d : m.drones)
        d.vehicleParameters.batteryCapacity *= capacityScale;
    if (Status valid = m.validate(m.name); !valid)
        return valid.error();
    return soak;
}

bool finite(const Eigen::Vector3d &v)
{
    return v.allFinite();
}

/// Counts, after every engine tick (on the ticking thread), the non-finite values among what
/// left for the radio, the engine's estimates and references, and the simulator's true states;
/// the rejected controller steps; and reads the peak resident set at each checkpoint.
class SoakWatch final : public engine::EngineObserver
{
public:
    SoakWatch(const sim::SimulatedWorld &world, double minutes)
        : m_world(world), m_minutes(minutes), m_wallStart(std::chrono::steady_clock::now())
    {}

    void tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample> drones) override
    {
        ++ticks;
        if (std::string_view(timing.solverStatus) == "rejected")
            ++rejectedSteps;
        for (const engine::DroneSample &d : drones) {
            if (!std::isfinite(d.setpoint.roll) || !std::isfinite(d.setpoint.pitch)
                || !std::isfinite(d.setpoint.yawRate))
                ++nonFiniteCommands;
            if (!finite(d.estimate.position) || !finite(d.estimate.velocity) || !std::isfinite(d.estimate.yaw)
                || !finite(d.referencePosition) || !finite(d.referenceVelocity))
                ++nonFiniteEstimates;
        }
        for (std::size_t i = 0; i < m_world.droneCount(); ++i) {
            const vehicle::RigidBodyState &body = m_world.drone(i).state().body;
            if (!finite(body.position) || !finite(body.velocity) || !finite(body.euler) || !finite(body.bodyRate)
                || !m_world.drone(i).motorDuty().allFinite())
                ++nonFiniteTruth;
        }
        if (timing.t >= m_nextMinute) {
            const Memory memory = readMemory();
            if (timing.t >= m_nextCheckpoint) {
                checkpoints.push_back({timing.t, memory.peakMb});
                m_nextCheckpoint += kCheckpointSeconds;
            }
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_wallStart).count();
            QTextStream(stderr) << QStringLiteral("soak: %1/%2 min simulated, %3 s wall, RSS %4 MB (peak %5 MB), "
                                                  "non-finite %6, rejected steps %7\n")
                                       .arg(timing.t / 60.0, 0, 'f', 0)
                                       .arg(m_minutes)
                                       .arg(wall, 0, 'f', 0)
                                       .arg(memory.currentMb, 0, 'f', 1)
                                       .arg(memory.peakMb, 0, 'f', 1)
                                       .arg(nonFiniteCommands + nonFiniteEstimates + nonFiniteTruth)
                                       .arg(rejectedSteps);
            m_nextMinute += 60.0;
        }
    }
    void eventRaised(const engine::EngineEvent &event) override
    {
        if (event.kind.startsWith(QLatin1String("safety.")))
            ++safetyEvents[event.kind];
    }
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}

    struct Checkpoint
    {
        double t = 0.0, peakMb = 0.0;
    };
    std::int64_t ticks = 0, rejectedSteps = 0;
    std::int64_t nonFiniteCommands = 0, nonFiniteEstimates = 0, nonFiniteTruth = 0; ///< drone-ticks with any
    std::vector<Checkpoint> checkpoints;
    std::map<QString, int> safetyEvents;

private:
    const sim::SimulatedWorld &m_world;
    double m_minutes;
    std::chrono::steady_clock::time_point m_wallStart;
    double m_nextMinute = 60.0, m_nextCheckpoint = kCheckpointSeconds;
};

} // namespace

Result<QJsonObject> runSoakBenchmark(const SoakBenchmarkOptions &options)
{
    auto soak = soakMission(options.minutes);
    if (!soak)
        return soak.error();
    QTemporaryDir dir;
    if (!dir.isValid())
        return makeError(QStringLiteral("soak"), QStringLiteral("no temporary directory: %1").arg(dir.errorString()));
    session::SessionOptions so;
    so.databasePath = dir.filePath(QStringLiteral("soak.db"));
    so.seed = options.seed;
    std::optional<SoakWatch> watch; // outlives the session, whose engine calls it
    auto session = session::SimulatedSession::create(soak->mission, so);
    if (!session)
        return session.error();
    watch.emplace(session.value()->world(), options.minutes);
    session.value()->engine().addObserver(&*watch);
    const Memory before = readMemory();
    const session::SessionResult result = session.value()->run();
    const Memory after = readMemory();
    watch->checkpoints.push_back({result.runSeconds, after.peakMb});

    QJsonArray checkpoints;
    for (const SoakWatch::Checkpoint &c : watch->checkpoints)
        checkpoints.append(
            QJsonObject{{QStringLiteral("simulated_minutes"), c.t / 60.0}, {QStringLiteral("max_rss_mb"), c.peakMb}});
    QJsonObject safety;
    for (const auto &[kind, count] : watch->safetyEvents)
        safety[kind] = count;
    int landed = 0;
    for (engine::FlightState s : result.finalStates)
        landed += s == engine::FlightState::Landed ? 1 : 0;
    session.value().reset(); // closes the run store: its file holds the whole run now
    const QJsonValue atTen =
        watch->checkpoints.size() > 1 ? QJsonValue(watch->checkpoints.front().peakMb) : QJsonValue();
    return QJsonObject{
        {QStringLiteral("benchmark"), QStringLiteral("soak")},
        {QStringLiteral("seed"), static_cast<double>(options.seed)},
        {QStringLiteral("simulated_seconds"), result.runSeconds},
        {QStringLiteral("wall_seconds"), result.wallSeconds},
        {QStringLiteral("ticks"), static_cast<double>(watch->ticks)},
        {QStringLiteral("completed"), result.completed},
        {QStringLiteral("finished"), result.finished},
        {QStringLiteral("failure"), result.failure},
        {QStringLiteral("drones_landed"), landed},
        {QStringLiteral("drones"), static_cast<int>(result.finalStates.size())},
        {QStringLiteral("mocap_dropouts"), soak->mocapDropouts},
        {QStringLiteral("radio_bursts"), soak->radioBursts},
        {QStringLiteral("mocap_losses"), soak->mocapLosses},
        {QStringLiteral("safety_events"), safety},
        {QStringLiteral("rejected_steps"), static_cast<double>(watch->rejectedSteps)},
        {QStringLiteral("non_finite_commands"), static_cast<double>(watch->nonFiniteCommands)},
        {QStringLiteral("non_finite_estimates"), static_cast<double>(watch->nonFiniteEstimates)},
        {QStringLiteral("non_finite_true_states"), static_cast<double>(watch->nonFiniteTruth)},
        {QStringLiteral("rss_mb_before_flight"), before.currentMb},
        {QStringLiteral("max_rss_mb_at_10_min"), atTen},
        {QStringLiteral("max_rss_mb_at_end"), after.peakMb},
        {QStringLiteral("max_rss_checkpoints"), checkpoints},
        {QStringLiteral("store_rows_dropped"), static_cast<double>(result.storeStats.dropped)},
        {QStringLiteral("store_mb"), static_cast<double>(QFileInfo(so.databasePath).size()) / (1024.0 * 1024.0)},
    };
}

} // namespace swarm::bench

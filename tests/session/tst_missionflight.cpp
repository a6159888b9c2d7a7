// The default mission end to end on virtual time: every drone lands, the run is in the store,
// and the formation meets the MPC issue's closed-loop numbers on the simulator's true positions. The thesis vehicle set
// (Crazyflie 2.0, firmware 2017: raw duty, no battery compensation) holds its altitude, judged on
// the simulator's true state rather than the engine's estimate.

#include "log/FormationMetrics.h"
#include "log/RunReader.h"
#include "mission/Mission.h"
#include "session/SimulatedSession.h"

#include <QDir>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

using namespace swarm;

class TestMissionFlight : public QObject
{
    Q_OBJECT

private slots:
    void defaultMissionLandsAndMeetsTheClosedLoopNumbers();
    void thesisVehicleHoldsItsAltitude_data();
    void thesisVehicleHoldsItsAltitude();

private:
    QTemporaryDir m_dir;
};

namespace {

/// The first formation episode judged on the simulator's true positions against the engine's
/// references, with the thresholds and windows of docs/metrics.md (log::MetricsSettings), and
/// the closest true approach of two airborne drones over the whole flight. Runs after every
/// engine tick, on the ticking thread.
class TrueFormation final : public engine::EngineObserver
{
public:
    explicit TrueFormation(const sim::SimulatedWorld &world) : m_world(world) {}

    void tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample> drones) override
    {
        const log::MetricsSettings metrics;
        std::vector<Eigen::Vector3d> airborne;
        bool allInFormation = !drones.empty(), allWithin = true;
        double deviation = 0.0;
        for (std::size_t i = 0; i < drones.size(); ++i) {
            const Eigen::Vector3d truth = m_world.drone(i).state().body.position;
            if (engine::isAirborne(drones[i].state))
                airborne.push_back(truth);
            allInFormation = allInFormation && drones[i].state == engine::FlightState::InFormation;
            const double error = (truth - drones[i].referencePosition).norm();
            allWithin = allWithin && error <= metrics.formationThreshold;
            deviation += error / static_cast<double>(drones.size());
        }
        for (std::size_t i = 0; i < airborne.size(); ++i) {
            for (std::size_t j = i + 1; j < airborne.size(); ++j)
                minDistance = std::min(minDistance, (airborne[i] - airborne[j]).norm());
        }
        if (!allInFormation) {
            m_episodeOver = m_episodeOver || m_start >= 0.0;
            return;
        }
        if (m_episodeOver)
            return;
        if (m_start < 0.0)
            m_start = timing.t;
        if (!timeToFormation && allWithin)
            timeToFormation = timing.t - m_start;
        if (timeToFormation && timing.t - m_start <= *timeToFormation + metrics.deviationWindow) {
            m_deviationSum += deviation;
            ++deviationTicks;
        }
    }
    void eventRaised(const engine::EngineEvent &) override {}
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}

    double meanDeviation() const { return deviationTicks > 0 ? m_deviationSum / deviationTicks : std::nan(""); }

    std::optional<double> timeToFormation; ///< s from the episode's start
    int deviationTicks = 0;
    double minDistance = std::numeric_limits<double>::infinity(); ///< m

private:
    const sim::SimulatedWorld &m_world;
    double m_start = -1.0, m_deviationSum = 0.0;
    bool m_episodeOver = false;
};

} // namespace

void TestMissionFlight::defaultMissionLandsAndMeetsTheClosedLoopNumbers()
{
    const QString db = m_dir.filePath(QStringLiteral("runs.db"));
    session::SessionOptions options;
    options.databasePath = db;
    const mission::Mission mission = mission::Mission::builtInDefault();
    std::optional<TrueFormation> truth; // outlives the session, whose engine calls it
    auto session = session::SimulatedSession::create(mission, options);
    QVERIFY2(session, qPrintable(session ? QString() : session.error().toString()));
    truth.emplace(session.value()->world());
    session.value()->engine().addObserver(&*truth);
    const session::SessionResult result = session.value()->run();
    QVERIFY2(result.completed, qPrintable(result.failure));
    QVERIFY(result.allLanded);
    for (std::size_t i = 0; i < session.value()->world().droneCount(); ++i) {
        QVERIFY(session.value()->world().drone(i).state().body.position.z() < 0.02);
        QVERIFY(session.value()->world().drone(i).motorDuty().isZero(0.0));
    }
    QCOMPARE(result.storeStats.dropped, quint64{0});
    qInfo("simulated %.1f s in %.2f s wall", result.runSeconds, result.wallSeconds);

    // The run is in the store with its events: four drones, all landed, no safety rule fired.
    auto reader = log::RunReader::open(db);
    QVERIFY(reader);
    auto metrics = log::computeRunMetrics(reader.value(), result.runId);
    QVERIFY2(metrics, qPrintable(metrics ? QString() : metrics.error().toString()));
    const log::RunMetrics &m = metrics.value();
    QCOMPARE(m.droneCount, 4);
    QVERIFY(m.allLanded);
    QCOMPARE(m.safetyEvents, 0);
    QVERIFY(!m.episodes.empty());

    // The closed-loop numbers on the true positions.
    QVERIFY2(truth->timeToFormation, "the true positions never were all within the formation threshold");
    const double radius = mission.controller.problem.collisionRadius;
    qInfo("true: T_f %.2f s, mean deviation %.1f mm over %d ticks, min distance %.3f m (R_r %.2f m)",
          *truth->timeToFormation, truth->meanDeviation() * 1e3, truth->deviationTicks, truth->minDistance, radius);
    QVERIFY(truth->deviationTicks > 100);
    QVERIFY(*truth->timeToFormation <= 6.0);     // issue 3: time to formation <= 6 s
    QVERIFY(truth->meanDeviation() < 0.02);      // mean deviation after formation < 2 cm
    QVERIFY(truth->minDistance >= 0.9 * radius); // >= 0.9 R_r
}

void TestMissionFlight::thesisVehicleHoldsItsAltitude_data()
{
    // Steady state only: each window starts 10 s into its phase. The hand-off from the hover PID
    // to the MPC restarts the MPC's force bias, which needs about 8 s to rebuild (docs/controller.md).
    QTest::addColumn<bool>("formation");
    QTest::addColumn<double>("from");
    QTest::addColumn<double>("to");
    QTest::newRow("hover (hover PID)") << false << 10.0 << 15.0;
    QTest::newRow("diamond (MPC, leader-referenced)") << true << 10.0 << 15.0;
}

void TestMissionFlight::thesisVehicleHoldsItsAltitude()
{
    QFETCH(bool, formation);
    QFETCH(double, from);
    QFETCH(double, to);
    // The shipped thesis mission (its vehicle preset resolves next to the file), without its
    // scheduled faults, flying only a long hover or a long formation hold at 1.2 m.
    const QString path = QDir(QStringLiteral(SWARM_TEST_RESOURCE_DIR)).filePath(QStringLiteral("missions/thesis-two-dongles-faults.json"));
    auto loaded = mission::Mission::fromJsonFile(path);
    QVERIFY2(loaded, qPrintable(loaded ? QString() : loaded.error().toString()));
    mission::Mission m = loaded.value();
    QCOMPARE(m.drones.front().vehicleParameters.name, QStringLiteral("crazyflie-2.0-thesis"));
    QVERIFY(m.drones.front().firmware == vehicle::FirmwareVersion::Fw2017);
    m.faults.clear();
    const double height = 1.2;
    QCOMPARE(m.formation.shape.altitude, height);
    mission::Phase takeOff = m.phases.front(), land = m.phases.back();
    QCOMPARE(takeOff.height, height);
    mission::Phase hold;
    hold.kind = formation ? mission::Phase::Kind::GoToFormation : mission::Phase::Kind::Hold;
    hold.duration = to + 1.0;
    m.phases = {takeOff, hold, land};
    QVERIFY2(m.validate(m.name), "the edited mission is invalid");

    session::SessionOptions options; // nothing recorded: the true state is read live
    auto created = session::SimulatedSession::create(m, options);
    QVERIFY2(created, qPrintable(created ? QString() : created.error().toString()));
    session::SimulatedSession &session = *created.value();

    // The phase starts when the engine says so; the progress callback runs on the ticking thread
    // about every 0.1 s, where the world may be read.
    double holdStart = -1.0, worst = 0.0, sum = 0.0;
    int samples = 0;
    const std::size_t drones = m.drones.size();
    const engine::FlightState holding = formation ? engine::FlightState::InFormation : engine::FlightState::Hovering;
    double planned = 0.0;
    for (const mission::Phase &p : m.phases)
        planned += p.duration;
    const session::SessionResult result = session.run([&](double fraction) {
        const double t = fraction * (planned + 2.0); // SimulatedSession::afterTick's fraction, undone
        bool all = true;
        for (std::size_t i = 0; i < drones; ++i)
            all = all && session.engine().state(i) == holding;
        if (!all) {
            holdStart = -1.0;
            return;
        }
        if (holdStart < 0.0)
            holdStart = t;
        const double elapsed = t - holdStart;
        if (elapsed < from || elapsed > to)
            return;
        for (std::size_t i = 0; i < drones; ++i) {
            const double error = session.world().drone(i).state().body.position.z() - height;
            worst = std::max(worst, std::abs(error));
            sum += error;
            ++samples;
        }
    });
    QVERIFY2(result.completed, qPrintable(result.failure));
    QVERIFY(result.allLanded);
    QVERIFY2(samples >= static_cast<int>(drones) * 40, qPrintable(QStringLiteral("%1 samples in the window").arg(samples)));
    qInfo("true altitude error %.1f s to %.1f s into the phase: mean %+.1f mm, worst %.1f mm",
        from, to, sum / samples * 1e3, worst * 1e3);
    // Issue 10 item 7: the thesis set flew 0.2-0.35 m high; it must hold 1.2 m within 2 cm.
    QVERIFY2(worst < 0.02, qPrintable(QStringLiteral("worst true altitude error %1 m").arg(worst)));
}

QTEST_GUILESS_MAIN(TestMissionFlight)
#include "tst_missionflight.moc"

// Each safety rule of the engine fires in a scripted fault during the default mission, and the
// swarm ends on the ground (landed, crashed with its motors off, or stopped), never flying away:
// judged on the simulator's true positions and motors, not on the engine's estimates.
// tests/session/tst_faultmatrix.cpp flies every fault in hover and in formation on two vehicles.

#include "log/RunReader.h"
#include "mission/Mission.h"
#include "session/SimulatedSession.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <optional>
#include <set>

using namespace swarm;
using engine::FlightState;

Q_DECLARE_METATYPE(engine::SafetySettings)
Q_DECLARE_METATYPE(std::vector<mission::FaultEntry>)

class TestSafetyRules : public QObject
{
    Q_OBJECT

private slots:
    void ruleFiresAndTheSwarmEndsDown_data();
    void ruleFiresAndTheSwarmEndsDown();

private:
    QTemporaryDir m_dir;
};

namespace {

constexpr double kFaultTime = 16.0; // s: mid figure-eight in the default mission

mission::FaultEntry fault(mission::FaultEntry::Kind kind, int target, double start, double end, double value = 0.0)
{
    mission::FaultEntry f;
    f.kind = kind;
    f.target = target;
    f.start = start;
    f.end = end;
    f.value = value;
    return f;
}

/// Watches the simulator's true positions after every engine tick (on the ticking thread) and
/// keeps the first moment a drone was outside `box`.
class TrueFence final : public engine::EngineObserver
{
public:
    TrueFence(const sim::SimulatedWorld &world, const Eigen::AlignedBox3d &box) : m_world(world), m_box(box) {}

    void tickCompleted(const engine::TickTiming &, std::span<const engine::DroneSample>) override
    {
        ++ticks;
        for (std::size_t i = 0; i < m_world.droneCount() && firstEscape.isEmpty(); ++i) {
            const Eigen::Vector3d p = m_world.drone(i).state().body.position;
            if (!m_box.contains(p))
                firstEscape = QStringLiteral("drone %1 at (%2, %3, %4) m at %5 s, outside the hard geofence")
                                  .arg(i)
                                  .arg(p.x())
                                  .arg(p.y())
                                  .arg(p.z())
                                  .arg(m_world.time());
        }
    }
    void eventRaised(const engine::EngineEvent &) override {}
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}

    int ticks = 0;
    QString firstEscape; ///< empty: never
private:
    const sim::SimulatedWorld &m_world;
    Eigen::AlignedBox3d m_box;
};

} // namespace

void TestSafetyRules::ruleFiresAndTheSwarmEndsDown_data()
{
    QTest::addColumn<std::vector<mission::FaultEntry>>("faults");
    QTest::addColumn<engine::SafetySettings>("safety");
    QTest::addColumn<int>("rejections");
    QTest::addColumn<QString>("eventKind");
    QTest::addColumn<int>("eventDrone"); // -1: swarm-wide
    QTest::addColumn<QString>("droneEnds"); // the final state of eventDrone (or of all)
    QTest::addColumn<QString>("followUp");  // another event the response must cause ("" none)

    const engine::SafetySettings defaults;
    using K = mission::FaultEntry::Kind;

    QTest::newRow("mocap loss") << std::vector<mission::FaultEntry>{fault(K::MocapLoss, 1, kFaultTime,
                                                                          kFaultTime + 4.0)}
                                << defaults << 0 << QStringLiteral("safety.mocap_lost") << 1
                                << QStringLiteral("crashed") << QStringLiteral("formation.reassigned");
    QTest::newRow("low battery") << std::vector<mission::FaultEntry>{fault(K::BatteryDrop, 2, kFaultTime, kFaultTime,
                                                                           0.97)}
                                 << defaults << 0 << QStringLiteral("safety.low_battery") << 2
                                 << QStringLiteral("landed") << QStringLiteral("formation.reassigned");
    engine::SafetySettings fence = defaults;
    fence.geofence.max().x() = 0.9; // the figure-eight is 2 m wide: the swarm's +x side crosses x = 0.9
    QTest::newRow("geofence") << std::vector<mission::FaultEntry>{} << fence << 0 << QStringLiteral("safety.geofence")
                              << -1 << QStringLiteral("landed") << QStringLiteral("state.landing");
    QTest::newRow("radio blackout") << std::vector<mission::FaultEntry>{fault(K::RadioBlackout, 0, kFaultTime,
                                                                              kFaultTime + 5.0)}
                                    << defaults << 0 << QStringLiteral("safety.radio_lost") << -1
                                    << QStringLiteral("crashed") << QString();
    QTest::newRow("forced controller failure")
        << std::vector<mission::FaultEntry>{} << defaults << 200 << QStringLiteral("safety.controller_failure") << -1
        << QStringLiteral("landed") << QStringLiteral("state.landing");
    engine::SafetySettings close = defaults;
    close.minDistance = 0.45; // the default mission's closest approach is ~0.41 m
    QTest::newRow("minimum distance") << std::vector<mission::FaultEntry>{} << close << 0
                                      << QStringLiteral("safety.min_distance") << -1 << QStringLiteral("emergency")
                                      << QStringLiteral("state.emergency");
}

void TestSafetyRules::ruleFiresAndTheSwarmEndsDown()
{
    QFETCH(std::vector<mission::FaultEntry>, faults);
    QFETCH(engine::SafetySettings, safety);
    QFETCH(int, rejections);
    QFETCH(QString, eventKind);
    QFETCH(int, eventDrone);
    QFETCH(QString, droneEnds);
    QFETCH(QString, followUp);

    mission::Mission m = mission::Mission::builtInDefault();
    m.faults = faults;
    session::SessionOptions options;
    options.databasePath = m_dir.filePath(QStringLiteral("%1.db").arg(QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_'))));
    options.safety = safety;
    options.injectedRejections = rejections;
    options.rejectAt = kFaultTime;
    options.recordPackets = false;
    std::optional<TrueFence> truth; // outlives the session, whose engine calls it
    auto session = session::SimulatedSession::create(m, options);
    QVERIFY2(session, qPrintable(session ? QString() : session.error().toString()));
    Eigen::AlignedBox3d hard = safety.geofence;
    hard.min().array() -= safety.geofenceHardMargin;
    hard.max().array() += safety.geofenceHardMargin;
    truth.emplace(session.value()->world(), hard);
    session.value()->engine().addObserver(&*truth);
    const session::SessionResult result = session.value()->run();

    // The rule fired, and for the drone expected.
    auto reader = log::RunReader::open(options.databasePath);
    QVERIFY(reader);
    const auto events = reader.value().events(result.runId);
    QVERIFY(events);
    int fired = 0;
    double firedAt = -1.0;
    bool followedUp = followUp.isEmpty();
    std::set<int> firedDrones;
    for (const log::EventRecord &e : events.value()) {
        if (firedAt >= 0.0 && e.kind == followUp && e.t >= firedAt)
            followedUp = true;
        if (e.kind == eventKind) {
            ++fired;
            if (firedAt < 0.0)
                firedAt = e.t;
            firedDrones.insert(e.drone.value_or(-1));
            qInfo("%s at %.2f s, drone %d: %s", qPrintable(e.kind), e.t, e.drone.value_or(-1), qPrintable(e.message));
        }
    }
    QVERIFY2(fired > 0, qPrintable(eventKind + QStringLiteral(" never fired")));
    QVERIFY2(followedUp, qPrintable(followUp + QStringLiteral(" did not follow ") + eventKind));
    if (eventDrone >= 0)
        QCOMPARE(firedDrones, std::set<int>{eventDrone});

    // The drone(s) concerned end in the expected state.
    for (std::size_t i = 0; i < result.finalStates.size(); ++i) {
        const bool concerned = eventDrone < 0 ? firedDrones.count(static_cast<int>(i)) > 0 : static_cast<int>(i) == eventDrone;
        if (concerned)
            QCOMPARE(QString::fromLatin1(engine::toString(result.finalStates[i])), droneEnds);
    }

    // Never flying away: every drone ends on the floor with its motors off, and no drone ever
    // left the geofence grown by its hard margin, judged on the simulator's true positions at
    // every tick (the engine's estimate freezes while the mocap has lost a drone).
    QVERIFY2(truth->ticks > 1000, qPrintable(QStringLiteral("%1 ticks watched").arg(truth->ticks)));
    QVERIFY2(truth->firstEscape.isEmpty(), qPrintable(truth->firstEscape));
    for (std::size_t i = 0; i < session.value()->world().droneCount(); ++i) {
        const sim::SimulatedCrazyflie &cf = session.value()->world().drone(i);
        QVERIFY2(cf.state().body.position.z() < 0.05, qPrintable(QStringLiteral("drone %1 still at z = %2").arg(i).arg(cf.state().body.position.z())));
        QVERIFY2(cf.motorDuty().isZero(0.0), qPrintable(QStringLiteral("drone %1's motors still driven").arg(i)));
    }
    // Finished only when the script played to its end and every drone landed under control.
    const bool everyoneLanded = std::all_of(result.finalStates.begin(), result.finalStates.end(), [](FlightState s) { return s == FlightState::Landed; });
    QCOMPARE(result.finished, result.completed && everyoneLanded);
    QVERIFY2(result.runSeconds < 80.0, "the mission ended");
}

QTEST_GUILESS_MAIN(TestSafetyRules)
#include "tst_safetyrules.moc"

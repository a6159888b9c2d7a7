// The pre-flight check before take-off, on the simulated swarm (low battery, not tracked, outside
// the geofence, tumbled; the locked supervisor and the radio budget are in
// tests/engine/tst_firmwaresupervisor.cpp): a drone that fails one of its checks stays on the ground (judged on the simulator's true position and motor commands at
// every tick, not on the engine's label), the event names the check with its measured value,
// and the other drones fly the whole mission.

#include "engine/EngineObserver.h"
#include "log/RunReader.h"
#include "mission/Mission.h"
#include "session/SimulatedSession.h"

#include <QLoggingCategory>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace swarm;
using engine::FlightState;

Q_DECLARE_METATYPE(mission::FaultEntry)

class TestPreflight : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QLoggingCategory::setFilterRules(QStringLiteral("swarm.*.info=false\nswarm.*.debug=false")); }
    void failedDroneStaysOnTheGround_data();
    void failedDroneStaysOnTheGround();

private:
    QTemporaryDir m_dir;
};

namespace {

constexpr std::size_t kFailing = 1; // cf2

/// Records whether the failing drone ever left the floor or spun a motor.
class GroundWatch : public engine::EngineObserver
{
public:
    explicit GroundWatch(sim::SimulatedWorld &world) : m_world(world) {}
    void tickCompleted(const engine::TickTiming &, std::span<const engine::DroneSample>) override
    {
        const sim::SimulatedCrazyflie &cf = m_world.drone(kFailing);
        m_highest = std::max(m_highest, cf.state().body.position.z());
        for (std::uint16_t m : cf.firmware().motorCommands())
            m_motorMax = std::max<int>(m_motorMax, m);
    }
    void eventRaised(const engine::EngineEvent &) override {}
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}

    double m_highest = 0.0;
    int m_motorMax = 0;

private:
    sim::SimulatedWorld &m_world;
};

mission::FaultEntry fault(mission::FaultEntry::Kind kind, double start, double end, double value)
{
    mission::FaultEntry f;
    f.kind = kind;
    f.target = static_cast<int>(kFailing);
    f.start = start;
    f.end = end;
    f.value = value;
    return f;
}

} // namespace

void TestPreflight::failedDroneStaysOnTheGround_data()
{
    QTest::addColumn<mission::FaultEntry>("fault");
    QTest::addColumn<QString>("reason"); // what the refusal must say
    // 90 % of the charge gone before the take-off: the cell rests below 3.8 V.
    QTest::newRow("low battery") << fault(mission::FaultEntry::Kind::BatteryDrop, 0.05, 0.05, 0.9)
                                 << QStringLiteral("battery: 3.");
    // Connected and tracked at 0.3 s, then out of the cameras' view before the take-off at 1.3 s.
    QTest::newRow("not tracked") << fault(mission::FaultEntry::Kind::MocapLoss, 0.6, 1000.0, 0.0)
                                 << QStringLiteral("tracking: no pose for");
    // Put down 5 m further along x than the mission says, beyond the geofence's face.
    QTest::newRow("outside the geofence")
        << fault(mission::FaultEntry::Kind::Displaced, 0.05, 0.05, 5.0) << QStringLiteral("geofence: at (4.75,");
    // Knocked over on the floor: its firmware's supervisor finds it tumbled after 1 s on its side.
    QTest::newRow("tumbled") << fault(mission::FaultEntry::Kind::TipOver, 0.05, 1000.0, 0.0)
                             << QStringLiteral("supervisor: tumbled");
}

void TestPreflight::failedDroneStaysOnTheGround()
{
    QFETCH(mission::FaultEntry, fault);
    QFETCH(QString, reason);
    mission::Mission m = mission::Mission::builtInDefault();
    m.faults = {fault};
    session::SessionOptions options;
    options.databasePath = m_dir.filePath(QStringLiteral("%1.db").arg(QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_'))));
    options.recordPackets = false;
    auto created = session::SimulatedSession::create(m, options);
    QVERIFY2(created, qPrintable(created ? QString() : created.error().toString()));
    session::SimulatedSession &session = *created.value();
    GroundWatch watch(session.world());
    session.engine().addObserver(&watch);
    const session::SessionResult result = session.run();

    // Physically on the ground all along: never 2 cm up, no motor ever commanded.
    QVERIFY2(watch.m_highest < 0.02, qPrintable(QString::number(watch.m_highest)));
    QCOMPARE(watch.m_motorMax, 0);
    QCOMPARE(result.finalStates[kFailing], FlightState::Ready);

    // The refusal names the check and its value; the others flew the whole mission.
    auto reader = log::RunReader::open(options.databasePath);
    QVERIFY(reader);
    const auto events = reader.value().events(result.runId);
    QVERIFY(events);
    bool refused = false, reported = false;
    for (const log::EventRecord &e : events.value()) {
        if (e.drone != static_cast<int>(kFailing))
            continue;
        refused = refused || (e.kind == QLatin1String("command.refused") && e.message.contains(QStringLiteral("pre-flight failed")) && e.message.contains(reason));
        reported = reported || (e.kind == QLatin1String("preflight.failed") && e.message.contains(QStringLiteral("FAILED")));
    }
    QVERIFY2(refused, qPrintable(reason));
    QVERIFY(reported);
    QVERIFY2(result.completed, qPrintable(result.failure));
    for (std::size_t i = 0; i < result.finalStates.size(); ++i) {
        if (i != kFailing)
            QCOMPARE(result.finalStates[i], FlightState::Landed);
    }
    for (std::size_t i = 0; i < session.world().droneCount(); ++i) {
        if (i != kFailing)
            QVERIFY(session.world().drone(i).state().body.position.z() < 0.05);
    }
}

QTEST_GUILESS_MAIN(TestPreflight)
#include "tst_preflight.moc"

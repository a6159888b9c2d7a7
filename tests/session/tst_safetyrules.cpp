// Each safety rule of the engine fires in a scripted fault during the default mission, and the
// swarm ends on the ground (landed, crashed with its motors off, or stopped), never flying away.
// tests/session/tst_faultmatrix.cpp flies every fault in hover and in formation on two vehicles.

#include "log/RunReader.h"
#include "mission/Mission.h"
#include "session/SimulatedSession.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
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

    QTest::newRow("mocap loss") << std::vector<mission::FaultEntry>{fault(K::MocapLoss, 1, kFaultTime, kFaultTime + 4.0)}
                                << defaults << 0 << QStringLiteral("safety.mocap_lost") << 1 << QStringLiteral("crashed")
                                << QStringLiteral("formation.reassigned");
    QTest::newRow("low battery") << std::vector<mission::FaultEntry>{fault(K::BatteryDrop, 2, kFaultTime, kFaultTime, 0.97)}
                                 << defaults << 0 << QStringLiteral("safety.low_battery") << 2 << QStringLiteral("landed")
                                 << QStringLiteral("formation.reassigned");
    engine::SafetySettings fence = defaults;
    fence.geofence.max().x() = 0.9; // the figure-eight is 2 m wide: the swarm's +x side crosses x = 0.9
    QTest::newRow("geofence") << std::vector<mission::FaultEntry>{} << fence << 0 << QStringLiteral("safety.geofence") << -1
                              << QStringLiteral("landed") << QStringLiteral("state.landing");
    QTest::newRow("radio blackout") << std::vector<mission::FaultEntry>{fault(K::RadioBlackout, 0, kFaultTime, kFaultTime + 5.0)}
                                    << defaults << 0 << QStringLiteral("safety.radio_lost") << -1 << QStringLiteral("crashed") << QString();
    QTest::newRow("forced controller failure") << std::vector<mission::FaultEntry>{} << defaults << 200
                                               << QStringLiteral("safety.controller_failure") << -1 << QStringLiteral("landed")
                                               << QStringLiteral("state.landing");
    engine::SafetySettings close = defaults;
    close.minDistance = 0.45; // the default mission's closest approach is ~0.41 m
    QTest::newRow("minimum distance") << std::vector<mission::FaultEntry>{} << close << 0 << QStringLiteral("safety.min_distance") << -1
                                      << QStringLiteral("emergency") << QStringLiteral("state.emergency");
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
    auto session = session::SimulatedSession::create(m, options);
    QVERIFY2(session, qPrintable(session ? QString() : session.error().toString()));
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
    // left the geofence grown by its hard margin (true positions from the simulator's samples).
    for (std::size_t i = 0; i < session.value()->world().droneCount(); ++i) {
        const sim::SimulatedCrazyflie &cf = session.value()->world().drone(i);
        QVERIFY2(cf.state().body.position.z() < 0.05, qPrintable(QStringLiteral("drone %1 still at z = %2").arg(i).arg(cf.state().body.position.z())));
        QVERIFY(!engine::isAirborne(result.finalStates[i]));
    }
    // Finished only when the script played to its end and every drone landed under control.
    const bool everyoneLanded = std::all_of(result.finalStates.begin(), result.finalStates.end(), [](FlightState s) { return s == FlightState::Landed; });
    QCOMPARE(result.finished, result.completed && everyoneLanded);
    const auto samples = reader.value().samples(result.runId);
    QVERIFY(samples);
    Eigen::AlignedBox3d hard = safety.geofence;
    hard.min().array() -= safety.geofenceHardMargin;
    hard.max().array() += safety.geofenceHardMargin;
    for (const log::SampleRecord &s : samples.value())
        QVERIFY(hard.contains(Eigen::Vector3d(s.position[0], s.position[1], s.position[2])));
    QVERIFY2(result.simulatedSeconds < 80.0, "the mission ended");
}

QTEST_GUILESS_MAIN(TestSafetyRules)
#include "tst_safetyrules.moc"

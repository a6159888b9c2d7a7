// Every fault a ground station must survive, injected into the simulated world while the swarm
// hovers and while it flies in formation, on the default vehicle and on the thesis vehicle set
// (Crazyflie 2.0, 2017 firmware, leader-referenced formation). Judged on what physically happened
// in the simulator, tick by tick: the true positions and the motor commands of the simulated
// firmware, never the engine's estimates or labels. Then the outcome: the drone hit by the fault
// ends landed, stopped or crashed with a reason, the others fly the whole script, and the run's
// stored status agrees with the session's (and so with the CLI's exit code).

#include "engine/EngineObserver.h"
#include "log/RunReader.h"
#include "mission/Mission.h"
#include "session/SimulatedSession.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLoggingCategory>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace swarm;
using engine::FlightState;

class TestFaultMatrix : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QLoggingCategory::setFilterRules(QStringLiteral("swarm.*.info=false")); }
    void everyFaultEndsSafe_data();
    void everyFaultEndsSafe();
    void shippedFaultMissionFliesItsScript();

private:
    QTemporaryDir m_dir;
};

namespace {

// The mission's timeline (connect and the pre-flight rest take about 1.3 s): hovering from about
// 3.5 s, the formation formed by about 10 s.
constexpr double kHoverFault = 6.3;     // s
constexpr double kFormationFault = 12.0; // s
constexpr int kTarget = 1;              // cf2, alone on dongle 1
// m: noise, and the mocapTimeout (0.25 s) before the loss is detected, in which the controller
// still flies the frozen estimate; measured up to 2.1 cm (clang sanitizer build, filter on). A blind
// descent that climbs (thrust ratio 1.15) rises over a metre.
constexpr double kHeightTolerance = 0.03;

QJsonObject object(std::initializer_list<QPair<QString, QJsonValue>> fields)
{
    QJsonObject o;
    for (const auto &f : fields)
        o.insert(f.first, f.second);
    return o;
}

/// The default mission with a script that leaves time to hover and to hold a formation, cf2
/// alone on a second dongle, on the default or the thesis vehicle set.
QJsonObject matrixMission(bool thesisVehicle)
{
    QJsonObject m = mission::Mission::builtInDefault().toJsonObject();
    m.insert(QStringLiteral("name"), QStringLiteral("fault-matrix"));
    QJsonObject swarm = m.value(QStringLiteral("swarm")).toObject();
    QJsonArray drones = swarm.value(QStringLiteral("drones")).toArray();
    for (int i = 0; i < drones.size(); ++i) {
        QJsonObject d = drones[i].toObject();
        d.insert(QStringLiteral("uri"), QStringLiteral("radio://%1/80/2M/E7E7E7E70%2").arg(i == kTarget ? 1 : 0).arg(i + 1));
        if (thesisVehicle) {
            d.insert(QStringLiteral("vehicle"), QStringLiteral("crazyflie-2.0-thesis"));
            d.insert(QStringLiteral("firmware"), QStringLiteral("2017"));
        }
        drones[i] = d;
    }
    swarm.insert(QStringLiteral("drones"), drones);
    m.insert(QStringLiteral("swarm"), swarm);
    if (thesisVehicle) {
        QJsonObject formation = m.value(QStringLiteral("formation")).toObject();
        formation.insert(QStringLiteral("taxonomy"), QStringLiteral("leader-referenced"));
        formation.insert(QStringLiteral("leader"), QStringLiteral("cf2")); // the drone the faults hit
        m.insert(QStringLiteral("formation"), formation);
    }
    m.insert(QStringLiteral("phases"), QJsonArray{
        object({{QStringLiteral("kind"), QStringLiteral("take_off")}, {QStringLiteral("height"), 1.0}, {QStringLiteral("duration"), 6.0}}),
        object({{QStringLiteral("kind"), QStringLiteral("go_to_formation")}, {QStringLiteral("duration"), 6.0}}),
        object({{QStringLiteral("kind"), QStringLiteral("hold")}, {QStringLiteral("duration"), 8.0}}),
        object({{QStringLiteral("kind"), QStringLiteral("land")}, {QStringLiteral("duration"), 5.0}}),
    });
    return m;
}

QJsonObject fault(const QString &kind, double start, double end = -1.0, double value = -1.0, int motor = 0)
{
    QJsonObject f{{QStringLiteral("kind"), kind}, {QStringLiteral("start"), start}};
    if (kind == QLatin1String("radio_blackout"))
        f.insert(QStringLiteral("dongle"), 1);
    else
        f.insert(QStringLiteral("drone"), QStringLiteral("cf2"));
    if (end >= 0.0)
        f.insert(QStringLiteral("end"), end);
    if (value >= 0.0)
        f.insert(QStringLiteral("value"), value);
    if (motor > 0)
        f.insert(QStringLiteral("motor"), motor);
    return f;
}

/// Watches the simulated world after every engine tick: the physical truth.
class TruthObserver : public engine::EngineObserver
{
public:
    TruthObserver(sim::SimulatedWorld &world, const Eigen::AlignedBox3d &fence, int blindDrone, double blindFrom, double blindUntil)
        : m_world(world), m_fence(fence), m_blindDrone(static_cast<std::size_t>(blindDrone)), m_blindFrom(blindFrom), m_blindUntil(blindUntil)
    {
    }

    void tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample>) override
    {
        for (std::size_t i = 0; i < m_world.droneCount(); ++i) {
            const Eigen::Vector3d p = m_world.drone(i).state().body.position;
            if (!m_fence.contains(p) && m_outside.isEmpty())
                m_outside = QStringLiteral("drone %1 at (%2, %3, %4) m at t = %5 s").arg(i).arg(p.x()).arg(p.y()).arg(p.z()).arg(timing.t);
        }
        // While the target is blind (its mocap fault), it never rises above where it was.
        if (m_blindFrom >= 0.0 && timing.t >= m_blindFrom && timing.t < m_blindUntil) {
            const double z = m_world.drone(m_blindDrone).state().body.position.z();
            if (m_heightAtLoss < 0.0)
                m_heightAtLoss = z;
            m_highestBlind = std::max(m_highestBlind, z);
        }
    }

    void eventRaised(const engine::EngineEvent &) override {}
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}

    QString m_outside;         ///< the first sample outside the fence, if any
    double m_heightAtLoss = -1.0;
    double m_highestBlind = -1.0;

private:
    sim::SimulatedWorld &m_world;
    Eigen::AlignedBox3d m_fence;
    std::size_t m_blindDrone;
    double m_blindFrom, m_blindUntil;
};

} // namespace

void TestFaultMatrix::everyFaultEndsSafe_data()
{
    QTest::addColumn<bool>("thesisVehicle");
    QTest::addColumn<QJsonArray>("faults");
    QTest::addColumn<QJsonObject>("safety");   // overrides of the mission's safety section
    QTest::addColumn<QJsonArray>("trajectory"); // an extra trajectory phase before the hold
    QTest::addColumn<int>("rejections");        // controller steps forced to be rejected
    QTest::addColumn<double>("at");             // fault time [s]
    QTest::addColumn<QStringList>("targetEnds"); // allowed final states of cf2
    QTest::addColumn<QString>("event");         // the event that must name cf2 (or the swarm)
    QTest::addColumn<bool>("othersFinish");     // the other three land after the whole script

    for (const bool thesis : {false, true}) {
        for (const bool inFormation : {false, true}) {
            const double at = inFormation ? kFormationFault : kHoverFault;
            const QString prefix = QStringLiteral("%1 %2 ").arg(thesis ? QStringLiteral("thesis") : QStringLiteral("default"),
                inFormation ? QStringLiteral("formation") : QStringLiteral("hover"));
            const auto row = [&](const char *name, QJsonArray faults, QStringList ends, const QString &event, bool othersFinish) {
                QTest::newRow(qPrintable(prefix + QLatin1String(name)))
                    << thesis << faults << QJsonObject() << QJsonArray() << 0 << at << ends << event << othersFinish;
            };
            const QStringList landed{QStringLiteral("landed")};
            const QStringList crashed{QStringLiteral("crashed")};
            row("mocap loss 0.5 s", {fault(QStringLiteral("mocap_loss"), at, at + 0.5)}, landed, QStringLiteral("safety.mocap_lost"), true);
            row("mocap loss 3 s", {fault(QStringLiteral("mocap_loss"), at, at + 3.0)}, {QStringLiteral("crashed"), QStringLiteral("landed")},
                QStringLiteral("safety.mocap_lost"), true);
            row("mocap loss for ever", {fault(QStringLiteral("mocap_loss"), at, 1000.0)}, crashed, QStringLiteral("safety.mocap_lost"), true);
            row("radio blackout 1 s", {fault(QStringLiteral("radio_blackout"), at, at + 1.0)}, landed, QStringLiteral("safety.radio_lost"), true);
            row("radio blackout 2.5 s", {fault(QStringLiteral("radio_blackout"), at, at + 2.5)}, crashed, QStringLiteral("safety.radio_lost"), true);
            QJsonObject all = fault(QStringLiteral("radio_blackout"), at, at + 2.5);
            all.insert(QStringLiteral("dongle"), -1);
            row("radio blackout of every dongle", {all}, crashed, QStringLiteral("safety.radio_lost"), false);
            row("motor at 0 %", {fault(QStringLiteral("motor_failure"), at, -1.0, 0.0, 1)}, crashed, QStringLiteral("safety.drone_failure"), true);
            row("motor at 30 %", {fault(QStringLiteral("motor_failure"), at, -1.0, 0.3, 1)}, crashed, QStringLiteral("safety.drone_failure"), true);
            row("battery drop 97 %", {fault(QStringLiteral("battery_drop"), at, -1.0, 0.97)}, landed, QStringLiteral("safety.low_battery"), true);
            if (!inFormation)
                continue;
            // The formation flies a line out of the box: every drone that crosses it lands.
            QTest::newRow(qPrintable(prefix + QStringLiteral("geofence breach")))
                << thesis << QJsonArray() << QJsonObject{{QStringLiteral("geofence"),
                       QJsonObject{{QStringLiteral("min"), QJsonArray{-2.0, -2.0, -0.1}}, {QStringLiteral("max"), QJsonArray{1.2, 2.0, 2.0}}}}}
                << QJsonArray{object({{QStringLiteral("kind"), QStringLiteral("trajectory")}, {QStringLiteral("duration"), 6.0},
                       {QStringLiteral("trajectory"), object({{QStringLiteral("kind"), QStringLiteral("line")},
                                                              {QStringLiteral("end"), QJsonArray{2.5, 0.0, 1.0}}})}})}
                << 0 << at << landed << QStringLiteral("safety.geofence") << false;
            QTest::newRow(qPrintable(prefix + QStringLiteral("controller divergence")))
                << thesis << QJsonArray() << QJsonObject() << QJsonArray() << 400 << at << landed
                << QStringLiteral("safety.controller_failure") << false;
        }
    }
}

void TestFaultMatrix::everyFaultEndsSafe()
{
    QFETCH(bool, thesisVehicle);
    QFETCH(QJsonArray, faults);
    QFETCH(QJsonObject, safety);
    QFETCH(QJsonArray, trajectory);
    QFETCH(int, rejections);
    QFETCH(double, at);
    QFETCH(QStringList, targetEnds);
    QFETCH(QString, event);
    QFETCH(bool, othersFinish);

    QJsonObject json = matrixMission(thesisVehicle);
    json.insert(QStringLiteral("faults"), faults);
    QJsonObject missionSafety = json.value(QStringLiteral("safety")).toObject();
    for (auto it = safety.begin(); it != safety.end(); ++it)
        missionSafety.insert(it.key(), it.value());
    json.insert(QStringLiteral("safety"), missionSafety);
    if (!trajectory.isEmpty()) {
        QJsonArray phases = json.value(QStringLiteral("phases")).toArray();
        phases.insert(2, trajectory.first());
        json.insert(QStringLiteral("phases"), phases);
    }
    auto mission = mission::Mission::fromJson(QJsonDocument(json).toJson(), QStringLiteral("fault-matrix"));
    QVERIFY2(mission, qPrintable(mission ? QString() : mission.error().toString()));

    session::SessionOptions options;
    options.databasePath = m_dir.filePath(QStringLiteral("%1.db").arg(QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_')).remove(QLatin1Char('%'))));
    options.recordPackets = false;
    options.injectedRejections = rejections;
    options.rejectAt = at;
    auto created = session::SimulatedSession::create(mission.value(), options);
    QVERIFY2(created, qPrintable(created ? QString() : created.error().toString()));
    session::SimulatedSession &session = *created.value();

    const engine::SafetySettings &fence = mission.value().safety;
    Eigen::AlignedBox3d box = fence.geofence;
    if (event == QLatin1String("safety.geofence")) {
        // The breach is the fault: the supervisor lands whoever crosses the box, and no one ever
        // gets beyond its hard margin.
        box.min().array() -= fence.geofenceHardMargin;
        box.max().array() += fence.geofenceHardMargin;
    }
    double blindFrom = -1.0, blindUntil = -1.0;
    for (const QJsonValue &f : faults) {
        if (f[QStringLiteral("kind")] == QLatin1String("mocap_loss")) {
            blindFrom = f[QStringLiteral("start")].toDouble();
            blindUntil = f[QStringLiteral("end")].toDouble();
        }
    }
    TruthObserver truth(session.world(), box, kTarget, blindFrom, blindUntil);
    session.engine().addObserver(&truth);
    const session::SessionResult result = session.run();

    // Never outside the fence, never climbing while blind.
    QVERIFY2(truth.m_outside.isEmpty(), qPrintable(QStringLiteral("left the geofence: ") + truth.m_outside));
    if (blindFrom >= 0.0) {
        qInfo("blind from z = %.3f m, highest %.3f m", truth.m_heightAtLoss, truth.m_highestBlind);
        QVERIFY2(truth.m_highestBlind <= truth.m_heightAtLoss + kHeightTolerance,
            qPrintable(QStringLiteral("climbed while blind: %1 m -> %2 m").arg(truth.m_heightAtLoss).arg(truth.m_highestBlind)));
    }

    // Every drone ends on the floor with its motors stopped.
    for (std::size_t i = 0; i < session.world().droneCount(); ++i) {
        const sim::SimulatedCrazyflie &cf = session.world().drone(i);
        const double z = cf.state().body.position.z();
        const vehicle::MotorCommands &motors = cf.firmware().motorCommands();
        QVERIFY2(z < 0.05, qPrintable(QStringLiteral("drone %1 ends at z = %2 m").arg(i).arg(z)));
        QVERIFY2(std::all_of(motors.begin(), motors.end(), [](std::uint16_t m) { return m == 0; }),
            qPrintable(QStringLiteral("drone %1 ends with motors %2 %3 %4 %5").arg(i).arg(motors[0]).arg(motors[1]).arg(motors[2]).arg(motors[3])));
    }

    // The fault's drone ends as expected, with the event that says why; the others finish.
    auto reader = log::RunReader::open(options.databasePath);
    QVERIFY(reader);
    const auto events = reader.value().events(result.runId);
    QVERIFY(events);
    QStringList story; // cf2's safety events and states, for the message of a failure
    for (const log::EventRecord &e : events.value()) {
        if (e.drone == kTarget && (e.kind.startsWith(QStringLiteral("safety.")) || e.kind.startsWith(QStringLiteral("state."))))
            story << QStringLiteral("%1 s %2: %3").arg(e.t, 0, 'f', 2).arg(e.kind, e.message);
    }
    const QString targetState = QString::fromLatin1(engine::toString(result.finalStates[kTarget]));
    QVERIFY2(targetEnds.contains(targetState),
        qPrintable(QStringLiteral("cf2 ends %1:\n  %2").arg(targetState, story.join(QStringLiteral("\n  ")))));
    bool named = false;
    for (const log::EventRecord &e : events.value()) {
        if (e.kind == event && (!e.drone || *e.drone == kTarget || !othersFinish))
            named = true;
    }
    QVERIFY2(named, qPrintable(event + QStringLiteral(" was not raised")));
    if (othersFinish) {
        QVERIFY2(result.completed, qPrintable(QStringLiteral("the script did not play to its end: ") + result.failure));
        for (std::size_t i = 0; i < result.finalStates.size(); ++i) {
            if (static_cast<int>(i) != kTarget)
                QCOMPARE(result.finalStates[i], FlightState::Landed);
        }
    }

    // The run's stored status and the session's outcome (the CLI's exit code) say the same.
    const auto run = reader.value().run(result.runId);
    QVERIFY(run);
    const bool everyoneLanded = std::all_of(result.finalStates.begin(), result.finalStates.end(), [](FlightState s) { return s == FlightState::Landed; });
    QCOMPARE(result.finished, result.completed && everyoneLanded);
    QCOMPARE(run.value().status, result.finished ? log::RunStatus::Finished : log::RunStatus::Aborted);
    QCOMPARE(result.exitCode(), result.finished ? 0 : 1);
    if (!result.finished)
        QCOMPARE(events.value().back().kind, QStringLiteral("run.aborted"));
}

void TestFaultMatrix::shippedFaultMissionFliesItsScript()
{
    // resources/missions/thesis-two-dongles-faults.json: cf3 loses its mocap for 0.5 s in the
    // circle, a dongle blacks out for 0.3 s, cf2's battery drops.
    auto mission = mission::Mission::fromJsonFile(qEnvironmentVariable("SWARM_RESOURCE_DIR") + QStringLiteral("/missions/thesis-two-dongles-faults.json"));
    QVERIFY2(mission, qPrintable(mission ? QString() : mission.error().toString()));
    session::SessionOptions options;
    options.databasePath = m_dir.filePath(QStringLiteral("shipped.db"));
    options.recordPackets = false;
    auto created = session::SimulatedSession::create(mission.value(), options);
    QVERIFY(created);
    session::SimulatedSession &session = *created.value();
    const mission::FaultEntry &loss = mission.value().faults.front();
    QCOMPARE(loss.kind, mission::FaultEntry::Kind::MocapLoss);
    TruthObserver truth(session.world(), mission.value().safety.geofence, loss.target, loss.start, loss.end + 0.3);
    session.engine().addObserver(&truth);
    const session::SessionResult result = session.run();

    qInfo("cf3 blind from z = %.3f m, highest %.3f m", truth.m_heightAtLoss, truth.m_highestBlind);
    QVERIFY(truth.m_highestBlind <= truth.m_heightAtLoss + kHeightTolerance);
    QVERIFY2(truth.m_outside.isEmpty(), qPrintable(truth.m_outside));
    QVERIFY2(result.completed, qPrintable(result.failure));
    // Every phase was played with all four drones back in the formation after cf3's recovery.
    auto reader = log::RunReader::open(options.databasePath);
    QVERIFY(reader);
    const auto events = reader.value().events(result.runId);
    QVERIFY(events);
    QSet<QString> phases;
    bool rejoined = false;
    for (const log::EventRecord &e : events.value()) {
        if (e.kind == QLatin1String("mission.phase"))
            phases.insert(e.message.section(QLatin1Char(' '), 0, 0));
        if (e.kind == QLatin1String("formation.reassigned") && e.message.contains(QStringLiteral("4 drones")))
            rejoined = true;
    }
    for (const char *p : {"take_off", "go_to_formation", "trajectory", "change_formation", "hold", "land", "done"})
        QVERIFY2(phases.contains(QLatin1String(p)), p);
    QVERIFY(rejoined);
    for (FlightState s : result.finalStates)
        QCOMPARE(s, FlightState::Landed);
    QVERIFY(result.finished);
}

QTEST_GUILESS_MAIN(TestFaultMatrix)
#include "tst_faultmatrix.moc"

// The collision cases of docs/controller.md, "Collision safety": the head-on swap, the square ->
// diamond crossing and the four drones through the centre (resources/missions, slots as listed so
// the paths meet), flown by every formation controller through the real engine on the simulated
// world, judged on the simulator's true positions at every tick: the closest two airborne drones
// ever come, every drone at its listed slot within 15 s of the reconfiguration's start, and all
// landed. Then the same swap with parts of the filter taken away, to show what each part is for.

#include "log/FormationMetrics.h"
#include "mission/Mission.h"
#include "mission/MissionNames.h"
#include "session/SimulatedSession.h"

#include <QDir>
#include <QTest>

#include <algorithm>
#include <limits>
#include <optional>

using namespace swarm;

Q_DECLARE_METATYPE(swarm::mission::ControllerKind)

namespace {

/// Seconds from the reconfiguration's start within which every drone must be at its slot (issue 14).
constexpr double kFormationWithin = 15.0;

/// A case: the mission file, and the command that starts its reconfiguration.
struct CollisionCase
{
    const char *name;
    const char *mission;
    const char *startEvent; ///< "command.go_to_formation" or "command.change_formation"
};

constexpr CollisionCase kCases[] = {
    {"head-on swap", "head-on-swap.json", "command.go_to_formation"},
    {"square -> diamond crossing", "square-diamond-crossing.json", "command.change_formation"},
    {"all through the centre", "through-the-centre.json", "command.go_to_formation"},
};

/// The controllers every case is flown by: one line per controller kind.
constexpr mission::ControllerKind kControllers[] = {
    mission::ControllerKind::CentralizedMpc,   mission::ControllerKind::HoverPid,
    mission::ControllerKind::DecentralizedMpc, mission::ControllerKind::PotentialField,
    mission::ControllerKind::Consensus,
};

/// After every tick, on the ticking thread: the closest true approach of two airborne drones,
/// and the first time since `startEvent` at which every drone's true position is within the
/// formation threshold (docs/metrics.md) of its listed slot.
class TrueSeparation final : public engine::EngineObserver
{
public:
    TrueSeparation(const sim::SimulatedWorld &world, QString startEvent, std::vector<Eigen::Vector3d> listed)
        : worstSlotErrorAtEnd(listed.size(), 0.0), m_world(world), m_startEvent(std::move(startEvent)),
          m_slots(std::move(listed))
    {}

    void tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample> drones) override
    {
        m_airborne.clear();
        bool allAtSlots = m_start >= 0.0;
        for (std::size_t i = 0; i < drones.size(); ++i) {
            const Eigen::Vector3d truth = m_world.drone(i).state().body.position;
            if (engine::isAirborne(drones[i].state))
                m_airborne.push_back(truth);
            const double error = (truth - m_slots[i]).norm();
            allAtSlots = allAtSlots && error <= log::MetricsSettings{}.formationThreshold;
            if (m_start >= 0.0 && timing.t - m_start <= kFormationWithin)
                worstSlotErrorAtEnd[i] = error;
        }
        for (std::size_t i = 0; i < m_airborne.size(); ++i) {
            for (std::size_t j = i + 1; j < m_airborne.size(); ++j) {
                const double d = (m_airborne[i] - m_airborne[j]).norm();
                if (d < minDistance) {
                    minDistance = d;
                    minDistanceAt = timing.t;
                }
            }
        }
        if (allAtSlots && !atSlotsAfter)
            atSlotsAfter = timing.t - m_start;
    }
    void eventRaised(const engine::EngineEvent &event) override
    {
        if (event.kind == m_startEvent && m_start < 0.0)
            m_start = event.t;
    }
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}

    double minDistance = std::numeric_limits<double>::infinity(); ///< m
    double minDistanceAt = 0.0;                                   ///< s, run time
    std::optional<double> atSlotsAfter;                           ///< s from the reconfiguration's start
    std::vector<double> worstSlotErrorAtEnd;                      ///< m, per drone, at start + 15 s

private:
    const sim::SimulatedWorld &m_world;
    QString m_startEvent;
    std::vector<Eigen::Vector3d> m_slots;
    std::vector<Eigen::Vector3d> m_airborne;
    double m_start = -1.0;
};

struct Flight
{
    QString failure; ///< empty when the session was created and ran
    bool allLanded = false;
    double minDistance = 0.0;
    double minDistanceAt = 0.0;
    std::optional<double> atSlotsAfter;
    double worstSlotError = 0.0; ///< m, the farthest drone from its slot 15 s after the start
    double collisionRadius = 0.0;
};

Result<mission::Mission> loadCase(const CollisionCase &c)
{
    const QString path =
        QDir(QStringLiteral(SWARM_TEST_RESOURCE_DIR)).filePath(QStringLiteral("missions/") + QLatin1String(c.mission));
    return mission::Mission::fromJsonFile(path);
}

/// The listed slots of the reconfiguration (as_listed: drone i flies slot i), world frame.
std::vector<Eigen::Vector3d> listedSlots(const mission::Mission &m, const CollisionCase &c)
{
    const bool change = QLatin1String(c.startEvent) == QLatin1String("command.change_formation");
    const formation::FormationSpec *spec = &m.formation;
    if (change) {
        for (const mission::Phase &p : m.phases) {
            if (p.kind == mission::Phase::Kind::ChangeFormation)
                spec = &p.formation;
        }
    }
    return spec->shape.slotPositions(static_cast<int>(m.drones.size())).value();
}

Flight fly(const CollisionCase &c, const mission::Mission &m)
{
    Flight f;
    f.collisionRadius = m.controller.problem.collisionRadius;
    session::SessionOptions options;     // nothing recorded: the true state is read live
    std::optional<TrueSeparation> truth; // outlives the session, whose engine calls it
    auto session = session::SimulatedSession::create(m, options);
    if (!session) {
        f.failure = session.error().toString();
        return f;
    }
    truth.emplace(session.value()->world(), QLatin1String(c.startEvent), listedSlots(m, c));
    session.value()->engine().addObserver(&*truth);
    const session::SessionResult result = session.value()->run();
    f.allLanded = result.allLanded;
    for (std::size_t i = 0; i < session.value()->world().droneCount(); ++i)
        f.allLanded = f.allLanded && session.value()->world().drone(i).state().body.position.z() < 0.02;
    f.minDistance = truth->minDistance;
    f.minDistanceAt = truth->minDistanceAt;
    f.atSlotsAfter = truth->atSlotsAfter;
    f.worstSlotError = *std::max_element(truth->worstSlotErrorAtEnd.begin(), truth->worstSlotErrorAtEnd.end());
    return f;
}

QString describe(const Flight &f)
{
    return QStringLiteral("min true distance %1 m at t = %2 s (0.9 R_r = %3 m); at the listed slots %4; "
                          "farthest drone from its slot at 15 s: %5 m; %6")
        .arg(f.minDistance, 0, 'f', 3)
        .arg(f.minDistanceAt, 0, 'f', 2)
        .arg(0.9 * f.collisionRadius, 0, 'f', 3)
        .arg(f.atSlotsAfter ? QStringLiteral("after %1 s").arg(*f.atSlotsAfter, 0, 'f', 2) : QStringLiteral("never"))
        .arg(f.worstSlotError, 0, 'f', 3)
        .arg(f.allLanded ? QStringLiteral("all landed") : QStringLiteral("NOT all landed"));
}

} // namespace

class TestCollisionCases : public QObject
{
    Q_OBJECT

private slots:
    void everyControllerKeepsApartAndArrives_data();
    void everyControllerKeepsApartAndArrives();
    void theSwapNeedsEachPartOfTheFilter_data();
    void theSwapNeedsEachPartOfTheFilter();
};

void TestCollisionCases::everyControllerKeepsApartAndArrives_data()
{
    QTest::addColumn<int>("caseIndex");
    QTest::addColumn<mission::ControllerKind>("controller");
    for (const mission::ControllerKind kind : kControllers) {
        for (int c = 0; c < static_cast<int>(std::size(kCases)); ++c)
            QTest::addRow("%s, %s", kCases[c].name, qPrintable(mission::controllerKindName(kind))) << c << kind;
    }
}

void TestCollisionCases::everyControllerKeepsApartAndArrives()
{
    QFETCH(int, caseIndex);
    QFETCH(mission::ControllerKind, controller);
    const CollisionCase &c = kCases[caseIndex];
    auto loaded = loadCase(c);
    QVERIFY2(loaded, qPrintable(loaded ? QString() : loaded.error().toString()));
    mission::Mission m = loaded.value();
    m.controller.kind = controller;
    QVERIFY2(m.controller.safetyFilter.enabled, "the shipped case flies with the safety filter on");

    const Flight f = fly(c, m);
    QVERIFY2(f.failure.isEmpty(), qPrintable(f.failure));
    qInfo("%s", qPrintable(describe(f)));
    QVERIFY2(f.minDistance >= 0.9 * f.collisionRadius, qPrintable(QStringLiteral("too close: ") + describe(f)));
    QVERIFY2(f.atSlotsAfter && *f.atSlotsAfter <= kFormationWithin,
             qPrintable(QStringLiteral("not at the listed slots within 15 s: ") + describe(f)));
    QVERIFY2(f.allLanded, qPrintable(describe(f)));
}

void TestCollisionCases::theSwapNeedsEachPartOfTheFilter_data()
{
    // The centralized MPC in the head-on swap. Without the filter its soft collision penalty lets
    // the two drones squeeze past each other far inside R_r (measured: 7 mm). With the barrier but
    // no right-hand rule they stop nose to nose until noise tips the pair over one another: the
    // escape is vertical, where thrust (not tilt) limits the barrier, and late (measured: 0.18 m
    // true distance, at the slots after 7.0 s instead of 3.1 s). Each row must go wrong, so the
    // shipped case cannot pass for a reason other than the filter.
    QTest::addColumn<bool>("enabled");
    QTest::addColumn<double>("sideStepGain");
    QTest::newRow("filter off") << false << 1.0;
    QTest::newRow("no right-hand rule") << true << 0.0;
}

void TestCollisionCases::theSwapNeedsEachPartOfTheFilter()
{
    QFETCH(bool, enabled);
    QFETCH(double, sideStepGain);
    const CollisionCase &c = kCases[0];
    auto loaded = loadCase(c);
    QVERIFY2(loaded, qPrintable(loaded ? QString() : loaded.error().toString()));
    mission::Mission m = loaded.value();
    m.controller.kind = mission::ControllerKind::CentralizedMpc;
    m.controller.safetyFilter.enabled = enabled;
    m.controller.safetyFilter.sideStepGain = sideStepGain;
    // The supervisor's minimum-distance rule would stop the pair before it passes: off, so the
    // true closest approach is seen.
    m.safety.minDistanceEnabled = false;

    const Flight f = fly(c, m);
    QVERIFY2(f.failure.isEmpty(), qPrintable(f.failure));
    qInfo("%s", qPrintable(describe(f)));
    const bool tooClose = f.minDistance < 0.9 * f.collisionRadius;
    const bool late = !f.atSlotsAfter || *f.atSlotsAfter > kFormationWithin;
    QVERIFY2(tooClose || late, qPrintable(QStringLiteral("the swap went well without this part: ") + describe(f)));
}

QTEST_GUILESS_MAIN(TestCollisionCases)
#include "tst_collisioncases.moc"

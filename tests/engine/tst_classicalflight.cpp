// The classical controllers of thesis §4.3 (potential field, Laplacian consensus in both forms)
// and the per-drone hover PID (no thesis section: the MPC's fallback, also a controller kind) flown through the
// engine's tick on the simulated world (firmware model, mocap noise and latency, radio latency and loss): connect, take
// off, line -> diamond, for the consensus a move along a line (the reference input moves the formation), land. Judged
// on the simulator's true states against the formation's slots; the figures are those of docs/controller.md.

#include "EngineRig.h"

#include "formation/InteractionGraph.h"
#include "formation/Shape.h"
#include "formation/Taxonomy.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace swarm;
using namespace swarm::testing;

Q_DECLARE_METATYPE(swarm::control::ControllerKind)
Q_DECLARE_METATYPE(swarm::control::ConsensusForm)
Q_DECLARE_METATYPE(swarm::formation::Taxonomy)

namespace {

constexpr double kThreshold = 0.05; ///< m, the formation threshold (docs/metrics.md)
const Eigen::Vector3d kCentre(0.75, 0.0, 1.0);

/// Four drones on the floor along x, 0.5 m apart.
std::vector<sim::DroneSetup> lineOfFour()
{
    std::vector<sim::DroneSetup> setups = sim::droneGrid({4, 4, 0.5, 4});
    for (std::size_t i = 0; i < setups.size(); ++i)
        setups[i].initialPosition = Eigen::Vector3d(0.5 * static_cast<double>(i), 0.0, 0.0);
    return setups;
}

struct SlotErrors
{
    double worst = 0.0; ///< m, of the drones' distances to their nearest slot
    double mean = 0.0;
};

/// The 1 m diamond around `point`.
formation::Shape diamondAt(const Eigen::Vector3d &point)
{
    formation::Shape shape = formation::Shape::builtIn(formation::ShapeKind::Diamond, 1.0);
    shape.centre = point.head<2>();
    shape.altitude = point.z();
    return shape;
}

/// The true positions against the slots of the diamond around `point`.
SlotErrors slotErrors(const Rig &rig, const Eigen::Vector3d &point)
{
    const std::vector<Eigen::Vector3d> vertices = diamondAt(point).slotPositions(4).value();
    SlotErrors e;
    for (std::size_t i = 0; i < rig.setups.size(); ++i) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector3d &slot : vertices)
            nearest = std::min(nearest, (rig.world.drone(i).state().body.position - slot).norm());
        e.worst = std::max(e.worst, nearest);
        e.mean += nearest / static_cast<double>(rig.setups.size());
    }
    return e;
}

double closestPair(const Rig &rig)
{
    double closest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < rig.setups.size(); ++i)
        for (std::size_t j = i + 1; j < rig.setups.size(); ++j)
            closest = std::min(
                closest, (rig.world.drone(i).state().body.position - rig.world.drone(j).state().body.position).norm());
    return closest;
}

} // namespace

class TestClassicalFlight : public QObject
{
    Q_OBJECT

private slots:
    void linesUpInTheDiamondAndLands_data()
    {
        QTest::addColumn<control::ControllerKind>("kind");
        QTest::addColumn<control::ConsensusForm>("form");
        QTest::addColumn<bool>("move");
        QTest::addColumn<formation::Taxonomy>("taxonomy");
        const auto potential = control::ControllerKind::PotentialField;
        const auto consensus = control::ControllerKind::Consensus;
        const auto pid = control::ControllerKind::HoverPid;
        const auto continuous = control::ConsensusForm::Continuous;
        const auto discrete = control::ConsensusForm::Discrete;
        const auto structure = formation::Taxonomy::VirtualStructure;
        QTest::newRow("hover PID") << pid << continuous << false << structure;
        QTest::newRow("potential field") << potential << continuous << false << structure;
        QTest::newRow("consensus continuous, moved") << consensus << continuous << true << structure;
        QTest::newRow("consensus discrete, moved") << consensus << discrete << true << structure;
        // Led by cf1 (drone 0, the left end of the line, the diamond's rear vertex): the leader
        // flies its own slot, not the mission point, so the diamond is where its slots were
        // assigned (it used to land 0.5 m ahead, the leader crossing the line to get there).
        QTest::newRow("centralized MPC, leader-referenced")
            << control::ControllerKind::CentralizedMpc << continuous << false << formation::Taxonomy::LeaderReferenced;
        QTest::newRow("hover PID, leader-referenced")
            << pid << continuous << false << formation::Taxonomy::LeaderReferenced;
        QTest::newRow("centralized MPC, formation leader, chain")
            << control::ControllerKind::CentralizedMpc << continuous << false << formation::Taxonomy::FormationLeader;
        QTest::newRow("consensus continuous, formation leader, chain")
            << consensus << continuous << false << formation::Taxonomy::FormationLeader;
        QTest::newRow("consensus discrete, formation leader, chain")
            << consensus << discrete << false << formation::Taxonomy::FormationLeader;
    }

    void linesUpInTheDiamondAndLands()
    {
        QFETCH(control::ControllerKind, kind);
        QFETCH(control::ConsensusForm, form);
        QFETCH(bool, move);
        QFETCH(formation::Taxonomy, taxonomy);
        Rig rig(lineOfFour(), [&](engine::EngineSettings &s) {
            s.formation.shape = diamondAt(kCentre);
            s.formation.taxonomy = taxonomy;
            s.formation.leader = 0;
            if (taxonomy == formation::Taxonomy::FormationLeader)
                s.formation.graph = formation::InteractionGraph::chain(4); // drone i follows drone i - 1
            s.controller = engine::FormationLoop::Settings{};
            s.controller.kind = kind;
            s.controller.consensus.form = form;
        });
        const double collisionRadius = rig.engine->settings().controller.problem.collisionRadius;

        rig.engine->commands().push(engine::ConnectCommand{});
        QVERIFY(rig.reach(FlightState::Ready, 3.0));
        rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
        QVERIFY(rig.reach(FlightState::Hovering, 8.0));

        rig.engine->commands().push(engine::GoToFormationCommand{});
        const double commanded = rig.runner->time();
        double closest = closestPair(rig);
        const bool reached = rig.runUntil(
            [&] {
                closest = std::min(closest, closestPair(rig));
                return slotErrors(rig, kCentre).worst < kThreshold;
            },
            10.0);
        const double timeToFormation = rig.runner->time() - commanded;
        QVERIFY2(
            reached,
            qPrintable(QStringLiteral("worst true slot error %1 m after 10 s").arg(slotErrors(rig, kCentre).worst)));
        // The 5 s after (docs/metrics.md's deviation window): the mean true slot error, and the
        // worst at its end, once the approach's transients have settled.
        double sum = 0.0;
        int ticks = 0;
        rig.runUntil(
            [&] {
                closest = std::min(closest, closestPair(rig));
                sum += slotErrors(rig, kCentre).mean;
                ++ticks;
                return false;
            },
            5.0);
        const double meanError = sum / ticks;
        const double settled = slotErrors(rig, kCentre).worst;
        qInfo("%s: time to formation %.2f s, then 5 s: mean true slot error %.1f mm, worst at the end %.1f mm, "
              "min distance %.3f m",
              QTest::currentDataTag(), timeToFormation, 1000.0 * meanError, 1000.0 * settled, closest);
        QVERIFY(rig.all(FlightState::InFormation));
        QVERIFY2(timeToFormation <= 6.0, qPrintable(QString::number(timeToFormation)));
        QVERIFY2(meanError < 0.02, qPrintable(QString::number(meanError)));
        QVERIFY2(settled < kThreshold, qPrintable(QString::number(settled)));
        QVERIFY2(closest >= 0.9 * collisionRadius, qPrintable(QString::number(closest)));

        if (move) {
            // The mission point moves 1 m along +x in 4 s: only the reference input sees it.
            engine::MoveFormationCommand line;
            line.kind = engine::MoveFormationCommand::Kind::Trajectory;
            line.trajectory.kind = formation::TrajectoryKind::Line;
            line.trajectory.end = kCentre + Eigen::Vector3d(1.0, 0.0, 0.0);
            line.duration = 4.0;
            rig.engine->commands().push(line);
            rig.runUntil(
                [&] {
                    closest = std::min(closest, closestPair(rig));
                    return false;
                },
                6.0);
            const double arrived = slotErrors(rig, line.trajectory.end).worst;
            qInfo("%s: moved 1 m: worst true slot error %.1f mm 2 s after the move, min distance %.3f m",
                  QTest::currentDataTag(), 1000.0 * arrived, closest);
            QVERIFY2(arrived < kThreshold, qPrintable(QString::number(arrived)));
            QVERIFY2(closest >= 0.9 * collisionRadius, qPrintable(QString::number(closest)));
        }

        rig.engine->commands().push(engine::LandCommand{});
        QVERIFY(rig.reach(FlightState::Landed, 8.0));
        for (std::size_t i = 0; i < rig.setups.size(); ++i)
            QVERIFY2(rig.world.drone(i).state().body.position.z() < 0.05,
                     qPrintable(QString::number(rig.world.drone(i).state().body.position.z())));
    }
};

QTEST_GUILESS_MAIN(TestClassicalFlight)
#include "tst_classicalflight.moc"

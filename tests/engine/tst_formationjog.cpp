// The move pad's jog on the simulated swarm (docs/engine.md, "Jog"): quick presses add up one
// step each without queueing, the reference stops on the last step, a held key moves on and
// stops at release, and the drones follow.

#include "EngineRig.h"

#include <QTest>

using namespace swarm;
using engine::FlightState;
using engine::MoveFormationCommand;
using swarm::testing::Rig;

class TestFormationJog : public QObject
{
    Q_OBJECT

private slots:
    void pressesAddUpAndStopOnTheLastStep();
    void heldKeyMovesOnAndStopsAtRelease();
};

namespace {

constexpr double kStep = 0.1;

/// The mean of the drones' formation references: the reference point plus the slots' mean
/// offset, so it moves exactly as the reference point does.
Eigen::Vector3d meanReference(const Rig &rig)
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < rig.engine->droneCount(); ++i)
        sum += rig.engine->sample(i).referencePosition;
    return sum / static_cast<double>(rig.engine->droneCount());
}

Eigen::Vector3d meanTruePosition(const Rig &rig)
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < rig.setups.size(); ++i)
        sum += rig.world.drone(i).state().body.position;
    return sum / static_cast<double>(rig.setups.size());
}

/// The swarm in formation and settled there.
bool flyFormation(Rig &rig)
{
    rig.engine->commands().push(engine::ConnectCommand{});
    if (!rig.reach(FlightState::Ready, 2.0))
        return false;
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    if (!rig.reach(FlightState::Hovering, 6.0))
        return false;
    rig.engine->commands().push(engine::GoToFormationCommand{});
    if (!rig.reach(FlightState::InFormation, 0.1))
        return false;
    rig.runUntil([] { return false; }, 3.0);
    return true;
}

MoveFormationCommand jog(MoveFormationCommand::Kind kind, const Eigen::Vector3d &step = Eigen::Vector3d::Zero())
{
    MoveFormationCommand move;
    move.kind = kind;
    move.step = step;
    return move;
}

/// The reference's x at every tick.
struct Track
{
    std::vector<double> time, x;
    void record(const Rig &rig)
    {
        time.push_back(rig.runner->time());
        x.push_back(meanReference(rig).x());
    }
    /// The time of the last tick at which the reference still moved.
    double lastMove() const
    {
        for (std::size_t k = x.size() - 1; k > 0; --k) {
            if (x[k] != x[k - 1])
                return time[k];
        }
        return time.front();
    }
};

} // namespace

void TestFormationJog::pressesAddUpAndStopOnTheLastStep()
{
    Rig rig;
    QVERIFY(flyFormation(rig));
    const Eigen::Vector3d startReference = meanReference(rig), startTrue = meanTruePosition(rig);

    // Eight presses in 2 s (the operator of the issue pressed eight in 1.9 s).
    Track track;
    for (int press = 0; press < 8; ++press) {
        rig.engine->commands().push(jog(MoveFormationCommand::Kind::Step, Eigen::Vector3d(kStep, 0.0, 0.0)));
        rig.runUntil([&] { track.record(rig); return false; }, 0.25);
    }
    rig.runUntil([&] { track.record(rig); return false; }, 3.0);

    const double target = startReference.x() + 8 * kStep;
    const Eigen::Vector3d end = meanReference(rig);
    QVERIFY2(std::abs(end.x() - target) < 1e-6, qPrintable(QStringLiteral("reference moved %1 m, 8 steps are 0.8 m").arg(end.x() - startReference.x())));
    QVERIFY((end - startReference).tail<2>().norm() < 1e-9); // along x only
    // Never past the last step, and at rest on it: the first tick there is the last that moved.
    const double farthest = *std::max_element(track.x.begin(), track.x.end());
    QVERIFY2(farthest <= target + 1e-9, qPrintable(QStringLiteral("overshoot %1 m").arg(farthest - target)));
    std::size_t reached = 0;
    while (reached < track.x.size() && std::abs(track.x[reached] - target) > 1e-6)
        ++reached;
    QVERIFY(reached < track.x.size());
    const double stoppedAfter = track.lastMove() - track.time[reached];
    QVERIFY2(stoppedAfter <= 0.010 + 1e-9,
        qPrintable(QStringLiteral("the reference moved on %1 s after it reached the last step").arg(stoppedAfter)));
    // Not queued up: it is on the last step well before eight 0.5 s moves would have ended.
    QVERIFY2(track.time[reached] - track.time.front() < 2.5, qPrintable(QString::number(track.time[reached] - track.time.front())));

    // The drones follow: their true centroid is 0.8 m over too.
    const Eigen::Vector3d moved = meanTruePosition(rig) - startTrue;
    QVERIFY2(std::abs(moved.x() - 8 * kStep) < 0.03 && moved.tail<2>().norm() < 0.03,
        qPrintable(QStringLiteral("drones moved (%1, %2, %3) m").arg(moved.x()).arg(moved.y()).arg(moved.z())));
}

void TestFormationJog::heldKeyMovesOnAndStopsAtRelease()
{
    Rig rig;
    QVERIFY(flyFormation(rig));
    const double start = meanReference(rig).x();

    // One press, then the key's auto-repeat (X11's default: after 0.5 s, every 40 ms) for 1.5 s.
    Track track;
    rig.engine->commands().push(jog(MoveFormationCommand::Kind::Step, Eigen::Vector3d(kStep, 0.0, 0.0)));
    rig.runUntil([&] { track.record(rig); return false; }, 0.5);
    for (int repeat = 0; repeat < 38; ++repeat) {
        rig.engine->commands().push(jog(MoveFormationCommand::Kind::Held, Eigen::Vector3d(kStep, 0.0, 0.0)));
        rig.runUntil([&] { track.record(rig); return false; }, 0.04);
    }
    const double atRelease = meanReference(rig).x(), releasedAt = rig.runner->time();
    rig.engine->commands().push(jog(MoveFormationCommand::Kind::Released));
    rig.runUntil([&] { track.record(rig); return false; }, 2.0);

    // Moving on: well beyond the one press's step, near the jog speed.
    QVERIFY2(atRelease - start > 0.5, qPrintable(QStringLiteral("%1 m while held").arg(atRelease - start)));
    // Stops at release: within the braking distance at the jog speed, v^2 / 2a, plus the one tick
    // the release waits in the command queue, and soon.
    constexpr double v = engine::FormationMotion::kJogSpeed, tick = 0.01;
    const double coasted = meanReference(rig).x() - atRelease;
    const double braking = v * v / (2 * engine::FormationMotion::kJogAcceleration) + v * tick;
    QVERIFY2(coasted >= 0.0 && coasted <= braking + 1e-3, qPrintable(QStringLiteral("%1 m after the release").arg(coasted)));
    QVERIFY2(track.lastMove() - releasedAt < 0.3, qPrintable(QStringLiteral("still moving %1 s after the release").arg(track.lastMove() - releasedAt)));
}

QTEST_GUILESS_MAIN(TestFormationJog)
#include "tst_formationjog.moc"

// The swarm table's "converging" -> "in formation" (ui::FormationConvergence) judged on the
// simulated world's truth, on virtual time: each drone's true distance from the reference the
// engine flies it to, against the tick its state changes. The table shows what this decides
// (tst_swarmhealth drives the window).

#include "../engine/EngineRig.h"

#include "main/FormationConvergence.h"

#include <QTest>

using namespace swarm;
using namespace swarm::testing;

namespace {

/// At every tick: FormationConvergence fed the engine's samples as the table is, and each
/// drone's true distance (simulated position) from its reference of that tick.
class ConvergenceWatch : public engine::EngineObserver
{
public:
    explicit ConvergenceWatch(const sim::SimulatedWorld &world) : m_world(world) {}

    void tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample> drones) override
    {
        convergence.update(drones);
        Tick tick{timing.t, {}, {}, {}};
        for (std::size_t i = 0; i < drones.size(); ++i) {
            tick.flying.push_back(drones[i].state == FlightState::InFormation);
            tick.arrived.push_back(convergence.arrived(i));
            tick.trueError.push_back((m_world.drone(i).state().body.position - drones[i].referencePosition).norm());
        }
        ticks.push_back(std::move(tick));
    }
    void eventRaised(const engine::EngineEvent &) override {}
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}

    struct Tick
    {
        double t;
        std::vector<bool> flying, arrived;
        std::vector<double> trueError;
    };
    std::vector<Tick> ticks;
    ui::FormationConvergence convergence;

private:
    const sim::SimulatedWorld &m_world;
};

/// How far the estimate-based decision may sit from the truth: the mocap's noise and latency
/// (docs/simulation.md) make the estimate differ from the true position by a few millimetres.
constexpr double kTruthTolerance = 0.005; // m

} // namespace

class TestFormationConvergence : public QObject
{
    Q_OBJECT

private slots:
    void inFormationWhenTheTrueErrorCrossesTheThreshold();
    void pushedOutItConvergesAgain();

private:
    void upInFormation(Rig &rig, ConvergenceWatch &watch, std::size_t &commandTick);
};

void TestFormationConvergence::upInFormation(Rig &rig, ConvergenceWatch &watch, std::size_t &commandTick)
{
    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 5.0));
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    QVERIFY(rig.reach(FlightState::Hovering, 10.0));
    commandTick = watch.ticks.size();
    rig.engine->commands().push(engine::GoToFormationCommand{});
    QVERIFY(rig.reach(FlightState::InFormation, 1.0));
    QVERIFY(rig.runUntil([&] {
        for (std::size_t i = 0; i < rig.setups.size(); ++i) {
            if (!watch.convergence.arrived(i))
                return false;
        }
        return true;
    }, 15.0));
}

void TestFormationConvergence::inFormationWhenTheTrueErrorCrossesTheThreshold()
{
    Rig rig;
    ConvergenceWatch watch(rig.world);
    rig.engine->addObserver(&watch);
    std::size_t commandTick = 0;
    upInFormation(rig, watch, commandTick);
    if (QTest::currentTestFailed())
        return;

    const double threshold = ui::FormationConvergence::threshold();
    for (std::size_t drone = 0; drone < rig.setups.size(); ++drone) {
        std::size_t first = 0, arrival = 0, trueArrival = 0;
        for (std::size_t k = commandTick; k < watch.ticks.size(); ++k) {
            const ConvergenceWatch::Tick &tick = watch.ticks[k];
            if (!tick.flying[drone])
                continue;
            if (first == 0)
                first = k;
            if (trueArrival == 0 && tick.trueError[drone] < threshold)
                trueArrival = k;
            if (tick.arrived[drone]) {
                arrival = k;
                break;
            }
        }
        QVERIFY(first > 0 && arrival > 0);
        QVERIFY2(trueArrival > 0, "\"in formation\" before the true distance was within the threshold");
        const ConvergenceWatch::Tick &at = watch.ticks[arrival], &before = watch.ticks[arrival - 1];
        qInfo("cf%zu: %.1f cm from its slot when the command took effect; converging %.2f s; true error %.1f cm the tick before "
              "\"in formation\", %.1f cm at it; the truth crossed %.2f s before",
            drone + 1, watch.ticks[first].trueError[drone] * 100.0, at.t - watch.ticks[first].t, before.trueError[drone] * 100.0,
            at.trueError[drone] * 100.0, at.t - watch.ticks[trueArrival].t);
        // Not "in formation" when the command is sent: the drone starts away from its slot.
        QVERIFY2(watch.ticks[first].trueError[drone] > threshold, qPrintable(QString::number(watch.ticks[first].trueError[drone])));
        QVERIFY(!watch.ticks[first].arrived[drone]);
        // It turns when the true distance crosses the threshold.
        QVERIFY2(at.trueError[drone] < threshold + kTruthTolerance, qPrintable(QString::number(at.trueError[drone])));
        QVERIFY2(before.trueError[drone] > threshold - kTruthTolerance, qPrintable(QString::number(before.trueError[drone])));
    }
}

void TestFormationConvergence::pushedOutItConvergesAgain()
{
    Rig rig;
    ConvergenceWatch watch(rig.world);
    rig.engine->addObserver(&watch);
    std::size_t commandTick = 0;
    upInFormation(rig, watch, commandTick);
    if (QTest::currentTestFailed())
        return;
    rig.runUntil([] { return false; }, 2.0);

    // A gust: cf2 is pushed 15 cm sideways. It is converging again until it is back.
    const std::size_t pushedAt = watch.ticks.size();
    rig.world.drone(1).displace(Eigen::Vector3d(0.0, 0.15, 0.0));
    QVERIFY(rig.runUntil([&] { return !watch.convergence.arrived(1); }, 0.2));
    const std::size_t left = watch.ticks.size() - 1;
    QVERIFY(rig.runUntil([&] { return watch.convergence.arrived(1); }, 10.0));
    const ConvergenceWatch::Tick &back = watch.ticks.back();
    const double threshold = ui::FormationConvergence::threshold();
    qInfo("pushed 15 cm: converging %.2f s after the push, in formation again after %.2f s at a true error of %.1f cm",
        watch.ticks[left].t - watch.ticks[pushedAt].t, back.t - watch.ticks[pushedAt].t, back.trueError[1] * 100.0);
    QVERIFY2(watch.ticks[left].trueError[1] > threshold + ui::FormationConvergence::kHysteresis - kTruthTolerance,
        qPrintable(QString::number(watch.ticks[left].trueError[1])));
    QVERIFY2(back.trueError[1] < threshold + kTruthTolerance, qPrintable(QString::number(back.trueError[1])));
    // The others stayed in formation throughout.
    for (std::size_t k = pushedAt; k < watch.ticks.size(); ++k) {
        QVERIFY(watch.ticks[k].arrived[0]);
        QVERIFY(watch.ticks[k].arrived[3]);
    }
}

QTEST_GUILESS_MAIN(TestFormationConvergence)
#include "tst_formationconvergence.moc"

// The decentralized MPC (docs/controller.md, "Decentralized MPC") flown through the engine's tick
// on the simulator (real firmware model, mocap noise and latency, radio latency and loss, seed 1),
// judged on the simulator's true states and the bytes sent: with unlimited sensing and no share
// delay it flies line -> diamond as the centralized MPC does; pools of 1 and 2 threads send the
// same bytes; heavy share loss and delay still fly, keep the drones apart and land.

#include "EngineRig.h"

#include "formation/Shape.h"

#include <QtTest>

#include <cstring>
#include <functional>
#include <limits>

using namespace swarm;

namespace {

/// What one flight did, from the formation command on: the true positions after every tick and
/// the packets sent to the drones.
struct Flown
{
    std::vector<std::vector<Eigen::Vector3d>> truth; ///< per tick, per drone [m]
    std::vector<testing::UplinkTap::Sent> sent;
    double timeToFormation = std::numeric_limits<double>::infinity(); ///< s, all true positions within 5 cm
    double minDistance = std::numeric_limits<double>::infinity();     ///< m, between true positions
    int rejectedTicks = 0;                                            ///< ticks with solverStatus "rejected"
    bool landed = false;
    QString failure;
};

class RejectionCount : public engine::EngineObserver
{
public:
    void tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample>) override
    {
        rejected += counting && std::strcmp(timing.solverStatus, "rejected") == 0 ? 1 : 0;
    }
    void eventRaised(const engine::EngineEvent &) override {}
    void telemetryReceived(double, int, const engine::DroneTelemetry &) override {}
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}
    bool counting = false;
    int rejected = 0;
};

/// Four drones on a line 0.5 m apart into the 1 m diamond around (0.75, 0, 1) (the flight of
/// tst_formationflight lineIntoDiamond), `seconds` in formation, then land if asked.
Flown flyLineIntoDiamond(const std::function<void(engine::FormationLoop::Settings &)> &controller, double seconds,
                         bool land, double diamondSize = 1.0)
{
    std::vector<sim::DroneSetup> setups = sim::droneGrid({4, 4, 0.5, 4});
    for (std::size_t i = 0; i < setups.size(); ++i)
        setups[i].initialPosition = Eigen::Vector3d(0.5 * static_cast<double>(i), 0.0, 0.0);
    testing::Rig rig(std::move(setups), [&](engine::EngineSettings &s) {
        s.formation.shape = formation::Shape::builtIn(formation::ShapeKind::Diamond, diamondSize);
        s.formation.shape.centre = Eigen::Vector2d(0.75, 0.0);
        s.formation.shape.altitude = 1.0;
        s.controller = engine::FormationLoop::Settings{};
        controller(s.controller);
    });
    RejectionCount rejections;
    rig.engine->addObserver(&rejections);
    Flown flown;
    rig.engine->commands().push(engine::ConnectCommand{});
    if (!rig.reach(engine::FlightState::Ready, 3.0)) {
        flown.failure = QStringLiteral("the drones did not connect");
        return flown;
    }
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    if (!rig.reach(engine::FlightState::Hovering, 8.0)) {
        flown.failure = QStringLiteral("the drones did not take off");
        return flown;
    }
    rig.engine->commands().push(engine::GoToFormationCommand{});
    const double commandTime = rig.runner->time();
    rig.uplink.recording = true;
    rejections.counting = true;
    rig.runUntil(
        [&] {
            std::vector<Eigen::Vector3d> now;
            double worst = 0.0;
            for (std::size_t i = 0; i < rig.setups.size(); ++i) {
                now.push_back(rig.world.drone(i).state().body.position);
                worst = std::max(worst, (now.back() - rig.engine->sample(i).referencePosition).norm());
                for (std::size_t j = 0; j < i; ++j)
                    flown.minDistance = std::min(flown.minDistance, (now[i] - now[j]).norm());
            }
            if (!std::isfinite(flown.timeToFormation) && rig.all(engine::FlightState::InFormation) && worst < 0.05)
                flown.timeToFormation = rig.runner->time() - commandTime;
            flown.truth.push_back(std::move(now));
            return false;
        },
        seconds);
    rejections.counting = false;
    rig.uplink.recording = false;
    flown.rejectedTicks = rejections.rejected;
    flown.sent = rig.uplink.sent;
    if (!rig.all(engine::FlightState::InFormation))
        flown.failure = QStringLiteral("a drone left the formation");
    if (land) {
        rig.engine->commands().push(engine::LandCommand{});
        flown.landed = rig.reach(engine::FlightState::Landed, 10.0);
    }
    return flown;
}

void decentralized(engine::FormationLoop::Settings &s, double sensingRadius, int shareDelay, double shareLoss,
                   int workers)
{
    s.kind = control::ControllerKind::DecentralizedMpc;
    s.decentralized.sensingRadius = sensingRadius;
    s.decentralized.shareDelay = shareDelay;
    s.decentralized.shareLoss = shareLoss;
    s.decentralized.workers = workers;
}

const double kCollisionRadius = control::FormationProblemSettings{}.collisionRadius;

} // namespace

class TestDecentralizedFlight : public QObject
{
    Q_OBJECT

private slots:
    void fullPerceptionFliesAsTheCentralizedMpc()
    {
        // Documented tolerance (docs/controller.md, "Decentralized MPC"): the two flights' true
        // positions stay within 2 cm of each other, tick by tick, over 8 s.
        const Flown central = flyLineIntoDiamond([](engine::FormationLoop::Settings &) {}, 8.0, false);
        const Flown local = flyLineIntoDiamond(
            [](engine::FormationLoop::Settings &s) { decentralized(s, 1e4, 0, 0.0, 1); }, 8.0, false);
        QVERIFY2(central.failure.isEmpty(), qPrintable(central.failure));
        QVERIFY2(local.failure.isEmpty(), qPrintable(local.failure));
        QCOMPARE(local.truth.size(), central.truth.size());
        double worst = 0.0;
        for (std::size_t k = 0; k < local.truth.size(); ++k)
            for (std::size_t i = 0; i < 4; ++i)
                worst = std::max(worst, (local.truth[k][i] - central.truth[k][i]).norm());
        qInfo("line -> diamond: time to formation %.2f s (centralized %.2f s), largest distance between the two "
              "flights' true positions %.1f mm, min distance %.3f m",
              local.timeToFormation, central.timeToFormation, worst * 1e3, local.minDistance);
        QVERIFY(local.timeToFormation <= 6.0);
        QVERIFY(central.timeToFormation <= 6.0);
        QVERIFY2(worst < 0.02, qPrintable(QString::number(worst)));
        QVERIFY(local.minDistance >= 0.9 * kCollisionRadius);
        QCOMPARE(local.rejectedTicks, 0);
    }

    void sameBytesForPoolSizesOneAndTwo()
    {
        // With share loss and delay, so the loss draws and held shares are exercised too, into a
        // diamond tight enough (0.4 m: neighbours 0.28 m apart) that the collision terms act.
        const Flown one = flyLineIntoDiamond(
            [](engine::FormationLoop::Settings &s) { decentralized(s, 1.2, 2, 0.3, 1); }, 5.0, false, 0.4);
        const Flown two = flyLineIntoDiamond(
            [](engine::FormationLoop::Settings &s) { decentralized(s, 1.2, 2, 0.3, 2); }, 5.0, false, 0.4);
        qInfo("0.4 m diamond: min distance %.3f m", one.minDistance);
        QVERIFY(one.minDistance < kCollisionRadius); // the collision terms were active
        QVERIFY2(one.failure.isEmpty(), qPrintable(one.failure));
        QCOMPARE(two.sent.size(), one.sent.size());
        QVERIFY(one.sent.size() > 1000);
        for (std::size_t k = 0; k < one.sent.size(); ++k) {
            QCOMPARE(two.sent[k].drone, one.sent[k].drone);
            QVERIFY2(two.sent[k].packet == one.sent[k].packet, qPrintable(QStringLiteral("packet %1").arg(k)));
        }
        for (std::size_t i = 0; i < 4; ++i)
            QVERIFY(std::memcmp(one.truth.back()[i].data(), two.truth.back()[i].data(), 3 * sizeof(double)) == 0);
    }

    void shareLossAndDelayStillFlyAndLand_data()
    {
        QTest::addColumn<int>("delay");
        QTest::addColumn<double>("loss");
        QTest::newRow("loss 0.5") << 0 << 0.5;
        QTest::newRow("delay 10 ticks, loss 0.5") << 10 << 0.5;
        QTest::newRow("no shares at all (loss 1)") << 0 << 1.0;
    }

    void shareLossAndDelayStillFlyAndLand()
    {
        QFETCH(int, delay);
        QFETCH(double, loss);
        const Flown f = flyLineIntoDiamond(
            [&](engine::FormationLoop::Settings &s) { decentralized(s, 2.0, delay, loss, 0); }, 8.0, true);
        qInfo("delay %d, loss %.1f: time to formation %.2f s, min distance %.3f m, %d rejected ticks", delay, loss,
              f.timeToFormation, f.minDistance, f.rejectedTicks);
        QVERIFY2(f.failure.isEmpty(), qPrintable(f.failure));
        QVERIFY(f.timeToFormation <= 6.0);
        QVERIFY(f.minDistance >= 0.9 * kCollisionRadius);
        QVERIFY(f.landed);
    }
};

QTEST_GUILESS_MAIN(TestDecentralizedFlight)
#include "tst_decentralizedflight.moc"

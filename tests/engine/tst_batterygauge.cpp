// The ground's battery gauge (vehicle::BatteryGauge) judged against the simulated battery: the
// state of charge it reads from pm.vbat as the engine receives it, against the simulated cell's
// true charge, and its flight time left against when pm.vbat really falls to the mission's
// landing threshold (safety.lowBatteryVoltage), all on virtual time.

#include "EngineRig.h"

#include "vehicle/BatteryGauge.h"

#include <QTest>

#include <cmath>

using namespace swarm;
using namespace swarm::testing;

namespace {

/// Every telemetry record of drone 0: pm.vbat and the flight state it arrived in, with the
/// simulated cell's true charge at that moment (the world stands still between ticks).
class BatteryWatch : public engine::EngineObserver
{
public:
    BatteryWatch(const sim::SimulatedWorld &world, const engine::SwarmEngine &engine) : m_world(world), m_engine(engine) {}

    void tickCompleted(const engine::TickTiming &, std::span<const engine::DroneSample>) override {}
    void eventRaised(const engine::EngineEvent &) override {}
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}
    void telemetryReceived(double t, int drone, const engine::DroneTelemetry &telemetry) override
    {
        if (drone == 0 && std::isfinite(telemetry.batteryVoltage) && telemetry.batteryVoltage > 0.0)
            samples.push_back({t, telemetry.batteryVoltage, m_world.drone(0).battery().stateOfCharge(), m_engine.state(0)});
    }

    struct Sample
    {
        double t, voltage, trueCharge;
        engine::FlightState state;
    };
    std::vector<Sample> samples;

private:
    const sim::SimulatedWorld &m_world;
    const engine::SwarmEngine &m_engine;
};

std::vector<sim::DroneSetup> oneDrone(double charge)
{
    std::vector<sim::DroneSetup> setups = sim::droneGrid({1, 1, 0.5, 1});
    setups[0].initialCharge = charge;
    return setups;
}

} // namespace

class TestBatteryGauge : public QObject
{
    Q_OBJECT

private slots:
    void readsTheChargeOnTheGroundAndHovering_data();
    void readsTheChargeOnTheGroundAndHovering();
    void timeLeftEndsWhenTheLandingThresholdIsReached();
};

void TestBatteryGauge::readsTheChargeOnTheGroundAndHovering_data()
{
    QTest::addColumn<double>("charge");
    QTest::newRow("full") << 1.0;
    QTest::newRow("half") << 0.5;
    QTest::newRow("a quarter") << 0.25;
}

void TestBatteryGauge::readsTheChargeOnTheGroundAndHovering()
{
    QFETCH(double, charge);
    Rig rig(oneDrone(charge));
    BatteryWatch watch(rig.world, *rig.engine);
    rig.engine->addObserver(&watch);
    const vehicle::BatteryGauge gauge(rig.setups[0].vehicle);

    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 5.0));
    rig.runUntil([] { return false; }, 1.0);
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    QVERIFY(rig.reach(FlightState::Hovering, 8.0));
    rig.runUntil([] { return false; }, 20.0);

    // The gauge assumes the hover load: the climb's end, where the drone brakes and the thrust
    // dips and returns, is judged only once it has settled (2 s into the hover).
    double hoverSince = -1.0;
    double worstGround = 0.0, worstHover = 0.0;
    int ground = 0, hover = 0;
    for (const BatteryWatch::Sample &s : watch.samples) {
        const bool airborne = engine::isAirborne(s.state);
        const double error = std::abs(gauge.stateOfCharge(s.voltage, airborne) - s.trueCharge);
        if (s.state == FlightState::Ready) {
            worstGround = std::max(worstGround, error);
            ++ground;
        } else if (s.state == FlightState::Hovering) {
            if (hoverSince < 0.0)
                hoverSince = s.t;
            if (s.t - hoverSince < 2.0)
                continue;
            worstHover = std::max(worstHover, error);
            ++hover;
        }
    }
    qInfo("true charge %.2f: worst gauge error %.2f %% on the ground (%d readings), %.2f %% hovering (%d readings)", charge,
        worstGround * 100.0, ground, worstHover * 100.0, hover);
    QVERIFY(ground > 5 && hover > 100);
    QVERIFY2(worstGround < 0.01, qPrintable(QString::number(worstGround)));
    QVERIFY2(worstHover < 0.01, qPrintable(QString::number(worstHover)));
}

void TestBatteryGauge::timeLeftEndsWhenTheLandingThresholdIsReached()
{
    // A quarter charge: about a minute of hovering, a second or two of CPU.
    Rig rig(oneDrone(0.25));
    BatteryWatch watch(rig.world, *rig.engine);
    rig.engine->addObserver(&watch);
    const vehicle::BatteryGauge gauge(rig.setups[0].vehicle);
    const double landVoltage = engine::SafetySettings{}.lowBatteryVoltage;

    rig.engine->commands().push(engine::ConnectCommand{});
    QVERIFY(rig.reach(FlightState::Ready, 5.0));
    rig.engine->commands().push(engine::TakeOffCommand{{}, 1.0});
    QVERIFY(rig.reach(FlightState::Hovering, 8.0));
    rig.runUntil([] { return false; }, 5.0);
    const BatteryWatch::Sample settled = watch.samples.back();
    QCOMPARE(settled.state, FlightState::Hovering);
    const double predicted = settled.t + gauge.hoverTimeLeft(gauge.stateOfCharge(settled.voltage, true), landVoltage);

    // The low-battery rule lands it once pm.vbat stays below the threshold.
    QVERIFY(rig.runUntil([&] { return watch.samples.back().voltage < landVoltage; }, 300.0));
    const double reached = watch.samples.back().t;
    qInfo("predicted at %.1f s, with %.1f s left: the threshold at %.1f s predicted, reached at %.1f s (error %.1f s)", settled.t,
        predicted - settled.t, predicted, reached, predicted - reached);
    QVERIFY2(std::abs(predicted - reached) < 0.05 * (reached - settled.t), qPrintable(QString::number(predicted - reached)));
}

QTEST_GUILESS_MAIN(TestBatteryGauge)
#include "tst_batterygauge.moc"

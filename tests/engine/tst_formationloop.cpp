// engine::FormationLoop on the FormationController seam (docs/controller.md §6): a controller's
// invalid command flies the per-drone PID fallback, its valid ones fly as commanded, a tick with
// any invalid drone counts as rejected, and injected rejections fall back and reset the
// controller. Judged on the RPYT setpoints the loop makes for the radio.

#include "control/FormationController.h"
#include "engine/FormationLoop.h"
#include "formation/ReferenceGeneratorFactory.h"

#include <QTest>

#include <cmath>

using namespace swarm;

namespace {

/// Every drone: hover force and a yaw rate of 0.5 rad/s; the drones in `invalid` get no command.
class ScriptedController final : public control::FormationController
{
public:
    ScriptedController(int drones, double mass) : m_drones(drones), m_mass(mass) {}

    int droneCount() const override { return m_drones; }
    control::ControllerTick step(double, double, std::span<const control::ControlledDrone>,
                                 std::span<control::ControlCommand> out) override
    {
        control::ControllerTick tick;
        for (std::size_t i = 0; i < out.size(); ++i) {
            out[i] = {Eigen::Vector3d(0.0, 0.0, m_mass * 9.81), 0.5, true};
            if (invalid.contains(static_cast<int>(i))) {
                out[i].valid = false;
                ++tick.invalidDrones;
            }
        }
        return tick;
    }
    void reset() override { ++resets; }

    QList<int> invalid;
    int resets = 0;

private:
    int m_drones;
    double m_mass;
};

} // namespace

class TestFormationLoop : public QObject
{
    Q_OBJECT

private slots:
    void invalidCommandsFlyTheFallback()
    {
        const vehicle::VehicleParameters vehicle;
        formation::FormationSpec spec;
        spec.shape = formation::Shape::builtIn(formation::ShapeKind::Line, 0.5);
        auto generator = formation::ReferenceGeneratorFactory::create(spec, 2);
        QVERIFY(generator);
        auto controller = std::make_unique<ScriptedController>(2, vehicle.mass);
        ScriptedController *scripted = controller.get();
        scripted->invalid = {1};
        auto created = engine::FormationLoop::create(2, 0, vehicle, vehicle::kDefaultFirmwareVersion,
                                                     engine::FormationLoop::Settings{}, std::move(generator).value(),
                                                     std::move(controller));
        QVERIFY(created);
        engine::FormationLoop &loop = *created.value();
        loop.setMission(formation::MissionReference::hover(Eigen::Vector3d(0.0, 0.0, 1.0)));

        // Drone 0 on its slot, drone 1 0.3 m beside its own (+x): its PID pulls it back.
        std::vector<engine::DroneEstimate> drones(2);
        loop.step(0.0, 0.01, drones, {});
        for (std::size_t i = 0; i < 2; ++i) {
            drones[i].position = loop.reference(i).position;
            drones[i].valid = true;
        }
        drones[1].position.x() += 0.3;

        for (int tick = 1; tick <= 3; ++tick) {
            const engine::FormationTick &t = loop.step(0.01 * tick, 0.01, drones, {});
            QVERIFY(t.fallback);
            QCOMPARE(loop.consecutiveRejections(), tick + 1);
            const crtp::RpytSetpoint &flown = loop.lastSetpoint(0);
            const crtp::RpytSetpoint &fallback = loop.lastSetpoint(1);
            QVERIFY2(std::abs(flown.yawRate) > 10.0f,
                     qPrintable(QString::number(flown.yawRate))); // 0.5 rad/s ~ 28.6 deg/s
            QVERIFY(std::abs(flown.roll) < 0.01f && std::abs(flown.pitch) < 0.01f);
            QCOMPARE(fallback.yawRate, 0.0f);
            QVERIFY2(std::abs(fallback.pitch) > 1.0f,
                     qPrintable(QString::number(fallback.pitch))); // tilts back towards -x
        }

        // Every command valid: accepted, the count restarts.
        scripted->invalid.clear();
        QVERIFY(!loop.step(0.04, 0.01, drones, {}).fallback);
        QCOMPARE(loop.consecutiveRejections(), 0);
        QVERIFY(std::abs(loop.lastSetpoint(1).yawRate) > 10.0f);

        // An injected rejection: every drone on the fallback, the controller starts again.
        loop.injectRejections(1);
        QVERIFY(loop.step(0.05, 0.01, drones, {}).fallback);
        QCOMPARE(loop.consecutiveRejections(), 1);
        QCOMPARE(scripted->resets, 1);
        QCOMPARE(loop.lastSetpoint(0).yawRate, 0.0f);
        QCOMPARE(loop.lastSetpoint(1).yawRate, 0.0f);
        QVERIFY(!loop.step(0.06, 0.01, drones, {}).fallback);
        QVERIFY(std::abs(loop.lastSetpoint(0).yawRate) > 10.0f);
    }

    void refusesAControllerOfAnotherSize()
    {
        const vehicle::VehicleParameters vehicle;
        formation::FormationSpec spec;
        spec.shape = formation::Shape::builtIn(formation::ShapeKind::Line, 0.5);
        auto generator = formation::ReferenceGeneratorFactory::create(spec, 2);
        QVERIFY(generator);
        auto created = engine::FormationLoop::create(2, 0, vehicle, vehicle::kDefaultFirmwareVersion,
                                                     engine::FormationLoop::Settings{}, std::move(generator).value(),
                                                     std::make_unique<ScriptedController>(3, vehicle.mass));
        QVERIFY(!created);
        QCOMPARE(created.error().where, QStringLiteral("controller"));
    }
};

QTEST_GUILESS_MAIN(TestFormationLoop)
#include "tst_formationloop.moc"

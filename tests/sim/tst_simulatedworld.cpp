#include "SimFixture.h"

#include <QtTest>

#include <cmath>
#include <cstring>

using namespace swarm;
using namespace swarm::testsupport;

namespace {

/// Every state of every drone, every 10 ms, as raw doubles.
std::vector<double> trajectory(std::uint64_t seed, bool withFaults)
{
    sim::SimulationSettings settings;
    settings.seed = seed;
    settings.radio.lossProbability = 0.05;
    settings.mocap.dropoutProbability = 0.02;
    ClosedLoop loop(lineOfDrones(4), settings);
    if (withFaults) {
        const sim::Fault faults[] = {{sim::Fault::Kind::MocapLoss, 1.5, 1.8, 2, 0, 0.0},
            {sim::Fault::Kind::RadioBlackout, 2.0, 2.2, 0, 0, 0.0}, {sim::Fault::Kind::BatteryDrop, 2.5, 0.0, 1, 0, 0.3}};
        for (const sim::Fault &fault : faults) {
            if (!loop.world.schedule(fault).ok())
                qFatal("fault rejected");
        }
    }
    std::vector<double> out;
    loop.runUntil(4.0, [&](double) {
        for (std::size_t i = 0; i < loop.world.droneCount(); ++i) {
            const vehicle::VehicleState &s = loop.world.drone(i).state();
            for (const Eigen::Vector3d *v : {&s.body.position, &s.body.velocity, &s.body.euler, &s.body.bodyRate})
                out.insert(out.end(), v->data(), v->data() + 3);
        }
    });
    return out;
}

} // namespace

class TestSimulatedWorld : public QObject
{
    Q_OBJECT

private slots:
    void sameSeedIsBitIdentical()
    {
        const std::vector<double> a = trajectory(42, true);
        const std::vector<double> b = trajectory(42, true);
        QCOMPARE(a.size(), b.size());
        QVERIFY(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
        const std::vector<double> c = trajectory(43, true);
        QVERIFY(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)) != 0);
    }

    void fourDronesHoverInPlace()
    {
        ClosedLoop loop(lineOfDrones(4));
        loop.runUntil(6.0);
        for (std::size_t i = 0; i < 4; ++i) {
            const Eigen::Vector3d target(0.5 * static_cast<double>(i), 0.0, 1.0);
            const double error = (loop.world.drone(i).state().body.position - target).norm();
            QVERIFY2(error < 0.03, qPrintable(QStringLiteral("drone %1 error %2 m").arg(i).arg(error)));
            QCOMPARE(loop.world.drone(i).packetsRejected(), 0u);
        }
        // 6 s of 100 Hz control on one dongle: the link kept up.
        QVERIFY(loop.world.radio().statistics(0).ackRate() > 0.99);
        QCOMPARE(loop.world.physicsSteps(), 6000u);
    }

    void motorFailureBringsTheDroneDown()
    {
        ClosedLoop loop(lineOfDrones(2));
        QVERIFY(loop.world.schedule({sim::Fault::Kind::MotorFailure, 3.0, 0.0, 1, 2, 0.0}).ok());
        loop.runUntil(6.0);
        QVERIFY(std::abs(loop.world.drone(0).state().body.position.z() - 1.0) < 0.05);
        QCOMPARE(loop.world.drone(1).state().body.position.z(), 0.0); // on the floor, not below
    }

    void timeoutsThroughTheLink()
    {
        ClosedLoop loop(lineOfDrones(1));
        loop.runUntil(3.0);
        QCOMPARE(loop.world.drone(0).firmware().supervisor().state(), vehicle::SupervisorState::Flying);
        loop.controlling = false; // the station goes silent
        loop.runUntil(3.45);
        QCOMPARE(loop.world.drone(0).firmware().supervisor().state(), vehicle::SupervisorState::Flying);
        loop.runUntil(3.6);
        QCOMPARE(loop.world.drone(0).firmware().supervisor().state(), vehicle::SupervisorState::WarningLevelOut);
        QCOMPARE(loop.world.drone(0).firmware().lastSetpoint().rollDeg, 0.0);
        QVERIFY(loop.world.drone(0).firmware().lastSetpoint().thrust > 30000.0);
        loop.runUntil(5.15); // age > 2 s on a 25 Hz tick: ExceptFreeFall, Locked on the next tick
        QCOMPARE(loop.world.drone(0).firmware().supervisor().state(), vehicle::SupervisorState::Locked);
        loop.runUntil(6.5);
        QCOMPARE(loop.world.drone(0).state().body.position.z(), 0.0); // fell and rests
        loop.controlling = true;
        loop.runUntil(8.0);
        QCOMPARE(loop.world.drone(0).state().body.position.z(), 0.0); // locked until reboot
    }

    void batteryDropLowersVoltage()
    {
        ClosedLoop loop(lineOfDrones(2));
        QVERIFY(loop.world.schedule({sim::Fault::Kind::BatteryDrop, 2.0, 0.0, 0, 0, 0.9}).ok());
        loop.runUntil(4.0);
        QVERIFY(loop.world.drone(0).battery().stateOfCharge() < 0.11);
        QVERIFY(loop.world.drone(0).batteryVoltage() < loop.world.drone(1).batteryVoltage() - 0.1);
    }

    void realTimePacerKeepsToTheWallClock()
    {
        // At ten times real time, 0.5 s of flight may not finish before 50 ms of wall time: the
        // pacer waits for the wall clock (a lower bound only; an upper one would be a timing test).
        sim::SimulatedWorld world(lineOfDrones(2), {});
        sim::RealTimePacer pacer(world, 10.0);
        const SteadyClock wall;
        for (int i = 1; i <= 50; ++i)
            pacer.advanceTo(0.01 * i);
        QVERIFY(std::abs(world.time() - 0.5) < 1e-9);
        QVERIFY(wall.now() >= 0.05 - 1e-3);
    }

    void faultValidation_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<double>("start");
        QTest::addColumn<double>("end");
        QTest::addColumn<int>("target");
        QTest::addColumn<int>("motor");
        QTest::addColumn<double>("value");
        QTest::addColumn<QString>("field");
        QTest::newRow("drone out of range") << int(sim::Fault::Kind::MocapLoss) << 1.0 << 2.0 << 5 << 0 << 0.0 << "fault.target";
        QTest::newRow("end before start") << int(sim::Fault::Kind::RadioBlackout) << 2.0 << 1.0 << 0 << 0 << 0.0 << "fault.end";
        QTest::newRow("motor 4") << int(sim::Fault::Kind::MotorFailure) << 1.0 << 0.0 << 0 << 4 << 0.0 << "fault.motor";
        QTest::newRow("share > 1") << int(sim::Fault::Kind::BatteryDrop) << 1.0 << 0.0 << 0 << 0 << 1.5 << "fault.value";
        QTest::newRow("negative start") << int(sim::Fault::Kind::BatteryDrop) << -1.0 << 0.0 << 0 << 0 << 0.5 << "fault.start";
    }

    void faultValidation()
    {
        QFETCH(int, kind);
        QFETCH(double, start);
        QFETCH(double, end);
        QFETCH(int, target);
        QFETCH(int, motor);
        QFETCH(double, value);
        QFETCH(QString, field);
        sim::SimulatedWorld world(lineOfDrones(2), {});
        const Status s = world.schedule({static_cast<sim::Fault::Kind>(kind), start, end, target, motor, value});
        QVERIFY(!s.ok());
        QCOMPARE(s.error().where, field);
    }
};

QTEST_GUILESS_MAIN(TestSimulatedWorld)
#include "tst_simulatedworld.moc"

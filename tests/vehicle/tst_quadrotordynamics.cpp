#include "vehicle/QuadrotorDynamics.h"

#include <QtTest>

using namespace swarm::vehicle;

class TestQuadrotorDynamics : public QObject
{
    Q_OBJECT

private:
    static void run(const QuadrotorDynamics &dynamics, VehicleState &state, const ActuatorInput &input, double seconds)
    {
        const int steps = static_cast<int>(std::lround(seconds * 1000.0));
        for (int i = 0; i < steps; ++i)
            dynamics.step(state, input, 0.001);
    }

private slots:
    void freeFallMatchesKinematics()
    {
        const VehicleParameters p;
        const QuadrotorDynamics dynamics(p, ThrustMap(p, kDefaultFirmwareVersion));
        VehicleState state;
        state.body.position = {0.3, -0.2, 10.0};
        run(dynamics, state, ActuatorInput{}, 1.0);
        // Rotors stopped, at rest: no drag, so z = z0 - g t^2 / 2 exactly (RK4 is exact here).
        QVERIFY(std::abs(state.body.position.z() - (10.0 - 0.5 * 9.81)) < 1e-9);
        QVERIFY(std::abs(state.body.velocity.z() + 9.81) < 1e-9);
        QCOMPARE(state.body.position.x(), 0.3);
        QVERIFY(state.body.euler.norm() < 1e-12);
    }

    void hoverEquilibriumHolds_data()
    {
        QTest::addColumn<int>("configuration");
        QTest::newRow("x") << static_cast<int>(MotorConfiguration::Cross);
        QTest::newRow("+") << static_cast<int>(MotorConfiguration::Plus);
    }

    void hoverEquilibriumHolds()
    {
        QFETCH(int, configuration);
        VehicleParameters p;
        p.configuration = static_cast<MotorConfiguration>(configuration);
        const ThrustMap map(p, kDefaultFirmwareVersion);
        const QuadrotorDynamics dynamics(p, map);
        const double voltage = 3.7;
        ActuatorInput input;
        input.supplyVoltage = voltage;
        input.duty.setConstant(map.dutyForThrust(p.mass * 9.81 / 4.0, voltage));
        VehicleState state;
        state.body.position = {0, 0, 1};
        state.rotorSpeed.setConstant(map.steadyRotorSpeed(input.duty[0], voltage));
        // Equal thrusts: total equals weight and the rotor torques cancel (two CW, two CCW).
        const Wrench w = dynamics.wrench(dynamics.rotorThrusts(state.rotorSpeed, input.motorHealth));
        QVERIFY(std::abs(w.thrust - p.mass * 9.81) < 1e-9);
        QVERIFY(w.torque.norm() < 1e-15);
        run(dynamics, state, input, 2.0);
        QVERIFY2((state.body.position - Eigen::Vector3d(0, 0, 1)).norm() < 1e-6,
            qPrintable(QString::number((state.body.position - Eigen::Vector3d(0, 0, 1)).norm())));
        QVERIFY(state.body.euler.norm() < 1e-9);
    }

    void yawTorqueFollowsSpinDirections()
    {
        // M1 and M3 spin counter-clockwise seen from above, so their drag torque on the body is
        // clockwise (-z); speeding up M2 and M4 (clockwise) turns the body counter-clockwise.
        const VehicleParameters p;
        const QuadrotorDynamics dynamics(p, ThrustMap(p, kDefaultFirmwareVersion));
        const Wrench ccw = dynamics.wrench(Eigen::Vector4d(0.07, 0.08, 0.07, 0.08));
        QVERIFY(ccw.torque.z() > 0.0);
        QVERIFY(std::abs(ccw.torque.x()) < 1e-15 && std::abs(ccw.torque.y()) < 1e-15);
        QVERIFY(std::abs(ccw.torque.z() - 2 * 0.01 * p.torquePerThrust) < 1e-15);
        const Wrench cw = dynamics.wrench(Eigen::Vector4d(0.08, 0.07, 0.08, 0.07));
        QVERIFY(cw.torque.z() < 0.0);
    }

    void rollAndPitchTorqueSigns_data()
    {
        QTest::addColumn<int>("configuration");
        QTest::addColumn<double>("t1");
        QTest::addColumn<double>("t2");
        QTest::addColumn<double>("t3");
        QTest::addColumn<double>("t4");
        QTest::addColumn<double>("rollSign");
        QTest::addColumn<double>("pitchSign");
        // x: left motors (M3, M4) up -> +roll (left side up); front (M1, M4) up -> nose up = -pitch.
        QTest::newRow("x left up") << 1 << 0.0 << 0.0 << 0.1 << 0.1 << 1.0 << 0.0;
        QTest::newRow("x front up") << 1 << 0.1 << 0.0 << 0.0 << 0.1 << 0.0 << -1.0;
        QTest::newRow("+ left up") << 0 << 0.0 << 0.0 << 0.0 << 0.1 << 1.0 << 0.0;
        QTest::newRow("+ front up") << 0 << 0.1 << 0.0 << 0.0 << 0.0 << 0.0 << -1.0;
    }

    void rollAndPitchTorqueSigns()
    {
        QFETCH(int, configuration);
        QFETCH(double, t1);
        QFETCH(double, t2);
        QFETCH(double, t3);
        QFETCH(double, t4);
        QFETCH(double, rollSign);
        QFETCH(double, pitchSign);
        VehicleParameters p;
        p.configuration = static_cast<MotorConfiguration>(configuration);
        const QuadrotorDynamics dynamics(p, ThrustMap(p, kDefaultFirmwareVersion));
        const Wrench w = dynamics.wrench(Eigen::Vector4d(t1, t2, t3, t4));
        const double arm = configuration == 1 ? p.armLength / std::sqrt(2.0) : p.armLength;
        const double expected = configuration == 1 ? 0.2 * arm : 0.1 * arm;
        QVERIFY(std::abs(w.torque.x() - rollSign * expected) < 1e-15);
        QVERIFY(std::abs(w.torque.y() - pitchSign * expected) < 1e-15);
    }

    void eulerRateMatrixMatchesThesis()
    {
        // W(phi, theta) of thesis §3.2 at phi = 0.3, theta = 0.2.
        const Eigen::Matrix3d w = QuadrotorDynamics::eulerRateMatrix({0.3, 0.2, 1.0});
        QVERIFY(std::abs(w(0, 1) - std::sin(0.3) * std::tan(0.2)) < 1e-15);
        QVERIFY(std::abs(w(2, 2) - std::cos(0.3) / std::cos(0.2)) < 1e-15);
        QVERIFY(std::abs(w(1, 2) + std::sin(0.3)) < 1e-15);
        // Rotation: a positive pitch tilts body z toward +x, a positive roll toward -y.
        QVERIFY((QuadrotorDynamics::rotation({0, 0.1, 0}).col(2) - Eigen::Vector3d(std::sin(0.1), 0, std::cos(0.1))).norm() < 1e-15);
        QVERIFY((QuadrotorDynamics::rotation({0.1, 0, 0}).col(2) - Eigen::Vector3d(0, -std::sin(0.1), std::cos(0.1))).norm() < 1e-15);
    }

    void landedVehicleRestsOnFloor()
    {
        const VehicleParameters p;
        const ThrustMap map(p, kDefaultFirmwareVersion);
        const QuadrotorDynamics dynamics(p, map);
        VehicleState state;
        state.body.position = {0, 0, 0.5};
        state.body.euler = {0.2, -0.1, 0.5};
        state.body.velocity = {0.3, 0, 0};
        ActuatorInput input;
        input.supplyVoltage = 3.7;
        input.duty.setConstant(map.dutyForThrust(0.5 * p.mass * 9.81 / 4.0, 3.7)); // half the weight
        run(dynamics, state, input, 1.5);
        QCOMPARE(state.body.position.z(), 0.0);
        QCOMPARE(state.body.velocity.norm(), 0.0);
        QCOMPARE(state.body.euler.x(), 0.0);
        QCOMPARE(state.body.euler.y(), 0.0);
        const double xLanded = state.body.position.x();
        run(dynamics, state, input, 1.0);
        QCOMPARE(state.body.position.x(), xLanded); // no sliding, sinking or bouncing
        QCOMPARE(state.body.position.z(), 0.0);
        // More thrust than weight lifts it off again.
        input.duty.setConstant(map.dutyForThrust(1.3 * p.mass * 9.81 / 4.0, 3.7));
        run(dynamics, state, input, 0.5);
        QVERIFY(state.body.position.z() > 0.05);
    }
};

QTEST_GUILESS_MAIN(TestQuadrotorDynamics)
#include "tst_quadrotordynamics.moc"

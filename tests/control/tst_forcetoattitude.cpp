#include "control/ForceToAttitude.h"

#include <QtTest>

#include <cmath>

using namespace swarm;

class TestForceToAttitude : public QObject
{
    Q_OBJECT

private slots:
    void roundTripThroughForwardModel_data()
    {
        QTest::addColumn<double>("fx");
        QTest::addColumn<double>("fy");
        QTest::addColumn<double>("fz");
        QTest::addColumn<double>("yaw");
        QTest::newRow("hover") << 0.0 << 0.0 << 0.2845 << 0.0;
        QTest::newRow("forward") << 0.05 << 0.0 << 0.2845 << 0.0;
        QTest::newRow("left, yawed 90") << 0.0 << 0.04 << 0.30 << M_PI / 2;
        QTest::newRow("diagonal, yawed -135") << -0.03 << 0.07 << 0.25 << -2.356;
        QTest::newRow("steep") << 0.2 << -0.15 << 0.1 << 0.7;
    }

    void roundTripThroughForwardModel()
    {
        QFETCH(double, fx);
        QFETCH(double, fy);
        QFETCH(double, fz);
        QFETCH(double, yaw);
        const Eigen::Vector3d force(fx, fy, fz);
        const control::Attitude a = control::attitudeForForce(force, yaw);
        QVERIFY2((control::forceForAttitude(a, yaw) - force).norm() < 1e-9,
            qPrintable(QString::number((control::forceForAttitude(a, yaw) - force).norm())));
        QVERIFY(std::abs(a.thrust - force.norm()) < 1e-12);
    }

    void signsMatchTheFrame()
    {
        // Forward force (+x, yaw 0): positive pitch (nose down in the z-up frame); leftward
        // force (+y): negative roll (right side up tilts thrust toward +y).
        QVERIFY(control::attitudeForForce({0.05, 0, 0.28}, 0.0).pitch > 0.0);
        QVERIFY(control::attitudeForForce({0, 0.05, 0.28}, 0.0).roll < 0.0);
    }

    void rpytOnTheWire()
    {
        const vehicle::VehicleParameters p;
        const vehicle::ThrustMap map(p, vehicle::FirmwareVersion::Fw2026_04);
        const control::Attitude a{0.1, 0.05, p.mass * 9.81};
        const control::RpytValues v = control::toRpyt(a, 0.2, 0.35, map);
        QVERIFY(std::abs(v.rollDeg - 5.7296f) < 1e-3f);
        QVERIFY(std::abs(v.pitchDeg + 2.8648f) < 1e-3f);      // legacy frame: pitch inverted
        QVERIFY(std::abs(v.yawRateDegPerS + 11.459f) < 1e-3f); // the decoder negates yaw rate
        QVERIFY(std::abs(v.thrust - 38842) <= 1);              // hover at 29 g, firmware 2026.04
        // Combined tilt saturates, keeping the direction.
        const control::RpytValues s = control::toRpyt({0.3, 0.4, 0.3}, 0.0, 0.25, map);
        QVERIFY(std::abs(std::hypot(s.rollDeg, s.pitchDeg) - 0.25 * 180 / M_PI) < 1e-3);
        QVERIFY(std::abs(s.rollDeg / -s.pitchDeg - 0.75f) < 1e-4f);
    }
};

QTEST_GUILESS_MAIN(TestForceToAttitude)
#include "tst_forcetoattitude.moc"

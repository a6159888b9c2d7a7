#include "engine/DroneStateEstimator.h"

#include <Eigen/Geometry>

#include <QtTest>

#include <cmath>
#include <random>

using namespace swarm;

class TestDroneStateEstimator : public QObject
{
    Q_OBJECT

private slots:
    void yawFromQuaternion_data()
    {
        QTest::addColumn<double>("yaw");
        QTest::addColumn<double>("pitch");
        QTest::addColumn<double>("roll");
        QTest::newRow("level 30 deg") << 0.5236 << 0.0 << 0.0;
        QTest::newRow("tilted -120 deg") << -2.0944 << 0.2 << -0.15;
        QTest::newRow("near pi") << 3.1 << -0.1 << 0.1;
    }

    void yawFromQuaternion()
    {
        QFETCH(double, yaw);
        QFETCH(double, pitch);
        QFETCH(double, roll);
        const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())
            * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
        QVERIFY(std::abs(engine::DroneStateEstimator::yawOf(q) - yaw) < 1e-12);
    }

    void tracksConstantVelocityThroughNoise()
    {
        engine::DroneStateEstimator estimator;
        std::mt19937_64 random(7);
        std::normal_distribution<double> noise(0.0, 0.0003);
        const Eigen::Vector3d velocity(0.4, -0.2, 0.1);
        for (int k = 0; k < 480; ++k) { // 2 s at 240 Hz
            const double t = k / 240.0;
            mocap::RigidBodyPose pose;
            pose.tracked = true;
            pose.position = Eigen::Vector3d(1, 2, 0.5) + velocity * t + Eigen::Vector3d(noise(random), noise(random), noise(random));
            estimator.update(pose, t);
        }
        const engine::DroneEstimate &e = estimator.estimate();
        QVERIFY(e.valid);
        QVERIFY2((e.velocity - velocity).norm() < 0.02, qPrintable(QString::number((e.velocity - velocity).norm())));
        QVERIFY((e.position - (Eigen::Vector3d(1, 2, 0.5) + velocity * (479 / 240.0))).norm() < 0.002);
    }

    void ignoresUntrackedAndStalePoses()
    {
        engine::DroneStateEstimator estimator;
        QVERIFY(std::isinf(estimator.age(0.0)));
        mocap::RigidBodyPose pose;
        pose.tracked = true;
        pose.position = {1, 0, 0};
        estimator.update(pose, 1.0);
        mocap::RigidBodyPose lost;
        lost.tracked = false;
        lost.position = {9, 9, 9};
        estimator.update(lost, 1.1);
        pose.position = {5, 0, 0};
        estimator.update(pose, 0.9); // older than what it has: ignored
        QCOMPARE(estimator.estimate().position, Eigen::Vector3d(1, 0, 0));
        QVERIFY(std::abs(estimator.age(1.5) - 0.5) < 1e-12);
    }
};

QTEST_GUILESS_MAIN(TestDroneStateEstimator)
#include "tst_dronestateestimator.moc"

// core/mocap/MotiveToWorld: Motive's y-up frame to the z-up world (docs/mocap.md, Frame conversion), on
// positions, attitudes and whole frames, with the fixture's real numbers.

#include "NatNetTestWriter.h"

#include "mocap/MotiveToWorld.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace swarm::mocap;

namespace {

constexpr double kTolerance = 1e-6;

bool near(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    return (a - b).norm() < kTolerance;
}

/// q and -q are the same attitude.
bool sameAttitude(const Eigen::Quaterniond &a, const Eigen::Quaterniond &b)
{
    return std::abs(std::abs(a.dot(b)) - 1.0) < kTolerance;
}

} // namespace

class TestMotiveToWorld : public QObject
{
    Q_OBJECT

private slots:
    void positions_data()
    {
        QTest::addColumn<Eigen::Vector3d>("motive");
        QTest::addColumn<Eigen::Vector3d>("world");
        QTest::newRow("up is up") << Eigen::Vector3d(0, 1, 0) << Eigen::Vector3d(0, 0, 1);
        QTest::newRow("x stays") << Eigen::Vector3d(1, 0, 0) << Eigen::Vector3d(1, 0, 0);
        QTest::newRow("long leg +z becomes -y") << Eigen::Vector3d(0, 0, 1) << Eigen::Vector3d(0, -1, 0);
        // python_natnet fixture rigid body 2 (mocapframe_packet_v3.bin), as the float32 the wire carries.
        QTest::newRow("fixture body 2")
            << Eigen::Vector3d(double(0.1744466f), double(1.4471314f), double(-0.7343040f))
            << Eigen::Vector3d(double(0.1744466f), double(0.7343040f), double(1.4471314f));
    }
    void positions()
    {
        QFETCH(Eigen::Vector3d, motive);
        QFETCH(Eigen::Vector3d, world);
        QVERIFY(near(motiveToWorld(motive), world));
    }

    void rotationIsProper()
    {
        // The mapping is a rotation (det +1): a right-handed triad stays right-handed.
        const Eigen::Vector3d x = motiveToWorld(Eigen::Vector3d::UnitX());
        const Eigen::Vector3d y = motiveToWorld(Eigen::Vector3d::UnitY());
        const Eigen::Vector3d z = motiveToWorld(Eigen::Vector3d::UnitZ());
        QVERIFY(near(x.cross(y), z));
    }

    void attitudes_data()
    {
        QTest::addColumn<Eigen::Quaterniond>("motive");
        QTest::addColumn<Eigen::Quaterniond>("world");
        const double half = std::numbers::pi / 4.0; // 90 degrees
        QTest::newRow("identity") << Eigen::Quaterniond::Identity() << Eigen::Quaterniond::Identity();
        QTest::newRow("yaw 90 about motive y is yaw 90 about world z")
            << Eigen::Quaterniond(Eigen::AngleAxisd(2 * half, Eigen::Vector3d::UnitY()))
            << Eigen::Quaterniond(Eigen::AngleAxisd(2 * half, Eigen::Vector3d::UnitZ()));
        QTest::newRow("roll about x stays")
            << Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
            << Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
        QTest::newRow("about motive z is about world -y")
            << Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()))
            << Eigen::Quaterniond(Eigen::AngleAxisd(0.7, -Eigen::Vector3d::UnitY()));
    }
    void attitudes()
    {
        QFETCH(Eigen::Quaterniond, motive);
        QFETCH(Eigen::Quaterniond, world);
        QVERIFY(sameAttitude(motiveToWorld(motive), world));
    }

    void attitudeRotatesVectorsConsistently()
    {
        // R_world(q') * T(v) == T(R_motive(q) * v) for the fixture's quaternion: one change of frame.
        const Eigen::Quaterniond q = Eigen::Quaterniond(-0.8573577, -0.0545942, 0.5099482, 0.0437036).normalized();
        const Eigen::Vector3d v(0.3, -0.2, 0.9);
        QVERIFY(near(motiveToWorld(q) * motiveToWorld(v), motiveToWorld(q * v)));
    }

    void wholeFrame()
    {
        natnet::FrameOfData frame;
        frame.frameNumber = 162734;
        natnet::RigidBodyRecord b;
        const test::TestRigidBody fixture = test::fixtureRigidBody();
        b.id = fixture.id;
        b.position = fixture.position;
        b.quaternion = fixture.quaternion;
        b.meanError = fixture.meanError;
        b.params = 1;
        frame.rigidBodies = {b};
        // python_natnet SampleClient_output.txt: mid-exposure -> transmit = 15 290 + 2 914 ticks
        // = 5.50 ms at 3 312 787 Hz.
        frame.timing.cameraMidExposure = 1416497730518;
        frame.timing.cameraDataReceived = 1416497745808;
        frame.timing.transmit = 1416497748722;
        MocapFrame out;
        toMocapFrame(frame, 10.0, 3312787, out);
        QCOMPARE(out.frameNumber, std::uint64_t{162734});
        QCOMPARE(out.arrivalTime, 10.0);
        QVERIFY(std::abs((out.arrivalTime - out.captureTime) - 18204.0 / 3312787.0) < 1e-9);
        QVERIFY(std::abs((out.arrivalTime - out.captureTime) * 1000.0 - 5.495) < 0.01);
        QCOMPARE(out.bodies.size(), std::size_t{1});
        const RigidBodyPose &pose = out.bodies.front();
        QCOMPARE(pose.id, 2);
        QVERIFY(pose.tracked);
        QVERIFY(std::abs(pose.meanMarkerError - 0.000515) < 1e-9);
        QVERIFY(near(pose.position, Eigen::Vector3d(double(0.1744466f), double(0.7343040f), double(1.4471314f))));
        // q_world = (w; x, -z, y), normalised (the float32 quaternion is unit to ~1e-7).
        const Eigen::Quaterniond expected = Eigen::Quaterniond(double(-0.8573577f), double(-0.0545942f), double(-0.0437036f), double(0.5099482f)).normalized();
        QVERIFY(sameAttitude(pose.orientation, expected));
        QVERIFY(std::abs(pose.orientation.w() - expected.w()) < kTolerance);
        QVERIFY(std::abs(pose.orientation.x() - expected.x()) < kTolerance);
        QVERIFY(std::abs(pose.orientation.y() - expected.y()) < kTolerance);
        QVERIFY(std::abs(pose.orientation.z() - expected.z()) < kTolerance);

        // No mid-exposure (USB cameras, playback: SampleClient.cpp): capture time falls back to arrival.
        frame.timing.cameraMidExposure = 0;
        toMocapFrame(frame, 11.0, 3312787, out);
        QCOMPARE(out.captureTime, 11.0);
    }
};

QTEST_GUILESS_MAIN(TestMotiveToWorld)
#include "tst_motivetoworld.moc"

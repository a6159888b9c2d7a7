#include "SimFixture.h"

#include <QtTest>

#include <cmath>

using namespace swarm;
using namespace swarm::testsupport;

class TestSimulatedMocap : public QObject
{
    Q_OBJECT

private slots:
    void noiseRateAndLatencyAsConfigured_data()
    {
        QTest::addColumn<double>("rate");
        QTest::addColumn<double>("latency");
        QTest::addColumn<double>("noise");
        QTest::newRow("thesis OptiTrack") << 240.0 << 0.0042 << 0.0003;
        QTest::newRow("100 Hz, 8 ms, 1 mm") << 100.0 << 0.008 << 0.001;
    }

    void noiseRateAndLatencyAsConfigured()
    {
        QFETCH(double, rate);
        QFETCH(double, latency);
        QFETCH(double, noise);
        sim::SimulationSettings settings;
        settings.mocap.rate = rate;
        settings.mocap.latency = latency;
        settings.mocap.positionNoise = noise;
        settings.mocap.dropoutProbability = 0.0;
        sim::SimulatedWorld world(lineOfDrones(2), settings); // resting on the floor
        mocap::MocapFrame frame;
        std::vector<double> x, y, roll;
        std::uint64_t previous = 0;
        double previousCapture = -1.0;
        int frames = 0;
        for (int i = 0; i < 20000; ++i) {
            world.advanceBy(0.001);
            if (!world.mocap().takeLatest(frame))
                continue;
            ++frames;
            QVERIFY(std::abs(frame.arrivalTime - frame.captureTime - latency) < 1e-12);
            QVERIFY(frame.arrivalTime <= world.time() + 1e-12);
            QVERIFY(world.time() - frame.arrivalTime < 0.001 + 1e-12); // delivered on time
            if (previousCapture >= 0.0) {
                QCOMPARE(frame.frameNumber, previous + 1);
                QVERIFY(std::abs(frame.captureTime - previousCapture - 1.0 / rate) < 1e-9);
            }
            previous = frame.frameNumber;
            previousCapture = frame.captureTime;
            const mocap::RigidBodyPose *body = frame.body(2);
            QVERIFY(body && body->tracked);
            x.push_back(body->position.x() - 0.5);
            y.push_back(body->position.y());
            roll.push_back(2.0 * std::asin(body->orientation.x()));
        }
        QVERIFY(std::abs(frames - 20.0 * rate) <= 1.0);
        const auto stddev = [](const std::vector<double> &v) {
            double mean = 0, sq = 0;
            for (double e : v)
                mean += e;
            mean /= static_cast<double>(v.size());
            for (double e : v)
                sq += (e - mean) * (e - mean);
            return std::sqrt(sq / static_cast<double>(v.size() - 1));
        };
        QVERIFY2(std::abs(stddev(x) / noise - 1.0) < 0.06, qPrintable(QString::number(stddev(x))));
        QVERIFY2(std::abs(stddev(y) / noise - 1.0) < 0.06, qPrintable(QString::number(stddev(y))));
        const double attitudeNoise = settings.mocap.attitudeNoise;
        QVERIFY2(std::abs(stddev(roll) / attitudeNoise - 1.0) < 0.08, qPrintable(QString::number(stddev(roll))));
    }

    void dropoutsAndLossFault()
    {
        sim::SimulationSettings settings;
        settings.mocap.dropoutProbability = 0.05;
        sim::SimulatedWorld world(lineOfDrones(2), settings);
        QVERIFY(world.schedule({sim::Fault::Kind::MocapLoss, 1.0, 2.0, 1, 0, 0.0}).ok());
        mocap::MocapFrame frame;
        int seen = 0, dropped = 0, lostInFault = 0, framesInFault = 0;
        for (int i = 0; i < 10000; ++i) {
            world.advanceBy(0.001);
            if (!world.mocap().takeLatest(frame))
                continue;
            const bool inFault = frame.captureTime >= 1.0 && frame.captureTime < 2.0;
            const mocap::RigidBodyPose *body0 = frame.body(1);
            const mocap::RigidBodyPose *body1 = frame.body(2);
            QVERIFY(body0 && body1);
            ++seen;
            dropped += body0->tracked ? 0 : 1;
            if (inFault) {
                ++framesInFault;
                lostInFault += body1->tracked ? 0 : 1;
            }
        }
        const double rate = static_cast<double>(dropped) / seen;
        QVERIFY2(std::abs(rate - 0.05) < 0.012, qPrintable(QString::number(rate)));
        QCOMPARE(lostInFault, framesInFault);
        QVERIFY(framesInFault >= 238 && framesInFault <= 241);
    }
};

QTEST_GUILESS_MAIN(TestSimulatedMocap)
#include "tst_simulatedmocap.moc"

#include "SimFixture.h"
#include "radio/CrtpMessages.h"

#include <QtTest>

#include <cmath>

using namespace swarm;
using namespace swarm::testsupport;

namespace {
sim::SimulationSettings radioSettings(double loss)
{
    sim::SimulationSettings s;
    s.radio.lossProbability = loss;
    s.radio.uplinkLatency = 0.002;
    s.radio.downlinkLatency = 0.001;
    return s;
}
} // namespace

class TestSimulatedRadio : public QObject
{
    Q_OBJECT

private slots:
    void lossRateAsConfigured_data()
    {
        QTest::addColumn<double>("loss");
        QTest::newRow("1 %") << 0.01;
        QTest::newRow("10 %") << 0.10;
        QTest::newRow("30 %") << 0.30;
    }

    void lossRateAsConfigured()
    {
        QFETCH(double, loss);
        sim::SimulatedWorld world(lineOfDrones(1), radioSettings(loss));
        const int packets = 20000;
        int acked = 0, failed = 0;
        radio::LinkReply reply;
        for (int i = 0; i < packets; ++i) {
            QVERIFY(world.radio().send(0, crtp::Packet{}));
            world.advanceBy(0.002);
            while (world.radio().poll(reply))
                (reply.acked ? acked : failed)++;
        }
        world.advanceBy(0.1);
        while (world.radio().poll(reply))
            (reply.acked ? acked : failed)++;
        QCOMPARE(acked + failed, packets);
        const double attemptLoss = static_cast<double>(world.radio().attemptsLost()) / static_cast<double>(world.radio().attempts());
        const double sigma = std::sqrt(loss * (1 - loss) / static_cast<double>(world.radio().attempts()));
        QVERIFY2(std::abs(attemptLoss - loss) < 4 * sigma, qPrintable(QString::number(attemptLoss)));
        // An exchange fails when all 1 + ARC attempts lose either the packet or its ack.
        const double attemptFails = 1.0 - (1.0 - loss) * (1.0 - loss);
        const double expectedFailure = std::pow(attemptFails, 4);
        const double failure = static_cast<double>(failed) / packets;
        const double failureSigma = std::sqrt(expectedFailure * (1 - expectedFailure) / packets) + 1e-4;
        QVERIFY2(std::abs(failure - expectedFailure) < 4 * failureSigma,
            qPrintable(QStringLiteral("%1 vs %2").arg(failure).arg(expectedFailure)));
        const radio::LinkStatistics &stats = world.radio().statistics(0);
        QCOMPARE(stats.lost(), static_cast<std::uint64_t>(failed));
        // cflib link quality: (10 - retries) x 10 averaged; the mean retries of acked exchanges
        // of a geometric process with success (1 - loss)^2.
        QVERIFY(stats.linkQuality() <= 100.0 && stats.linkQuality() > 100.0 - 10.0 * 4);
    }

    void latencyAndRetries()
    {
        sim::SimulatedWorld world(lineOfDrones(1), radioSettings(0.0));
        QVERIFY(world.radio().send(0, crtp::Packet{}));
        world.advanceBy(0.01);
        radio::LinkReply reply;
        QVERIFY(world.radio().poll(reply));
        QVERIFY(reply.acked);
        QCOMPARE(reply.retries, 0);
        // Up 2 ms + down 1 ms.
        QVERIFY(std::abs(reply.receivedAt - reply.sentAt - 0.003) < 1e-12);
        QVERIFY(reply.hasPayload);
        QCOMPARE(reply.payload.header(), std::uint8_t{0xF3});
        QVERIFY(std::abs(world.radio().statistics(0).meanRoundTrip() - 0.003) < 1e-12);
    }

    void packetBudgetAndQueueBound()
    {
        sim::SimulationSettings settings = radioSettings(0.0);
        settings.radio.packetBudget = 500.0;
        settings.radio.queueCapacity = 32;
        sim::SimulatedWorld world(lineOfDrones(4), settings); // four drones share dongle 0
        int accepted = 0;
        for (int i = 0; i < 40; ++i)
            accepted += world.radio().send(i % 4, crtp::Packet{}) ? 1 : 0;
        QCOMPARE(accepted, 32);
        std::uint64_t full = 0;
        for (int d = 0; d < 4; ++d)
            full += world.radio().statistics(d).queueFull();
        QCOMPARE(full, 8u);
        // 32 exchanges at 500 per second take 64 ms (+3 ms latency for the last reply).
        world.advanceBy(0.060);
        radio::LinkReply reply;
        int replies = 0;
        while (world.radio().poll(reply))
            ++replies;
        QVERIFY2(replies >= 28 && replies <= 30, qPrintable(QString::number(replies)));
        world.advanceBy(0.010);
        while (world.radio().poll(reply))
            ++replies;
        QCOMPARE(replies, 32);
    }

    void blackoutLosesEverything()
    {
        sim::SimulatedWorld world(lineOfDrones(2), radioSettings(0.0));
        QVERIFY(world.schedule({sim::Fault::Kind::RadioBlackout, 0.1, 0.3, -1, 0, 0.0}).ok());
        int acked = 0, lost = 0;
        radio::LinkReply reply;
        for (int i = 0; i < 40; ++i) {
            world.radio().send(i % 2, crtp::Packet{});
            world.advanceBy(0.01);
            while (world.radio().poll(reply)) {
                const bool inBlackout = reply.sentAt >= 0.1 && reply.sentAt < 0.3;
                QCOMPARE(reply.acked, !inBlackout);
                (reply.acked ? acked : lost)++;
            }
        }
        QVERIFY(lost >= 18 && lost <= 21);
        QVERIFY(world.radio().statistics(0).consecutiveLost() == 0);
    }

    void broadcastReachesEveryDroneWithoutAck()
    {
        sim::SimulatedWorld world(lineOfDrones(6), radioSettings(0.0)); // two dongles
        const crtp::Packet unlock = crtp::encode(crtp::UplinkMessage{crtp::RpytSetpoint{}});
        QVERIFY(world.radio().broadcast(unlock));
        world.advanceBy(0.01);
        for (std::size_t i = 0; i < world.droneCount(); ++i)
            QCOMPARE(world.drone(i).packetsReceived(), 1u);
        radio::LinkReply reply;
        QVERIFY(!world.radio().poll(reply));
    }
};

QTEST_GUILESS_MAIN(TestSimulatedRadio)
#include "tst_simulatedradio.moc"

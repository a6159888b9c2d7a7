// Per-drone link health (LinkStatistics): link quality as in cflib radio_link_statistics.py, the mean
// of (10 - retries) x 10 over the last 100 acked replies, with unacked replies kept out of the
// window; ack rate, lost and consecutive-lost counters; the smoothed round trip.

#include "radio/LinkStatistics.h"

#include <QTest>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

using swarm::radio::LinkStatistics;

namespace {

/// One finished exchange as LinkStatistics::recordReply takes it.
struct Exchange
{
    bool acked = true;
    int retries = 0;
    double roundTrip = 0.0; ///< s
};
using Exchanges = std::vector<Exchange>;

Exchanges acked(int count, int retries, double roundTrip = 0.0)
{
    return Exchanges(static_cast<std::size_t>(count), Exchange{true, retries, roundTrip});
}

Exchanges lost(int count, int retries = 0, double roundTrip = 0.0)
{
    return Exchanges(static_cast<std::size_t>(count), Exchange{false, retries, roundTrip});
}

Exchanges sequence(std::initializer_list<Exchanges> parts)
{
    Exchanges all;
    for (const Exchanges &part : parts)
        all.insert(all.end(), part.begin(), part.end());
    return all;
}

LinkStatistics replay(const Exchanges &exchanges)
{
    LinkStatistics stats;
    for (const Exchange &e : exchanges)
        stats.recordReply(e.acked, e.retries, e.roundTrip);
    return stats;
}

// The round-trip average's constant (LinkStatistics.cpp): each acked reply moves the mean 5 % of
// the way to its own round trip.
constexpr double kSmoothing = 0.05;

} // namespace

Q_DECLARE_METATYPE(Exchanges)

class TestLinkStatistics : public QObject
{
    Q_OBJECT

private slots:
    void beforeAnyReply()
    {
        const LinkStatistics stats;
        QCOMPARE(stats.linkQuality(), 100.0);
        QCOMPARE(stats.ackRate(), 1.0);
        QCOMPARE(stats.meanRoundTrip(), 0.0);
        QCOMPARE(stats.sent(), std::uint64_t{0});
        QCOMPARE(stats.acked(), std::uint64_t{0});
        QCOMPARE(stats.lost(), std::uint64_t{0});
        QCOMPARE(stats.queueFull(), std::uint64_t{0});
        QCOMPARE(stats.consecutiveLost(), 0);
    }

    void linkQuality_data()
    {
        QTest::addColumn<Exchanges>("exchanges");
        QTest::addColumn<double>("quality");

        QTest::newRow("one ack, no retries") << acked(1, 0) << 100.0;
        QTest::newRow("one ack, 3 retries") << acked(1, 3) << 70.0;
        QTest::newRow("10 retries is 0 %") << acked(1, 10) << 0.0;
        QTest::newRow("retries past 10 (ARC allows 15) stay at 0 %") << acked(1, 15) << 0.0;
        QTest::newRow("mean of 100 % and 50 %") << sequence({acked(1, 0), acked(1, 5)}) << 75.0;
        QTest::newRow("mean over a part-filled window") << sequence({acked(30, 0), acked(10, 10)}) << 75.0;
        QTest::newRow("full window of 100") << acked(100, 2) << 80.0;

        // The window holds the last 100 acked replies: older ones slide out.
        QTest::newRow("100 x 0 retries then 50 x 5: 75 %") << sequence({acked(100, 0), acked(50, 5)}) << 75.0;
        QTest::newRow("100 x 0 retries then 100 x 5: 50 %") << sequence({acked(100, 0), acked(100, 5)}) << 50.0;
        QTest::newRow("101st reply pushes out the first") << sequence({acked(1, 10), acked(100, 0)}) << 100.0;
        QTest::newRow("long run then one 0 % reply") << sequence({acked(250, 0), acked(1, 10)}) << 99.0;

        // Unacked replies do not enter the window, whatever retries they report.
        QTest::newRow("only unacked: still 100 %") << lost(5, 10) << 100.0;
        QTest::newRow("unacked between acks") << sequence({acked(1, 0), lost(3, 10), acked(1, 0)}) << 100.0;
        QTest::newRow("unacked do not slide the window")
            << sequence({acked(100, 5), lost(200, 0)}) << 50.0;
        QTest::newRow("unacked among a sliding window")
            << sequence({acked(100, 0), lost(40, 10), acked(50, 5), lost(40, 10)}) << 75.0;
    }

    void linkQuality()
    {
        QFETCH(Exchanges, exchanges);
        QFETCH(double, quality);
        QCOMPARE(replay(exchanges).linkQuality(), quality);
    }

    void counters_data()
    {
        QTest::addColumn<Exchanges>("exchanges");
        QTest::addColumn<int>("ackedCount");
        QTest::addColumn<int>("lostCount");
        QTest::addColumn<int>("consecutiveLost");
        QTest::addColumn<double>("ackRate");

        QTest::newRow("all acked") << acked(3, 1) << 3 << 0 << 0 << 1.0;
        QTest::newRow("all lost") << lost(4) << 0 << 4 << 4 << 0.0;
        QTest::newRow("an ack resets the consecutive count")
            << sequence({lost(3), acked(1, 0)}) << 1 << 3 << 0 << 0.25;
        QTest::newRow("losses after an ack count from zero")
            << sequence({lost(5), acked(1, 0), lost(2)}) << 1 << 7 << 2 << 0.125;
        QTest::newRow("3 of 4 acked") << sequence({acked(1, 0), lost(1), acked(2, 4)}) << 3 << 1 << 0 << 0.75;
        // The rate is over the last 100 exchanges; the counters over the link's life.
        QTest::newRow("100 losses in a row")
            << sequence({acked(10, 0), lost(100)}) << 10 << 100 << 100 << 0.0;
        QTest::newRow("a link that just died after a long good one")
            << sequence({acked(1000, 0), lost(20)}) << 1000 << 20 << 20 << 0.8;
        QTest::newRow("it came back") << sequence({acked(1000, 0), lost(20), acked(100, 0)}) << 1100 << 20 << 0 << 1.0;
    }

    void counters()
    {
        QFETCH(Exchanges, exchanges);
        QFETCH(int, ackedCount);
        QFETCH(int, lostCount);
        QFETCH(int, consecutiveLost);
        QFETCH(double, ackRate);
        const LinkStatistics stats = replay(exchanges);
        QCOMPARE(stats.acked(), static_cast<std::uint64_t>(ackedCount));
        QCOMPARE(stats.lost(), static_cast<std::uint64_t>(lostCount));
        QCOMPARE(stats.consecutiveLost(), consecutiveLost);
        QCOMPARE(stats.ackRate(), ackRate);
    }

    // Sent and queue-full are counted apart from the replies; neither is a finished exchange, so
    // neither moves the ack rate.
    void sentAndQueueFull()
    {
        LinkStatistics stats;
        for (int i = 0; i < 3; ++i)
            stats.recordSent();
        stats.recordQueueFull();
        stats.recordQueueFull();
        QCOMPARE(stats.sent(), std::uint64_t{3});
        QCOMPARE(stats.queueFull(), std::uint64_t{2});
        QCOMPARE(stats.ackRate(), 1.0);
        stats.recordReply(false, 0, 0.0);
        QCOMPARE(stats.sent(), std::uint64_t{3});
        QCOMPARE(stats.ackRate(), 0.0);
    }

    void meanRoundTrip_data()
    {
        QTest::addColumn<Exchanges>("exchanges");
        QTest::addColumn<double>("mean");

        QTest::newRow("first ack sets it") << acked(1, 0, 0.004) << 0.004;
        QTest::newRow("second ack moves it 5 % of the way")
            << sequence({acked(1, 0, 0.004), acked(1, 0, 0.024)}) << 0.004 + kSmoothing * 0.020;
        const double second = 0.010 + kSmoothing * (0.030 - 0.010);
        QTest::newRow("third ack smooths from the second")
            << sequence({acked(1, 0, 0.010), acked(2, 0, 0.030)}) << second + kSmoothing * (0.030 - second);
        QTest::newRow("a constant round trip stays put") << acked(50, 3, 0.008) << 0.008;
        QTest::newRow("unacked replies are ignored, and the first ack after losses still sets it")
            << sequence({lost(2, 10, 1.0), acked(1, 0, 0.004), lost(1, 10, 5.0)}) << 0.004;
        // After a step from 0 to 10 ms, n further acks close all but 0.95^n of the gap.
        QTest::newRow("step response over 20 acks")
            << sequence({acked(1, 0, 0.0), acked(20, 0, 0.010)}) << 0.010 * (1.0 - std::pow(1.0 - kSmoothing, 20));
    }

    void meanRoundTrip()
    {
        QFETCH(Exchanges, exchanges);
        QFETCH(double, mean);
        QCOMPARE(replay(exchanges).meanRoundTrip(), mean);
    }
};

QTEST_GUILESS_MAIN(TestLinkStatistics)
#include "tst_linkstatistics.moc"

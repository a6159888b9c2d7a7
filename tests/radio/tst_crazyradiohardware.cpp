// Hardware check (label hardware, never run in CI): pings a real Crazyflie through a real
// Crazyradio with null packets (0xFF, firmware crtp_link.md), which a Crazyflie acks with its empty ack.
// Nothing flies: no setpoint is sent. The URI comes from SWARM_HARDWARE_URI (default: the
// factory radio://0/80/2M/E7E7E7E7E7); without an accessible dongle the test skips.

#include "radio/CrazyradioLink.h"
#include "radio/CrazyradioScanner.h"

#include <QElapsedTimer>
#include <QTest>

#include <algorithm>
#include <thread>

using namespace swarm::radio;
using namespace std::chrono_literals;

class TestCrazyradioHardware : public QObject
{
    Q_OBJECT

private slots:
    void pingsACrazyflie()
    {
        auto radios = scanCrazyradios();
        QVERIFY2(radios.ok(), qPrintable(radios.ok() ? QString() : radios.error().toString()));
        const bool any = std::any_of(radios->begin(), radios->end(),
                                     [](const CrazyradioInfo &r) { return !r.bootloader && r.accessible; });
        if (!any)
            QSKIP("no accessible Crazyradio (swarmstation-cli radios says why)");

        const QString text = qEnvironmentVariable("SWARM_HARDWARE_URI", QStringLiteral("radio://0/80/2M/E7E7E7E7E7"));
        auto uri = RadioUri::parse(text);
        QVERIFY2(uri.ok(), qPrintable(uri.ok() ? QString() : uri.error().toString()));
        auto link = CrazyradioLink::open({uri.value()});
        QVERIFY2(link.ok(), qPrintable(link.ok() ? QString() : link.error().toString()));

        constexpr int kPings = 100;
        int replies = 0;
        QElapsedTimer timer;
        timer.start();
        for (int i = 0; i < kPings; ++i) {
            link.value()->send(0, swarm::crtp::Packet()); // the null packet
            std::this_thread::sleep_for(10ms);
            LinkReply reply;
            while (link.value()->poll(reply))
                ++replies;
        }
        std::this_thread::sleep_for(50ms);
        LinkReply reply;
        while (link.value()->poll(reply))
            ++replies;
        const LinkStatistics &stats = link.value()->statistics(0);
        qInfo("%s: %d pings in %lld ms, %llu acked, %llu lost, link quality %.0f %%, mean round trip %.2f ms, "
              "%llu USB errors", qPrintable(text), kPings, static_cast<long long>(timer.elapsed()),
              static_cast<unsigned long long>(stats.acked()), static_cast<unsigned long long>(stats.lost()),
              stats.linkQuality(), stats.meanRoundTrip() * 1e3,
              static_cast<unsigned long long>(link.value()->usbErrors(0)));
        QCOMPARE(replies, kPings);
        QVERIFY2(stats.acked() > 0, "no ack: is the Crazyflie on, and on this channel, rate and address?");
        QVERIFY(link.value()->stop(1s));
    }
};

QTEST_GUILESS_MAIN(TestCrazyradioHardware)
#include "tst_crazyradiohardware.moc"

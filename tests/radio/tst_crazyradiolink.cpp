// CrazyradioLink (the RadioLink over real dongles) against emulated dongles: URIs to dongles,
// setpoint bytes on the wire, statistics from acks and retries, ack loss, round-robin over the
// drones of one dongle, broadcast priority, full queues, USB errors and a bounded stop.

#include "EmulatedCrazyradio.h"

#include "radio/CrazyradioLink.h"
#include "radio/CrtpMessages.h"

#include <QElapsedTimer>
#include <QTest>

#include <map>
#include <thread>

using namespace swarm::radio;
using namespace std::chrono_literals;
using swarm::radio::test::EmulatedCrazyradio;
namespace crtp = swarm::crtp;

namespace {

QByteArray hex(const char *text)
{
    return QByteArray::fromHex(text);
}

QByteArray toBytes(std::span<const std::uint8_t> bytes)
{
    return QByteArray(reinterpret_cast<const char *>(bytes.data()), static_cast<qsizetype>(bytes.size()));
}

RadioUri uri(const char *text)
{
    return RadioUri::parse(QString::fromLatin1(text)).value();
}

/// Emulated dongles by index, each with the drones of the URIs that name it.
struct Bench
{
    explicit Bench(const std::vector<RadioUri> &uris, std::uint16_t bcd = 0x9955)
    {
        for (const RadioUri &u : uris) {
            auto &radio = radios[u.dongleIndex];
            if (!radio)
                radio = EmulatedCrazyradio::create(bcd, QStringLiteral("emulated Crazyradio %1").arg(u.dongleIndex));
            EmulatedCrazyradio::Drone d;
            d.address = u.address;
            d.channel = u.channel;
            d.rate = u.rate;
            droneOf.push_back({u.dongleIndex, radio->addDrone(d)});
        }
    }
    CrazyradioLink::TransportFactory factory()
    {
        return [this](int index) -> swarm::Result<std::unique_ptr<UsbTransport>> {
            opened.push_back(index);
            return radios.at(index)->transport();
        };
    }
    EmulatedCrazyradio &radio(int index) { return *radios.at(index); }

    std::map<int, std::shared_ptr<EmulatedCrazyradio>> radios;
    std::vector<std::pair<int, int>> droneOf; // link drone -> (dongle index, emulated drone)
    std::vector<int> opened;
};

std::unique_ptr<CrazyradioLink> makeLink(Bench &bench, const std::vector<RadioUri> &uris,
                                         CrazyradioLinkSettings settings = {})
{
    auto link = CrazyradioLink::create(uris, bench.factory(), settings);
    if (!link)
        qWarning() << link.error().toString();
    return link ? std::move(link).value() : nullptr;
}

/// Polls until `count` replies came (or 2 s passed).
std::vector<LinkReply> collect(CrazyradioLink &link, std::size_t count)
{
    std::vector<LinkReply> replies;
    QElapsedTimer timer;
    timer.start();
    while (replies.size() < count && timer.elapsed() < 2000) {
        LinkReply r;
        while (link.poll(r))
            replies.push_back(r);
        std::this_thread::sleep_for(1ms);
    }
    return replies;
}

const std::vector<RadioUri> kThreeOnOne{uri("radio://0/80/2M/E7E7E7E701"), uri("radio://0/80/2M/E7E7E7E702"),
                                        uri("radio://0/80/2M/E7E7E7E703")};

} // namespace

class TestCrazyradioLink : public QObject
{
    Q_OBJECT

private slots:
    void urisPickDongles()
    {
        const std::vector<RadioUri> uris{uri("radio://0/80/2M/E7E7E7E701"), uri("radio://1/90/1M/E7E7E7E703"),
                                         uri("radio://0/80/2M/E7E7E7E702")};
        Bench bench(uris);
        auto link = makeLink(bench, uris);
        QVERIFY(link);
        QCOMPARE(link->droneCount(), std::size_t(3));
        QCOMPARE(link->dongleCount(), std::size_t(2));
        QCOMPARE(bench.opened, (std::vector<int>{0, 1}));
        QCOMPARE(bench.radio(0).channel(), 80);
        QCOMPARE(bench.radio(0).rate(), DataRate::Rate2M);
        QCOMPARE(bench.radio(1).channel(), 90);
        QCOMPARE(bench.radio(1).rate(), DataRate::Rate1M);
        QCOMPARE(bench.radio(1).address(), (RadioAddress{0xE7, 0xE7, 0xE7, 0xE7, 0x03}));
        QVERIFY(bench.radio(0).ackEnabled());
    }

    void createRefuses_data()
    {
        QTest::addColumn<QStringList>("uris");
        QTest::addColumn<int>("arc");
        QTest::addColumn<QStringList>("mentions");
        QTest::newRow("two channels on one dongle")
            << QStringList{QStringLiteral("radio://0/80/2M/E7E7E7E701"), QStringLiteral("radio://0/90/2M/E7E7E7E702")} << 3
            << QStringList{QStringLiteral("radio://0/90/2M/E7E7E7E702"), QStringLiteral("share")};
        QTest::newRow("two rates on one dongle")
            << QStringList{QStringLiteral("radio://0/80/2M/E7E7E7E701"), QStringLiteral("radio://0/80/1M/E7E7E7E702")} << 3
            << QStringList{QStringLiteral("radio://0/80/1M/E7E7E7E702"), QStringLiteral("data rate")};
        QTest::newRow("one address twice")
            << QStringList{QStringLiteral("radio://0/80/2M/E7E7E7E701"), QStringLiteral("radio://0/80/2M/E7E7E7E701")} << 3
            << QStringList{QStringLiteral("same address as drone 0")};
        QTest::newRow("channel 126 in the URI")
            << QStringList{QStringLiteral("radio://0/126/2M/E7E7E7E701")} << 3
            << QStringList{QStringLiteral("radio://0/126/2M/E7E7E7E701"), QStringLiteral("channel 126"), QStringLiteral("0-125")};
        QTest::newRow("ARC 16 in the settings")
            << QStringList{QStringLiteral("radio://0/80/2M/E7E7E7E701")} << 16
            << QStringList{QStringLiteral("emulated Crazyradio 0"), QStringLiteral("retry count 16")};
    }
    void createRefuses()
    {
        QFETCH(QStringList, uris);
        QFETCH(int, arc);
        QFETCH(QStringList, mentions);
        std::vector<RadioUri> parsed;
        for (const QString &u : uris) {
            // RadioUri itself refuses channel 126, so build that one by hand.
            auto p = RadioUri::parse(u);
            if (p) {
                parsed.push_back(p.value());
            } else {
                RadioUri r = uri("radio://0/80/2M/E7E7E7E701");
                r.channel = 126;
                parsed.push_back(r);
            }
        }
        Bench bench(parsed);
        CrazyradioLinkSettings settings;
        settings.radio.arc = arc;
        auto link = CrazyradioLink::create(parsed, bench.factory(), settings);
        QVERIFY(!link.ok());
        const QString message = link.error().toString();
        for (const QString &m : mentions)
            QVERIFY2(message.contains(m), qPrintable(message + QStringLiteral(" lacks ") + m));
    }

    void factoryErrorIsPassedOn()
    {
        const std::vector<RadioUri> uris{uri("radio://2/80/2M/E7E7E7E701")};
        auto link = CrazyradioLink::create(uris, [](int index) -> swarm::Result<std::unique_ptr<UsbTransport>> {
            return swarm::makeError(QStringLiteral("dongle %1").arg(index), QStringLiteral("only 0 Crazyradio(s) found"));
        });
        QVERIFY(!link.ok());
        QCOMPARE(link.error().toString(), QStringLiteral("dongle 2: only 0 Crazyradio(s) found"));
    }

    void setpointGoesOutByteIdentical()
    {
        const std::vector<RadioUri> uris{uri("radio://0/80/2M/E7E7E7E701")};
        Bench bench(uris);
        auto link = makeLink(bench, uris);
        QVERIFY(link);
        crtp::RpytSetpoint setpoint;
        setpoint.thrust = 30000;
        const crtp::Packet packet = crtp::encode(crtp::UplinkMessage{setpoint});
        QCOMPARE(toBytes(packet.bytes()), hex("3C 00 00 00 00 00 00 00 00 00 00 00 00 30 75")); // RPYT thrust 30000
        bench.radio(0).clearRecords();
        link->start();
        QVERIFY(link->send(0, packet));
        const auto replies = collect(*link, 1);
        QVERIFY(link->stop(1s));
        QCOMPARE(replies.size(), std::size_t(1));
        QVERIFY(replies[0].acked);
        QCOMPARE(replies[0].drone, 0);
        QVERIFY(replies[0].hasPayload && replies[0].payload.isNull()); // the nRF's empty ack F3
        QVERIFY(replies[0].receivedAt >= replies[0].sentAt);
        const auto sent = bench.radio(0).transmissions();
        QCOMPARE(sent.size(), std::size_t(1));
        QCOMPARE(sent[0].bytes, toBytes(packet.bytes()));
        QCOMPARE(sent[0].address, (RadioAddress{0xE7, 0xE7, 0xE7, 0xE7, 0x01}));
        QCOMPARE(sent[0].channel, 80);
        QVERIFY(sent[0].ack);
        QCOMPARE(bench.radio(0).controls().size(), std::size_t(0)); // already on its address
    }

    void statisticsFromAcks_data()
    {
        QTest::addColumn<int>("retries");
        QTest::addColumn<bool>("dropAcks");
        QTest::addColumn<double>("quality");
        QTest::addColumn<double>("ackRate");
        QTest::newRow("clean") << 0 << false << 100.0 << 1.0;
        QTest::newRow("2 retries each") << 2 << false << 80.0 << 1.0;
        QTest::newRow("3 retries each (ARC 3)") << 3 << false << 70.0 << 1.0;
        QTest::newRow("acks lost") << 0 << true << 100.0 << 0.0; // lost packets do not enter quality
    }
    void statisticsFromAcks()
    {
        QFETCH(int, retries);
        QFETCH(bool, dropAcks);
        QFETCH(double, quality);
        QFETCH(double, ackRate);
        const std::vector<RadioUri> uris{uri("radio://0/80/2M/E7E7E7E701")};
        Bench bench(uris);
        bench.radio(0).setRetries(0, retries);
        bench.radio(0).setDropAcks(0, dropAcks);
        auto link = makeLink(bench, uris);
        QVERIFY(link);
        link->start();
        constexpr int kPackets = 10;
        for (int i = 0; i < kPackets; ++i) {
            QVERIFY(link->send(0, crtp::Packet()));
            const auto replies = collect(*link, 1); // one at a time: the queue holds 4
            QCOMPARE(replies.size(), std::size_t(1));
            QCOMPARE(replies[0].acked, !dropAcks);
            QCOMPARE(replies[0].retries, dropAcks ? 3 : retries);
        }
        QVERIFY(link->stop(1s));
        const LinkStatistics &stats = link->statistics(0);
        QCOMPARE(stats.sent(), std::uint64_t(kPackets));
        QCOMPARE(stats.acked(), std::uint64_t(dropAcks ? 0 : kPackets));
        QCOMPARE(stats.lost(), std::uint64_t(dropAcks ? kPackets : 0));
        QCOMPARE(stats.consecutiveLost(), dropAcks ? kPackets : 0);
        QCOMPARE(stats.linkQuality(), quality);
        QCOMPARE(stats.ackRate(), ackRate);
        QCOMPARE(link->usbErrors(0), std::uint64_t(0));
    }

    void roundRobinsOneDongle()
    {
        Bench bench(kThreeOnOne);
        auto link = makeLink(bench, kThreeOnOne);
        QVERIFY(link);
        bench.radio(0).clearRecords();
        // Queue three per drone, drone by drone, before the radio thread runs.
        for (int drone = 0; drone < 3; ++drone)
            for (int k = 0; k < 3; ++k)
                QVERIFY(link->send(drone, crtp::Packet()));
        link->start();
        const auto replies = collect(*link, 9);
        QVERIFY(link->stop(1s));
        QCOMPARE(replies.size(), std::size_t(9));
        QStringList order;
        for (const auto &t : bench.radio(0).transmissions())
            order << QString::number(t.address[4]);
        QCOMPARE(order.join(QLatin1Char(' ')), QStringLiteral("1 2 3 1 2 3 1 2 3"));
        for (std::size_t i = 0; i < replies.size(); ++i) {
            QCOMPARE(replies[i].drone, int(i % 3));
            QVERIFY(replies[i].acked);
        }
        // Eight address switches (the first packet goes to the configured address), nothing else.
        const auto controls = bench.radio(0).controls();
        QCOMPARE(controls.size(), std::size_t(8));
        for (const auto &c : controls)
            QCOMPARE(c.setup.left(2), hex("40 02"));
        for (int drone = 0; drone < 3; ++drone)
            QCOMPARE(link->statistics(drone).acked(), std::uint64_t(3));
    }

    void broadcastGoesFirstAndReachesAll()
    {
        Bench bench(kThreeOnOne);
        auto link = makeLink(bench, kThreeOnOne);
        QVERIFY(link);
        bench.radio(0).clearRecords();
        QVERIFY(link->send(0, crtp::Packet()));
        const crtp::Packet stop = crtp::encode(crtp::UplinkMessage{crtp::StopSetpoint{}});
        QVERIFY(link->broadcast(stop));
        link->start();
        const auto replies = collect(*link, 1);
        QVERIFY(link->stop(1s));
        QCOMPARE(replies.size(), std::size_t(1));
        QCOMPARE(link->broadcastsSent(0), std::uint64_t(1));
        const auto sent = bench.radio(0).transmissions();
        QCOMPARE(sent.size(), std::size_t(2));
        QCOMPARE(sent[0].address, kBroadcastAddress);
        QVERIFY(!sent[0].ack);
        QCOMPARE(sent[0].bytes, hex("7C 00")); // generic stop
        QCOMPARE(sent[1].address, (RadioAddress{0xE7, 0xE7, 0xE7, 0xE7, 0x01}));
        QVERIFY(sent[1].ack);
        for (int d = 0; d < 3; ++d)
            QVERIFY(!bench.radio(0).received(d).empty());
        QCOMPARE(link->statistics(0).acked(), std::uint64_t(1));
    }

    void fullQueueRefusesAndCounts()
    {
        const std::vector<RadioUri> uris{uri("radio://0/80/2M/E7E7E7E701")};
        Bench bench(uris);
        CrazyradioLinkSettings settings;
        settings.queueCapacity = 4;
        auto link = makeLink(bench, uris, settings);
        QVERIFY(link);
        for (int i = 0; i < 4; ++i)
            QVERIFY(link->send(0, crtp::Packet()));
        QVERIFY(!link->send(0, crtp::Packet()));
        QCOMPARE(link->statistics(0).sent(), std::uint64_t(4));
        QCOMPARE(link->statistics(0).queueFull(), std::uint64_t(1));
    }

    void usbErrorsCountAsLoss()
    {
        const std::vector<RadioUri> uris{uri("radio://0/80/2M/E7E7E7E701")};
        Bench bench(uris);
        auto link = makeLink(bench, uris);
        QVERIFY(link);
        bench.radio(0).failTransfers(2, "LIBUSB_ERROR_IO");
        link->start();
        for (int i = 0; i < 3; ++i)
            QVERIFY(link->send(0, crtp::Packet()));
        const auto replies = collect(*link, 3);
        QVERIFY(link->stop(1s));
        QCOMPARE(replies.size(), std::size_t(3));
        QCOMPARE(link->usbErrors(0), std::uint64_t(2));
        QCOMPARE(link->statistics(0).lost(), std::uint64_t(2));
        QCOMPARE(link->statistics(0).acked(), std::uint64_t(1));
    }

    void stopIsBounded_data()
    {
        QTest::addColumn<int>("inDelayMs");  // how long each bulk IN takes
        QTest::addColumn<int>("inTimeoutMs");
        QTest::addColumn<int>("stopTimeoutMs");
        QTest::addColumn<bool>("joined");
        QTest::newRow("mid-exchange, joins") << 50 << 200 << 1000 << true;
        QTest::newRow("stuck longer than the stop timeout, detaches") << 400 << 1000 << 50 << false;
    }
    void stopIsBounded()
    {
        QFETCH(int, inDelayMs);
        QFETCH(int, inTimeoutMs);
        QFETCH(int, stopTimeoutMs);
        QFETCH(bool, joined);
        Bench bench(kThreeOnOne);
        bench.radio(0).setInDelay(std::chrono::milliseconds(inDelayMs));
        CrazyradioLinkSettings settings;
        settings.timeouts.bulkIn = std::chrono::milliseconds(inTimeoutMs);
        auto link = makeLink(bench, kThreeOnOne, settings);
        QVERIFY(link);
        for (int drone = 0; drone < 3; ++drone)
            for (int k = 0; k < 4; ++k)
                QVERIFY(link->send(drone, crtp::Packet()));
        link->start();
        QTRY_VERIFY_WITH_TIMEOUT(bench.radio(0).bulkInCount() >= 1, 1000); // inside an exchange
        QElapsedTimer timer;
        timer.start();
        const bool stopped = link->stop(std::chrono::milliseconds(stopTimeoutMs));
        const qint64 elapsed = timer.elapsed();
        qInfo("stop(%d ms) with %d ms bulk IN: %s after %lld ms", stopTimeoutMs, inDelayMs,
              stopped ? "joined" : "detached", static_cast<long long>(elapsed));
        QCOMPARE(stopped, joined);
        // Bounded by the exchange in progress (or the stop timeout), never by the 12 queued.
        QVERIFY2(elapsed <= std::min(inDelayMs, stopTimeoutMs) + 100, qPrintable(QString::number(elapsed)));
        QVERIFY(bench.radio(0).bulkInCount() <= 2);
        QVERIFY(!link->send(0, crtp::Packet())); // refused after stop
        link.reset(); // a detached thread keeps its dongle and the emulation alive on its own
        if (!joined)
            std::this_thread::sleep_for(std::chrono::milliseconds(inDelayMs + 50)); // let it finish
    }
};

QTEST_GUILESS_MAIN(TestCrazyradioLink)
#include "tst_crazyradiolink.moc"

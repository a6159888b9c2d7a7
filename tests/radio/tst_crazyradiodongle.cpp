// CrazyradioDongle against the emulated dongle: the control requests configure() sends
// (crazyradio-firmware usb_radio_protocol.md, in cflib's order), range checks that send nothing,
// the ack exchange and its reply, per-address switching, broadcast mode and USB errors.

#include "EmulatedCrazyradio.h"

#include "radio/CrazyradioDongle.h"

#include <QTest>

using namespace swarm::radio;
using swarm::Result;
using swarm::Status;
using swarm::radio::test::EmulatedCrazyradio;

Q_DECLARE_METATYPE(swarm::radio::DongleSettings)

namespace {

QByteArray hex(const char *text)
{
    return QByteArray::fromHex(text);
}

std::span<const std::uint8_t> asBytes(const QByteArray &bytes)
{
    return {reinterpret_cast<const std::uint8_t *>(bytes.constData()), static_cast<std::size_t>(bytes.size())};
}

RadioAddress drone(std::uint8_t last)
{
    return {0xE7, 0xE7, 0xE7, 0xE7, last};
}

/// "SETUP|data" per control transfer, hex, for readable comparisons.
QStringList controlLog(const EmulatedCrazyradio &radio)
{
    QStringList log;
    for (const auto &c : radio.controls())
        log << QString::fromLatin1(c.setup.toHex(' ')) + (c.data.isEmpty() ? QString() : QStringLiteral("|") + QString::fromLatin1(c.data.toHex(' ')));
    return log;
}

struct Fixture
{
    explicit Fixture(std::uint16_t bcd = 0x9955) : radio(EmulatedCrazyradio::create(bcd)), dongle(radio->transport()) {}
    std::shared_ptr<EmulatedCrazyradio> radio;
    CrazyradioDongle dongle;
};

DongleSettings channel80(RadioAddress address = drone(0x01))
{
    DongleSettings s;
    s.channel = 80;
    s.address = address;
    return s;
}

} // namespace

class TestCrazyradioDongle : public QObject
{
    Q_OBJECT

private slots:
    void configureSendsTheRequests_data()
    {
        QTest::addColumn<DongleSettings>("settings");
        QTest::addColumn<QStringList>("expected");
        // cflib's init order: rate, channel, carrier off, address, power, ARC, ARD, ack (cflib
        // drivers/crazyradio.py).
        QTest::newRow("cflib defaults") << DongleSettings{} << QStringList{
            QStringLiteral("40 03 02 00 00 00 00 00"),
            QStringLiteral("40 01 02 00 00 00 00 00"),
            QStringLiteral("40 20 00 00 00 00 00 00"),
            QStringLiteral("40 02 00 00 00 00 05 00|e7 e7 e7 e7 e7"),
            QStringLiteral("40 04 03 00 00 00 00 00"),
            QStringLiteral("40 06 03 00 00 00 00 00"),
            QStringLiteral("40 05 a0 00 00 00 00 00"),
            QStringLiteral("40 10 01 00 00 00 00 00")};
        DongleSettings other;
        other.channel = 125;
        other.rate = DataRate::Rate1M;
        other.address = drone(0x0A);
        other.power = RadioPower::Minus6dBm;
        other.arc = 15;
        other.ardAckPayloadBytes = 0;
        other.ackEnabled = false;
        QTest::newRow("channel 125, 1M, E7E7E7E70A, -6 dBm, ARC 15, ARD 0 B, no ack") << other << QStringList{
            QStringLiteral("40 03 01 00 00 00 00 00"),
            QStringLiteral("40 01 7d 00 00 00 00 00"),
            QStringLiteral("40 20 00 00 00 00 00 00"),
            QStringLiteral("40 02 00 00 00 00 05 00|e7 e7 e7 e7 0a"),
            QStringLiteral("40 04 02 00 00 00 00 00"),
            QStringLiteral("40 06 0f 00 00 00 00 00"),
            QStringLiteral("40 05 80 00 00 00 00 00"),
            QStringLiteral("40 10 00 00 00 00 00 00")};
    }
    void configureSendsTheRequests()
    {
        QFETCH(DongleSettings, settings);
        QFETCH(QStringList, expected);
        Fixture f;
        const Status configured = f.dongle.configure(settings);
        QVERIFY2(configured.ok(), qPrintable(configured.ok() ? QString() : configured.error().toString()));
        QCOMPARE(controlLog(*f.radio), expected);
        // The emulated firmware took every value.
        QCOMPARE(f.radio->channel(), settings.channel);
        QCOMPARE(f.radio->rate(), settings.rate);
        QCOMPARE(f.radio->address(), settings.address);
        QCOMPARE(f.radio->power(), static_cast<int>(settings.power));
        QCOMPARE(f.radio->arc(), settings.arc);
        QCOMPARE(f.radio->ard(), 0x80 | settings.ardAckPayloadBytes);
        QCOMPARE(f.radio->ackEnabled(), settings.ackEnabled);
        QCOMPARE(f.dongle.controlTransfers(), std::uint64_t(8));
    }

    void configureRefusesOutOfRange_data()
    {
        QTest::addColumn<DongleSettings>("settings");
        QTest::addColumn<int>("bcdDevice");
        QTest::addColumn<QStringList>("mentions");
        DongleSettings s;
        s.channel = 126;
        QTest::newRow("channel 126") << s << 0x9955 << QStringList{QStringLiteral("channel 126"), QStringLiteral("0-125"), QStringLiteral("SET_RADIO_CHANNEL")};
        s.channel = -1;
        QTest::newRow("channel -1") << s << 0x9955 << QStringList{QStringLiteral("channel -1"), QStringLiteral("0-125")};
        s = {};
        s.rate = static_cast<DataRate>(3);
        QTest::newRow("data rate 3") << s << 0x9955 << QStringList{QStringLiteral("data rate 3"), QStringLiteral("SET_DATA_RATE")};
        s = {};
        s.rate = DataRate::Rate250K;
        QTest::newRow("250K on Crazyradio 2.0") << s << 0x0504 << QStringList{QStringLiteral("250K"), QStringLiteral("Crazyradio 2.0")};
        s = {};
        s.power = static_cast<RadioPower>(4);
        QTest::newRow("power 4") << s << 0x9955 << QStringList{QStringLiteral("power 4"), QStringLiteral("SET_RADIO_POWER")};
        s = {};
        s.arc = 16;
        QTest::newRow("ARC 16") << s << 0x9955 << QStringList{QStringLiteral("retry count 16"), QStringLiteral("0-15"), QStringLiteral("SET_RADIO_ARC")};
        s = {};
        s.ardAckPayloadBytes = 33;
        QTest::newRow("ARD 33 bytes") << s << 0x9955 << QStringList{QStringLiteral("ack payload size 33"), QStringLiteral("SET_RADIO_ARD")};
        QTest::newRow("firmware 0.2") << DongleSettings{} << 0x0002 << QStringList{QStringLiteral("0.2"), QStringLiteral("too old")};
    }
    void configureRefusesOutOfRange()
    {
        QFETCH(DongleSettings, settings);
        QFETCH(int, bcdDevice);
        QFETCH(QStringList, mentions);
        Fixture f(static_cast<std::uint16_t>(bcdDevice));
        const Status configured = f.dongle.configure(settings);
        QVERIFY(!configured.ok());
        const QString message = configured.error().toString();
        QVERIFY2(message.startsWith(QStringLiteral("emulated Crazyradio: ")), qPrintable(message));
        for (const QString &m : mentions)
            QVERIFY2(message.contains(m), qPrintable(message + QStringLiteral(" lacks ") + m));
        QVERIFY(f.radio->controls().empty()); // nothing half-configured
    }

    void exchange_data()
    {
        QTest::addColumn<int>("retries");
        QTest::addColumn<bool>("dropAcks");
        QTest::addColumn<int>("droneChannel");
        QTest::addColumn<QByteArray>("ackPayload");
        QTest::addColumn<bool>("acked");
        QTest::addColumn<int>("reportedRetries");
        QTest::newRow("idle ack 01 F3") << 0 << false << 80 << hex("F3") << true << 0;
        QTest::newRow("3 retries, console text") << 3 << false << 80 << hex("0C 68 69") << true << 3;
        QTest::newRow("ack lost: retries = ARC") << 0 << true << 80 << hex("F3") << false << 3;
        QTest::newRow("more retries than ARC") << 4 << false << 80 << hex("F3") << false << 3;
        QTest::newRow("drone on another channel") << 0 << false << 81 << hex("F3") << false << 3;
    }
    void exchange()
    {
        QFETCH(int, retries);
        QFETCH(bool, dropAcks);
        QFETCH(int, droneChannel);
        QFETCH(QByteArray, ackPayload);
        QFETCH(bool, acked);
        QFETCH(int, reportedRetries);
        Fixture f;
        EmulatedCrazyradio::Drone d;
        d.address = drone(0x01);
        d.channel = droneChannel;
        d.retries = retries;
        d.dropAcks = dropAcks;
        d.ackPayload = ackPayload;
        f.radio->addDrone(d);
        QVERIFY(f.dongle.configure(channel80()).ok());

        const QByteArray packet = hex("3C 00 00 00 00 00 00 00 00 00 00 00 00 30 75"); // RPYT, thrust 30000
        auto ack = f.dongle.sendPacket(asBytes(packet));
        QVERIFY2(ack.ok(), qPrintable(ack.ok() ? QString() : ack.error().toString()));
        QCOMPARE(ack->acked, acked);
        QCOMPARE(int(ack->retries), reportedRetries);
        QCOMPARE(ack->hasPayload, acked);
        if (acked) {
            const auto bytes = ack->payload.bytes();
            QCOMPARE(QByteArray(reinterpret_cast<const char *>(bytes.data()), qsizetype(bytes.size())), ackPayload);
            QVERIFY(ack->powerDetector);
        }
        const auto sent = f.radio->transmissions();
        QCOMPARE(sent.size(), std::size_t(1));
        QCOMPARE(sent[0].bytes, packet);
        QCOMPARE(f.radio->bulkInCount(), 1);
    }

    void payloadLengthChecked_data()
    {
        QTest::addColumn<int>("length");
        QTest::newRow("empty") << 0;
        QTest::newRow("33 bytes") << 33;
    }
    void payloadLengthChecked()
    {
        QFETCH(int, length);
        Fixture f;
        QVERIFY(f.dongle.configure(channel80()).ok());
        const QByteArray packet(length, '\x01');
        auto ack = f.dongle.sendPacket(asBytes(packet));
        QVERIFY(!ack.ok());
        QVERIFY2(ack.error().what.contains(QStringLiteral("%1 bytes, expected 1-32").arg(length)), qPrintable(ack.error().toString()));
        QVERIFY(f.radio->transmissions().empty());
    }

    void switchesOnlyWhatChanges()
    {
        Fixture f;
        QVERIFY(f.dongle.configure(channel80()).ok());
        f.radio->clearRecords();
        const QByteArray ping = hex("FF");
        QVERIFY(f.dongle.sendPacketTo(drone(0x01), asBytes(ping)).ok());
        QVERIFY(f.dongle.sendPacketTo(drone(0x01), asBytes(ping)).ok());
        QCOMPARE(controlLog(*f.radio), QStringList()); // already on 01
        QVERIFY(f.dongle.sendPacketTo(drone(0x02), asBytes(ping)).ok());
        QCOMPARE(controlLog(*f.radio), QStringList{QStringLiteral("40 02 00 00 00 00 05 00|e7 e7 e7 e7 02")});
        const auto sent = f.radio->transmissions();
        QCOMPARE(sent.size(), std::size_t(3));
        QCOMPARE(sent[2].address, drone(0x02));
    }

    void broadcastMode()
    {
        Fixture f;
        EmulatedCrazyradio::Drone a, b;
        a.address = drone(0x01);
        b.address = drone(0x02);
        const int ia = f.radio->addDrone(a);
        const int ib = f.radio->addDrone(b);
        QVERIFY(f.dongle.configure(channel80()).ok());
        f.radio->clearRecords();

        const QByteArray packed = hex("6E 01 E8 03 D0 07 B8 0B"); // packed position, drone 1
        const Status sent = f.dongle.broadcast(asBytes(packed));
        QVERIFY2(sent.ok(), qPrintable(sent.ok() ? QString() : sent.error().toString()));
        // crazyflie_cpp's broadcaster: broadcast address, ARC 0, acks off; then one OUT, no IN.
        QCOMPARE(controlLog(*f.radio), (QStringList{QStringLiteral("40 02 00 00 00 00 05 00|ff e7 e7 e7 e7"),
                                                    QStringLiteral("40 06 00 00 00 00 00 00"),
                                                    QStringLiteral("40 10 00 00 00 00 00 00")}));
        QCOMPARE(f.radio->bulkInCount(), 0);
        QCOMPARE(f.radio->received(ia), std::vector<QByteArray>{packed});
        QCOMPARE(f.radio->received(ib), std::vector<QByteArray>{packed});
        QVERIFY(!f.radio->transmissions().at(0).ack);

        // A second broadcast costs no control transfer; unicast restores address, ARC and acks.
        f.radio->clearRecords();
        QVERIFY(f.dongle.broadcast(asBytes(packed)).ok());
        QCOMPARE(controlLog(*f.radio), QStringList());
        auto ack = f.dongle.sendPacketTo(drone(0x02), asBytes(hex("FF")));
        QVERIFY(ack.ok() && ack->acked);
        QCOMPARE(controlLog(*f.radio), (QStringList{QStringLiteral("40 02 00 00 00 00 05 00|e7 e7 e7 e7 02"),
                                                    QStringLiteral("40 06 03 00 00 00 00 00"),
                                                    QStringLiteral("40 10 01 00 00 00 00 00")}));
    }

    void broadcastNeedsFirmware9954()
    {
        Fixture f(0x0053);
        QVERIFY(f.dongle.configure(channel80()).ok());
        const Status sent = f.dongle.broadcast(asBytes(hex("FF")));
        QVERIFY(!sent.ok());
        QVERIFY2(sent.error().what.contains(QStringLiteral("99.54")), qPrintable(sent.error().toString()));
    }

    void firmwareBelow04KeepsDefaults()
    {
        // cflib sets only rate, channel and address below 0.4 (cflib drivers/crazyradio.py); acks
        // stay on, ARC at 3.
        Fixture f(0x0003);
        EmulatedCrazyradio::Drone d;
        d.address = drone(0x01);
        d.dropAcks = true;
        f.radio->addDrone(d);
        QVERIFY(f.dongle.configure(channel80()).ok());
        QCOMPARE(controlLog(*f.radio), (QStringList{QStringLiteral("40 03 02 00 00 00 00 00"),
                                                    QStringLiteral("40 01 50 00 00 00 00 00"),
                                                    QStringLiteral("40 02 00 00 00 00 05 00|e7 e7 e7 e7 01")}));
        auto ack = f.dongle.sendPacket(asBytes(hex("FF")));
        QVERIFY(ack.ok());
        QVERIFY(!ack->acked);
        QCOMPARE(int(ack->retries), 3);
    }

    void sendPacketNeedsAcks()
    {
        Fixture f;
        DongleSettings s = channel80();
        s.ackEnabled = false;
        QVERIFY(f.dongle.configure(s).ok());
        auto ack = f.dongle.sendPacket(asBytes(hex("FF")));
        QVERIFY(!ack.ok());
        QVERIFY(ack.error().what.contains(QStringLiteral("acks are off")));
        QCOMPARE(f.radio->bulkInCount(), 0);
    }

    void usbErrorsNameTheDevice_data()
    {
        QTest::addColumn<int>("failAfter"); // transfers that succeed first (1 OUT, then the IN)
        QTest::addColumn<QString>("transfer");
        QTest::newRow("bulk OUT") << 0 << QStringLiteral("bulk OUT 0x01: LIBUSB_ERROR_NO_DEVICE");
        QTest::newRow("bulk IN") << 1 << QStringLiteral("bulk IN 0x81: LIBUSB_ERROR_NO_DEVICE");
    }
    void usbErrorsNameTheDevice()
    {
        QFETCH(int, failAfter);
        QFETCH(QString, transfer);
        Fixture f;
        QVERIFY(f.dongle.configure(channel80()).ok());
        f.radio->failTransfers(1, "LIBUSB_ERROR_NO_DEVICE", failAfter);
        auto ack = f.dongle.sendPacket(asBytes(hex("FF")));
        QVERIFY(!ack.ok());
        QCOMPARE(ack.error().toString(), QStringLiteral("emulated Crazyradio: ") + transfer);
    }

    void unansweredInTimesOut()
    {
        // Acks on, but the dongle's IN reply never comes in time: an error, not a silent loss.
        Fixture f;
        QVERIFY(f.dongle.configure(channel80()).ok());
        f.radio->setInDelay(std::chrono::milliseconds(1000));
        auto ack = f.dongle.sendPacket(asBytes(hex("FF")));
        QVERIFY(!ack.ok());
        QVERIFY2(ack.error().what.contains(QStringLiteral("LIBUSB_ERROR_TIMEOUT")), qPrintable(ack.error().toString()));
    }
};

QTEST_GUILESS_MAIN(TestCrazyradioDongle)
#include "tst_crazyradiodongle.moc"

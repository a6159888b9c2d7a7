// Crazyradio PA USB protocol: vendor SETUP packets and the bulk IN ack reply, from the
// layouts of crazyradio-firmware docs/functional-areas/usb_radio_protocol.md.

#include "radio/CrazyradioProtocol.h"
#include "radio/CrtpMessages.h"

#include <QByteArray>
#include <QTest>

using namespace swarm::radio;
using namespace std::chrono_literals;

Q_DECLARE_METATYPE(swarm::radio::UsbSetup)
Q_DECLARE_METATYPE(swarm::radio::RadioAck)

namespace {

QByteArray toByteArray(std::span<const std::uint8_t> bytes)
{
    return QByteArray(reinterpret_cast<const char *>(bytes.data()), static_cast<qsizetype>(bytes.size()));
}

std::span<const std::uint8_t> asBytes(const QByteArray &bytes)
{
    return {reinterpret_cast<const std::uint8_t *>(bytes.constData()), static_cast<std::size_t>(bytes.size())};
}

QByteArray hex(const char *text)
{
    return QByteArray::fromHex(text);
}

RadioAck ack(int retries, bool powerDetector, const char *payloadHex)
{
    RadioAck a;
    a.acked = true;
    a.retries = static_cast<std::uint8_t>(retries);
    a.powerDetector = powerDetector;
    const QByteArray payload = hex(payloadHex);
    if (!payload.isEmpty()) {
        a.hasPayload = true;
        a.payload = swarm::crtp::Packet::fromBytes(asBytes(payload)).value();
    }
    return a;
}

} // namespace

class TestCrazyradioProtocol : public QObject
{
    Q_OBJECT

private slots:
    void usbIdentity()
    {
        QCOMPARE(kCrazyradioVendorId, std::uint16_t{0x1915});
        QCOMPARE(kCrazyradioProductId, std::uint16_t{0x7777});
        QCOMPARE(kCrazyradioBootloaderProductId, std::uint16_t{0x0101});
        QCOMPARE(kBulkOutEndpoint, std::uint8_t{0x01});
        QCOMPARE(kBulkInEndpoint, std::uint8_t{0x81});
    }

    void setupBytes_data()
    {
        QTest::addColumn<UsbSetup>("setup");
        QTest::addColumn<QByteArray>("bytes");
        QTest::newRow("v28 channel 80") << UsbSetup::setChannel(80).value() << hex("40 01 50 00 00 00 00 00");
        QTest::newRow("v28 2 Mbps") << UsbSetup::setDataRate(DataRate::Rate2M) << hex("40 03 02 00 00 00 00 00");
        QTest::newRow("v28 ARD 32 bytes") << UsbSetup::setArdForAckPayload(32).value() << hex("40 05 A0 00 00 00 00 00");
        QTest::newRow("v28 ARC 3") << UsbSetup::setArc(3).value() << hex("40 06 03 00 00 00 00 00");
        QTest::newRow("v28 ACK off") << UsbSetup::setAckEnable(false) << hex("40 10 00 00 00 00 00 00");
        // The rest follow usb_radio_protocol.md's request table.
        QTest::newRow("ACK on") << UsbSetup::setAckEnable(true) << hex("40 10 01 00 00 00 00 00");
        QTest::newRow("channel 0") << UsbSetup::setChannel(0).value() << hex("40 01 00 00 00 00 00 00");
        QTest::newRow("channel 125") << UsbSetup::setChannel(125).value() << hex("40 01 7D 00 00 00 00 00");
        QTest::newRow("250 kbps") << UsbSetup::setDataRate(DataRate::Rate250K) << hex("40 03 00 00 00 00 00 00");
        QTest::newRow("1 Mbps") << UsbSetup::setDataRate(DataRate::Rate1M) << hex("40 03 01 00 00 00 00 00");
        QTest::newRow("power 0 dBm") << UsbSetup::setPower(RadioPower::Plus0dBm) << hex("40 04 03 00 00 00 00 00");
        QTest::newRow("power -18 dBm") << UsbSetup::setPower(RadioPower::Minus18dBm) << hex("40 04 00 00 00 00 00 00");
        QTest::newRow("ARD 0-byte ack") << UsbSetup::setArdForAckPayload(0).value() << hex("40 05 80 00 00 00 00 00");
        QTest::newRow("ARD 250 us") << UsbSetup::setArdDelay(250us).value() << hex("40 05 00 00 00 00 00 00");
        QTest::newRow("ARD 4000 us") << UsbSetup::setArdDelay(4000us).value() << hex("40 05 0F 00 00 00 00 00");
        QTest::newRow("ARC 15") << UsbSetup::setArc(15).value() << hex("40 06 0F 00 00 00 00 00");
        QTest::newRow("carrier off") << UsbSetup::setContinuousCarrier(false) << hex("40 20 00 00 00 00 00 00");
    }

    void setupBytes()
    {
        QFETCH(UsbSetup, setup);
        QFETCH(QByteArray, bytes);
        QCOMPARE(toByteArray(setup.bytes()), bytes);
        QVERIFY(setup.dataStage().empty());
    }

    void setAddressHasDataStage()
    {
        const UsbSetup setup = UsbSetup::setAddress({0xE7, 0xE7, 0xE7, 0xE7, 0x01});
        QCOMPARE(toByteArray(setup.bytes()), hex("40 02 00 00 00 00 05 00"));
        QCOMPARE(toByteArray(setup.dataStage()), hex("E7 E7 E7 E7 01"));
        QCOMPARE(toByteArray(UsbSetup::setAddress(kBroadcastAddress).dataStage()), hex("FF E7 E7 E7 E7"));
    }

    void invalidSetupArguments_data()
    {
        QTest::addColumn<QString>("request");
        QTest::addColumn<int>("argument");
        QTest::addColumn<QString>("fragment");
        QTest::newRow("channel 126") << QStringLiteral("channel") << 126 << QStringLiteral("channel 126 is out of range 0-125");
        QTest::newRow("channel -1") << QStringLiteral("channel") << -1 << QStringLiteral("channel -1");
        QTest::newRow("ARC 16") << QStringLiteral("arc") << 16 << QStringLiteral("retry count 16");
        QTest::newRow("ARC -1") << QStringLiteral("arc") << -1 << QStringLiteral("retry count -1");
        QTest::newRow("ARD 33-byte ack") << QStringLiteral("ardPayload") << 33 << QStringLiteral("ack payload size 33");
        QTest::newRow("ARD 0 us") << QStringLiteral("ardDelayUs") << 0 << QStringLiteral("delay 0 us");
        QTest::newRow("ARD 300 us") << QStringLiteral("ardDelayUs") << 300 << QStringLiteral("delay 300 us");
        QTest::newRow("ARD 4250 us") << QStringLiteral("ardDelayUs") << 4250 << QStringLiteral("delay 4250 us");
    }

    void invalidSetupArguments()
    {
        QFETCH(QString, request);
        QFETCH(int, argument);
        QFETCH(QString, fragment);
        const auto setup = [&]() -> swarm::Result<UsbSetup> {
            if (request == QLatin1String("channel"))
                return UsbSetup::setChannel(argument);
            if (request == QLatin1String("arc"))
                return UsbSetup::setArc(argument);
            if (request == QLatin1String("ardPayload"))
                return UsbSetup::setArdForAckPayload(argument);
            return UsbSetup::setArdDelay(std::chrono::microseconds(argument));
        }();
        QVERIFY(!setup.ok());
        const QString text = setup.error().toString();
        QVERIFY2(text.contains(fragment), qPrintable(text));
        QVERIFY2(text.startsWith(QLatin1String("Crazyradio SET_RADIO_")), qPrintable(text));
    }

    void ackReplies_data()
    {
        QTest::addColumn<QByteArray>("reply");
        QTest::addColumn<RadioAck>("expected");
        QTest::newRow("v30 idle ack, down bit 0") << hex("01 F3") << ack(0, false, "F3");
        QTest::newRow("v30 idle ack, down bit 1") << hex("01 F7") << ack(0, false, "F7");
        QTest::newRow("v30 ack after 3 retries") << hex("31 F3") << ack(3, false, "F3");
        QTest::newRow("v30 no ack") << hex("00") << RadioAck{};
        QTest::newRow("power detector") << hex("03 F3") << ack(0, true, "F3");
        QTest::newRow("15 retries, strong") << hex("F3 F3") << ack(15, true, "F3");
        QTest::newRow("ack without payload") << hex("01") << ack(0, false, "");
        QTest::newRow("ack with log data") << hex("11 5E 01 45 23 01 CD CC 6C 40")
                                           << ack(1, false, "5E 01 45 23 01 CD CC 6C 40");
        QTest::newRow("ack with a full CRTP packet") << hex("01") + QByteArray(31, '\x2C')
                                                     << ack(0, false, QByteArray(31, '\x2C').toHex().constData());
    }

    void ackReplies()
    {
        QFETCH(QByteArray, reply);
        QFETCH(RadioAck, expected);
        const auto parsed = parseAckReply(asBytes(reply));
        QVERIFY2(parsed.ok(), qPrintable(parsed.ok() ? QString() : parsed.error().toString()));
        QCOMPARE(parsed->acked, expected.acked);
        QCOMPARE(parsed->retries, expected.retries);
        QCOMPARE(parsed->powerDetector, expected.powerDetector);
        QCOMPARE(parsed->hasPayload, expected.hasPayload);
        QVERIFY(*parsed == expected);
        QCOMPARE(toByteArray(buildAckReply(expected).bytes()), reply);
    }

    // The PA firmware reports neither retries nor the power detector when nothing acked
    // (crazyradio-firmware main.c).
    void unackedReplyIsBareZero()
    {
        RadioAck lost;
        lost.retries = 3;
        lost.powerDetector = true;
        QCOMPARE(toByteArray(buildAckReply(lost).bytes()), hex("00"));
    }

    // fuzz_crazyradio_ack: a status without the ack bit whose other bits are set (0x02 parsed as
    // "power detector", 0x30 as "3 retries") must say nothing but "not acked", as RadioAck
    // documents: those bits are not reported for a lost packet, and buildAckReply writes 0x00.
    void unackedStatusReportsNoRetriesNorPowerDetector_data()
    {
        QTest::addColumn<QByteArray>("reply");
        QTest::newRow("power detector bit, no ack") << hex("02");
        QTest::newRow("3 retries, no ack") << hex("30");
        QTest::newRow("every bit but the ack") << hex("FE");
    }

    void unackedStatusReportsNoRetriesNorPowerDetector()
    {
        QFETCH(QByteArray, reply);
        const auto parsed = parseAckReply(asBytes(reply));
        QVERIFY2(parsed.ok(), qPrintable(parsed.ok() ? QString() : parsed.error().toString()));
        QCOMPARE(parsed->acked, false);
        QCOMPARE(parsed->retries, std::uint8_t{0});
        QCOMPARE(parsed->powerDetector, false);
        QVERIFY(*parsed == RadioAck{});
    }

    void emptyAckPayloadDecodesAsNullPacket()
    {
        const auto parsed = parseAckReply(asBytes(hex("01 F7")));
        QVERIFY(parsed.ok());
        const auto message = swarm::crtp::decodeDownlink(parsed->payload);
        QVERIFY(message.ok());
        QVERIFY(std::holds_alternative<swarm::crtp::NullPacket>(*message));
    }

    void badReplies_data()
    {
        QTest::addColumn<QByteArray>("reply");
        QTest::addColumn<QString>("fragment");
        QTest::newRow("empty") << QByteArray() << QStringLiteral("has 0 bytes, expected 1..33");
        QTest::newRow("34 bytes") << QByteArray(34, '\x01') << QStringLiteral("has 34 bytes, expected 1..33");
        QTest::newRow("payload without ack") << hex("00 F3") << QStringLiteral("status 0x00 says no ack, yet a 1-byte payload follows");
        QTest::newRow("retries without ack, payload") << hex("30 F3") << QStringLiteral("status 0x30");
        QTest::newRow("32-byte radio payload") << QByteArray(33, '\x01') << QStringLiteral("ack payload has 32 bytes");
    }

    void badReplies()
    {
        QFETCH(QByteArray, reply);
        QFETCH(QString, fragment);
        const auto parsed = parseAckReply(asBytes(reply));
        QVERIFY(!parsed.ok());
        const QString text = parsed.error().toString();
        QVERIFY2(text.contains(fragment), qPrintable(text));
        QVERIFY2(text.startsWith(QLatin1String("Crazyradio IN reply")), qPrintable(text));
    }
};

QTEST_GUILESS_MAIN(TestCrazyradioProtocol)
#include "tst_crazyradioprotocol.moc"

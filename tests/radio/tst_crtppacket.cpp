// CRTP packet framing: header convention, null packet and raw-byte validation
// (firmware src/modules/interface/crtp.h, docs/functional-areas/crtp/crtp_link.md).

#include "radio/CrtpPacket.h"

#include <QByteArray>
#include <QTest>

#include <vector>

using swarm::crtp::Packet;
using swarm::crtp::Port;

namespace {

QByteArray toByteArray(std::span<const std::uint8_t> bytes)
{
    return QByteArray(reinterpret_cast<const char *>(bytes.data()), static_cast<qsizetype>(bytes.size()));
}

std::span<const std::uint8_t> asBytes(const QByteArray &bytes)
{
    return {reinterpret_cast<const std::uint8_t *>(bytes.constData()), static_cast<std::size_t>(bytes.size())};
}

} // namespace

class TestCrtpPacket : public QObject
{
    Q_OBJECT

private slots:
    void defaultIsNullPacket()
    {
        const Packet packet;
        QCOMPARE(toByteArray(packet.bytes()), QByteArray::fromHex("FF"));
        QVERIFY(packet.isNull());
        QCOMPARE(packet.port(), Port::LinkControl);
        QCOMPARE(packet.channel(), std::uint8_t{3});
        QVERIFY(packet.payload().empty());
    }

    void makeUsesCflibHeader_data()
    {
        QTest::addColumn<Port>("port");
        QTest::addColumn<int>("channel");
        QTest::addColumn<int>("header");
        QTest::newRow("commander 3:0") << Port::Commander << 0 << 0x3C;
        QTest::newRow("param misc 2:3") << Port::Param << 3 << 0x2F;
        QTest::newRow("log control 5:1") << Port::Log << 1 << 0x5D;
        QTest::newRow("localization 6:2") << Port::Localization << 2 << 0x6E;
        QTest::newRow("meta-command 7:1") << Port::GenericSetpoint << 1 << 0x7D;
        QTest::newRow("high level 8:0") << Port::HighLevelCommander << 0 << 0x8C;
        QTest::newRow("supervisor 9:1") << Port::Supervisor << 1 << 0x9D;
        QTest::newRow("platform 13:1") << Port::Platform << 1 << 0xDD;
        QTest::newRow("echo 15:0") << Port::LinkControl << 0 << 0xFC;
        QTest::newRow("null 15:3") << Port::LinkControl << 3 << 0xFF;
    }

    void makeUsesCflibHeader()
    {
        QFETCH(Port, port);
        QFETCH(int, channel);
        QFETCH(int, header);
        const std::vector<std::uint8_t> payload{0x01, 0x02, 0x03};
        const Packet packet = Packet::make(port, static_cast<std::uint8_t>(channel), payload);
        QCOMPARE(int{packet.header()}, header);
        QCOMPARE(packet.port(), port);
        QCOMPARE(int{packet.channel()}, channel);
        QCOMPARE(packet.size(), std::size_t{4});
        QCOMPARE(toByteArray(packet.payload()), QByteArray::fromHex("010203"));
    }

    void makeTakesFullPayload()
    {
        const std::vector<std::uint8_t> payload(swarm::crtp::kMaxPayload, 0xAB);
        const Packet packet = Packet::make(Port::Commander, 0, payload);
        QCOMPARE(packet.size(), swarm::crtp::kMaxPacket);
        QCOMPARE(toByteArray(packet.payload()), QByteArray(30, '\xAB'));
    }

    void fromBytesValidatesLength_data()
    {
        QTest::addColumn<int>("length");
        QTest::addColumn<bool>("accepted");
        QTest::newRow("empty") << 0 << false;
        QTest::newRow("header only") << 1 << true;
        QTest::newRow("maximum 31") << 31 << true;
        QTest::newRow("32 is a radio payload, not CRTP") << 32 << false;
        QTest::newRow("64") << 64 << false;
    }

    void fromBytesValidatesLength()
    {
        QFETCH(int, length);
        QFETCH(bool, accepted);
        const QByteArray bytes(length, '\x3C');
        const auto packet = Packet::fromBytes(asBytes(bytes));
        QCOMPARE(packet.ok(), accepted);
        if (accepted) {
            QCOMPARE(toByteArray(packet->bytes()), bytes);
        } else {
            const QString text = packet.error().toString();
            QVERIFY2(text.contains(QStringLiteral("has %1 bytes").arg(length)), qPrintable(text));
            QVERIFY2(text.contains(QStringLiteral("CRTP packet")), qPrintable(text));
        }
    }

    // Safelink toggles header bits 3..2, so the firmware's null test masks them (crtp.h).
    void nullTestIgnoresLinkBits_data()
    {
        QTest::addColumn<int>("header");
        QTest::addColumn<bool>("isNull");
        QTest::newRow("FF") << 0xFF << true;
        QTest::newRow("F3 empty ack") << 0xF3 << true;
        QTest::newRow("F7 empty ack, down bit") << 0xF7 << true;
        QTest::newRow("FB") << 0xFB << true;
        QTest::newRow("FC echo") << 0xFC << false;
        QTest::newRow("FE link channel 2") << 0xFE << false;
        QTest::newRow("3C commander") << 0x3C << false;
    }

    void nullTestIgnoresLinkBits()
    {
        QFETCH(int, header);
        QFETCH(bool, isNull);
        const QByteArray bytes(1, static_cast<char>(header));
        QCOMPARE(Packet::fromBytes(asBytes(bytes))->isNull(), isNull);
    }

    void equalityComparesBytes()
    {
        const std::vector<std::uint8_t> a{0x01, 0x02};
        const std::vector<std::uint8_t> b{0x01, 0x03};
        QVERIFY(Packet::make(Port::Log, 1, a) == Packet::make(Port::Log, 1, a));
        QVERIFY(!(Packet::make(Port::Log, 1, a) == Packet::make(Port::Log, 1, b)));
        QVERIFY(!(Packet::make(Port::Log, 1, a) == Packet::make(Port::Log, 2, a)));
        QVERIFY(!(Packet::make(Port::Log, 1, a) == Packet::make(Port::Log, 1, std::span(a).first(1))));
    }
};

QTEST_GUILESS_MAIN(TestCrtpPacket)
#include "tst_crtppacket.moc"

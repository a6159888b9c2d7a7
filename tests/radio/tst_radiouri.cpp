// cflib radio URIs (cflib crtp/radiodriver.py parse_uri): parts, defaults, padding, errors.

#include "radio/RadioUri.h"

#include <QTest>

using swarm::radio::DataRate;
using swarm::radio::RadioAddress;
using swarm::radio::RadioUri;

Q_DECLARE_METATYPE(swarm::radio::RadioUri)

namespace {

RadioUri uri(int index, int channel, DataRate rate, RadioAddress address)
{
    return RadioUri{.dongleIndex = index, .channel = channel, .rate = rate, .address = address};
}

constexpr RadioAddress kCf1{0xE7, 0xE7, 0xE7, 0xE7, 0x01};

} // namespace

class TestRadioUri : public QObject
{
    Q_OBJECT

private slots:
    void parse_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<RadioUri>("expected");
        QTest::newRow("Crazyswarm cf1") << QStringLiteral("radio://0/80/2M/E7E7E7E701")
                                        << uri(0, 80, DataRate::Rate2M, kCf1);
        QTest::newRow("factory default") << QStringLiteral("radio://0/80/2M/E7E7E7E7E7")
                                         << uri(0, 80, DataRate::Rate2M, swarm::radio::kDefaultAddress);
        QTest::newRow("cflib swarm tutorial, second dongle")
            << QStringLiteral("radio://1/20/1M/E7E7E7E70A")
            << uri(1, 20, DataRate::Rate1M, {0xE7, 0xE7, 0xE7, 0xE7, 0x0A});
        QTest::newRow("250K") << QStringLiteral("radio://0/125/250K/E7E7E7E701") << uri(0, 125, DataRate::Rate250K, kCf1);
        QTest::newRow("channel 0") << QStringLiteral("radio://0/0/2M/E7E7E7E701") << uri(0, 0, DataRate::Rate2M, kCf1);
        QTest::newRow("lower-case hex") << QStringLiteral("radio://0/80/2M/e7e7e7e701") << uri(0, 80, DataRate::Rate2M, kCf1);
        QTest::newRow("short address is left-padded") << QStringLiteral("radio://0/80/2M/1")
                                                      << uri(0, 80, DataRate::Rate2M, {0, 0, 0, 0, 0x01});
        QTest::newRow("8-digit address") << QStringLiteral("radio://0/80/2M/E7E7E701")
                                         << uri(0, 80, DataRate::Rate2M, {0x00, 0xE7, 0xE7, 0xE7, 0x01});
        QTest::newRow("index only: channel 2, 2M, E7x5")
            << QStringLiteral("radio://0") << uri(0, 2, DataRate::Rate2M, swarm::radio::kDefaultAddress);
        QTest::newRow("no rate or address") << QStringLiteral("radio://3/80")
                                            << uri(3, 80, DataRate::Rate2M, swarm::radio::kDefaultAddress);
        QTest::newRow("no address") << QStringLiteral("radio://0/80/1M")
                                    << uri(0, 80, DataRate::Rate1M, swarm::radio::kDefaultAddress);
        QTest::newRow("broadcast address") << QStringLiteral("radio://0/80/2M/FFE7E7E7E7")
                                           << uri(0, 80, DataRate::Rate2M, swarm::radio::kBroadcastAddress);
    }

    void parse()
    {
        QFETCH(QString, text);
        QFETCH(RadioUri, expected);
        const auto parsed = RadioUri::parse(text);
        QVERIFY2(parsed.ok(), qPrintable(parsed.ok() ? QString() : parsed.error().toString()));
        QCOMPARE(parsed->dongleIndex, expected.dongleIndex);
        QCOMPARE(parsed->channel, expected.channel);
        QCOMPARE(parsed->rate, expected.rate);
        QVERIFY(parsed->address == expected.address);
        // The full form always parses back to the same URI.
        QVERIFY(RadioUri::parse(parsed->toString()).value() == *parsed);
    }

    void toStringIsFullUpperCaseForm_data()
    {
        QTest::addColumn<RadioUri>("value");
        QTest::addColumn<QString>("text");
        QTest::newRow("cf1") << uri(0, 80, DataRate::Rate2M, kCf1) << QStringLiteral("radio://0/80/2M/E7E7E7E701");
        QTest::newRow("defaults") << RadioUri{} << QStringLiteral("radio://0/2/2M/E7E7E7E7E7");
        QTest::newRow("250K padded") << uri(2, 7, DataRate::Rate250K, {0, 0, 0, 0, 0x0A})
                                     << QStringLiteral("radio://2/7/250K/000000000A");
        QTest::newRow("1M") << uri(0, 100, DataRate::Rate1M, {0xAB, 0xCD, 0xEF, 0x01, 0x23})
                            << QStringLiteral("radio://0/100/1M/ABCDEF0123");
    }

    void toStringIsFullUpperCaseForm()
    {
        QFETCH(RadioUri, value);
        QFETCH(QString, text);
        QCOMPARE(value.toString(), text);
    }

    // The packed-broadcast id is the last address byte (firmware crtp_localization_service.c locSrvInit).
    void lastAddressByte()
    {
        QCOMPARE(RadioUri::parse(QStringLiteral("radio://0/80/2M/E7E7E7E70A"))->lastAddressByte(), std::uint8_t{0x0A});
        QCOMPARE(RadioUri{}.lastAddressByte(), std::uint8_t{0xE7});
    }

    void errors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("fragment");
        QTest::newRow("usb scheme") << QStringLiteral("usb://0") << QStringLiteral("scheme 'usb' is unknown");
        QTest::newRow("no scheme") << QStringLiteral("0/80/2M") << QStringLiteral("has no scheme");
        QTest::newRow("empty") << QString() << QStringLiteral("has no scheme");
        QTest::newRow("single slash") << QStringLiteral("radio:/0/80") << QStringLiteral("has no scheme");
        QTest::newRow("channel 126") << QStringLiteral("radio://0/126/2M/E7E7E7E701")
                                     << QStringLiteral("channel 126 is out of range 0-125");
        QTest::newRow("negative channel") << QStringLiteral("radio://0/-1/2M") << QStringLiteral("channel '-1'");
        QTest::newRow("empty channel") << QStringLiteral("radio://0//2M") << QStringLiteral("channel ''");
        QTest::newRow("huge channel") << QStringLiteral("radio://0/99999999999") << QStringLiteral("channel '99999999999'");
        QTest::newRow("unknown rate") << QStringLiteral("radio://0/80/3M/E7E7E7E701") << QStringLiteral("data rate '3M'");
        QTest::newRow("lower-case rate") << QStringLiteral("radio://0/80/2m") << QStringLiteral("data rate '2m'");
        QTest::newRow("address bad hex") << QStringLiteral("radio://0/80/2M/E7E7E7E7G1")
                                         << QStringLiteral("address 'E7E7E7E7G1' is not 1-10 hex digits");
        QTest::newRow("address too long") << QStringLiteral("radio://0/80/2M/E7E7E7E7E701") << QStringLiteral("address 'E7E7E7E7E701'");
        QTest::newRow("empty address") << QStringLiteral("radio://0/80/2M/") << QStringLiteral("address ''");
        QTest::newRow("trailing part") << QStringLiteral("radio://0/80/2M/E7E7E7E701/x") << QStringLiteral("has 5 parts");
        QTest::newRow("dongle wildcard") << QStringLiteral("radio://*/80/2M/E7E7E7E701") << QStringLiteral("dongle index '*'");
        QTest::newRow("dongle serial") << QStringLiteral("radio://a1b2/80") << QStringLiteral("dongle index 'a1b2'");
        QTest::newRow("nothing after scheme") << QStringLiteral("radio://") << QStringLiteral("dongle index ''");
        QTest::newRow("query") << QStringLiteral("radio://0/80/2M/E7E7E7E701?rate_limit=100")
                               << QStringLiteral("query '?rate_limit=100' is not supported");
    }

    void errors()
    {
        QFETCH(QString, text);
        QFETCH(QString, fragment);
        const auto parsed = RadioUri::parse(text);
        QVERIFY(!parsed.ok());
        const QString message = parsed.error().toString();
        QVERIFY2(message.contains(fragment), qPrintable(message));
        QCOMPARE(parsed.error().where, QStringLiteral("radio URI '%1'").arg(text));
    }
};

QTEST_GUILESS_MAIN(TestRadioUri)
#include "tst_radiouri.moc"

// core/mocap/NatNetSettings::validate: each bad setting gets an error that names it.

#include "mocap/NatNetSettings.h"

#include <QTest>

#include <functional>

using namespace swarm::mocap;

using Edit = std::function<void(NatNetSettings &)>;
Q_DECLARE_METATYPE(Edit)

class TestNatNetSettings : public QObject
{
    Q_OBJECT

private slots:
    void defaultsMatchMotive()
    {
        const NatNetSettings s;
        QCOMPARE(s.commandPort, std::uint16_t{1510}); // NATNET_DEFAULT_PORT_COMMAND
        QCOMPARE(s.dataPort, std::uint16_t{1511});
        QCOMPARE(s.multicastGroup, QStringLiteral("239.255.42.99"));
        QVERIFY(s.transport == NatNetTransport::Multicast);
        QVERIFY(s.validate().ok());
    }

    void validate_data()
    {
        QTest::addColumn<Edit>("edit");
        QTest::addColumn<QString>("expected"); // empty = valid
        QTest::newRow("unicast, ephemeral data port") << Edit([](NatNetSettings &s) { s.transport = NatNetTransport::Unicast; s.dataPort = 0; }) << QString();
        QTest::newRow("host name") << Edit([](NatNetSettings &s) { s.serverAddress = QStringLiteral("motive.lab"); }) << QString();
        QTest::newRow("local interface") << Edit([](NatNetSettings &s) { s.localAddress = QStringLiteral("192.168.1.20"); }) << QString();
        QTest::newRow("empty server") << Edit([](NatNetSettings &s) { s.serverAddress = QStringLiteral("  "); }) << QStringLiteral("server address: empty");
        QTest::newRow("bad local interface") << Edit([](NatNetSettings &s) { s.localAddress = QStringLiteral("eth0"); })
                                             << QStringLiteral("local interface address: expected this machine's IPv4 address");
        QTest::newRow("command port 0") << Edit([](NatNetSettings &s) { s.commandPort = 0; }) << QStringLiteral("command port: expected 1-65535");
        QTest::newRow("multicast, data port 0") << Edit([](NatNetSettings &s) { s.dataPort = 0; }) << QStringLiteral("data port: multicast needs");
        QTest::newRow("group not multicast") << Edit([](NatNetSettings &s) { s.multicastGroup = QStringLiteral("192.168.0.1"); })
                                             << QStringLiteral("multicast group: 192.168.0.1 is not a multicast address");
        QTest::newRow("group garbage") << Edit([](NatNetSettings &s) { s.multicastGroup = QStringLiteral("239.255.42"); })
                                       << QStringLiteral("multicast group: expected an IPv4 address");
        QTest::newRow("group ignored in unicast") << Edit([](NatNetSettings &s) { s.transport = NatNetTransport::Unicast; s.multicastGroup = QStringLiteral("x"); }) << QString();
        QTest::newRow("same ports") << Edit([](NatNetSettings &s) { s.dataPort = 1510; }) << QStringLiteral("data port: must differ from the command port (1510)");
        QTest::newRow("no timeout") << Edit([](NatNetSettings &s) { s.serverInfoTimeout = std::chrono::milliseconds(0); }) << QStringLiteral("server info timeout");
        QTest::newRow("keep-alive too slow") << Edit([](NatNetSettings &s) { s.keepAliveInterval = std::chrono::milliseconds(5000); })
                                             << QStringLiteral("keep-alive interval: expected 1-2000 ms");
        QTest::newRow("no stop timeout") << Edit([](NatNetSettings &s) { s.stopTimeout = std::chrono::milliseconds(-1); }) << QStringLiteral("stop timeout");
    }
    void validate()
    {
        QFETCH(Edit, edit);
        QFETCH(QString, expected);
        NatNetSettings s;
        edit(s);
        const swarm::Status status = s.validate();
        if (expected.isEmpty()) {
            QVERIFY2(status.ok(), qPrintable(status.ok() ? QString() : status.error().toString()));
        } else {
            QVERIFY(!status.ok());
            QVERIFY2(status.error().toString().startsWith(expected), qPrintable(status.error().toString()));
        }
    }
};

QTEST_GUILESS_MAIN(TestNatNetSettings)
#include "tst_natnetsettings.moc"

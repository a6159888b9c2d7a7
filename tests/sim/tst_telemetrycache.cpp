// TelemetryClient with a log TOC cache (TocCache) against the simulated firmware's log subsystem,
// judged on the bytes the client puts on the wire: the GET_INFO_V2 and GET_ITEM_V2 requests it
// sends (port 5, channel 0, command byte, item id) and the CREATE_BLOCK_V2 packet that follows.
// A second connect of the same firmware sends no item request; another firmware's CRC downloads;
// a bad cache file is ignored and rewritten; a cached TOC makes the same block as a downloaded one.

#include "SimFixture.h"
#include "radio/CrtpMessages.h"
#include "radio/TelemetryClient.h"
#include "radio/TocCache.h"
#include "sim/OnboardLogging.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <numeric>

using namespace swarm;
using State = radio::TelemetryClient::State;

Q_DECLARE_METATYPE(swarm::vehicle::FirmwareVersion)

namespace {

constexpr vehicle::FirmwareVersion kCurrent = vehicle::FirmwareVersion::Fw2026_04;
constexpr vehicle::FirmwareVersion kOld = vehicle::FirmwareVersion::Fw2017; // supervisor.info u8: another CRC
constexpr int kTocItems = 12; // the simulated TOC; supervisor.info is its last item

QByteArray bytesOf(const crtp::Packet &packet)
{
    return QByteArray(reinterpret_cast<const char *>(packet.bytes().data()), static_cast<qsizetype>(packet.size()));
}

/// What the client sent, read from the raw bytes: header port << 4 | channel, then the command.
struct Wire
{
    int tocInfo = 0;             ///< port 5 channel 0 command 0x03 (GET_INFO_V2)
    std::vector<int> tocItemIds; ///< port 5 channel 0 command 0x02 (GET_ITEM_V2), the u16 id of each
    QByteArray createBlock;      ///< the last port 5 channel 1 command 0x06 (CREATE_BLOCK_V2) packet
    int packets = 0;

    void count(const crtp::Packet &packet)
    {
        ++packets;
        const QByteArray b = bytesOf(packet);
        const int port = static_cast<std::uint8_t>(b.at(0)) >> 4, channel = b.at(0) & 0x03;
        if (port != 5 || b.size() < 2)
            return;
        const auto command = static_cast<std::uint8_t>(b.at(1));
        if (channel == 0 && command == 0x03)
            ++tocInfo;
        if (channel == 0 && command == 0x02 && b.size() >= 4)
            tocItemIds.push_back(static_cast<std::uint8_t>(b.at(2)) | static_cast<std::uint8_t>(b.at(3)) << 8);
        if (channel == 1 && command == 0x06)
            createBlock = b;
    }
    int tocItems() const { return static_cast<int>(tocItemIds.size()); }
};

/// One connect: a fresh client against the simulated firmware's log subsystem, every request
/// answered at once, ticked at 100 Hz until streaming (or 10 s).
struct Connect
{
    radio::TelemetryClient client;
    sim::OnboardLogging firmware;
    Wire wire;
    double t = 0.0;

    Connect(vehicle::FirmwareVersion version, const QString &cacheDirectory)
        : client(0, settingsFor(cacheDirectory)), firmware(version)
    {
        for (; t < 10.0 && !client.isStreaming() && !client.isFailed(); t += 0.01) {
            const std::optional<crtp::Packet> request = client.nextRequest(t);
            if (!request)
                continue;
            wire.count(*request);
            const Result<crtp::UplinkMessage> decoded = crtp::decodeUplink(*request);
            if (!decoded)
                continue;
            if (const std::optional<crtp::DownlinkMessage> reply = firmware.handle(decoded.value(), t))
                client.handleReply(crtp::encode(*reply), t);
        }
    }

    static radio::TelemetrySettings settingsFor(const QString &directory)
    {
        radio::TelemetrySettings s;
        s.tocCacheDirectory = directory;
        return s;
    }

    /// One LogData packet of the started block, decoded.
    radio::Telemetry sample()
    {
        sim::OnboardTelemetry onboard;
        onboard.batteryVoltage = 3.71875f;
        onboard.supervisorInfo = 0x0812;
        onboard.powerState = 1;
        sim::DownlinkQueue queue;
        firmware.emitDue(t, onboard, queue);
        if (queue.size() == 1)
            client.handleReply(queue.popForAck(), t);
        return client.telemetry();
    }
};

QString stateOf(const radio::TelemetryClient &client)
{
    return QString::fromLatin1(radio::toString(client.state()));
}

QJsonObject readJson(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(file.readAll()).object() : QJsonObject();
}

void writeBytes(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(file.write(bytes), bytes.size());
}

/// The cache file of a downloaded connect, as JSON, with one item's field changed.
QByteArray withItem(const QJsonObject &good, int i, const QString &key, const QJsonValue &value)
{
    QJsonObject root = good;
    QJsonArray items = root.value(QStringLiteral("items")).toArray();
    QJsonObject o = items.at(i).toObject();
    o[key] = value;
    items[i] = o;
    root[QStringLiteral("items")] = items;
    return QJsonDocument(root).toJson();
}

} // namespace

class TestTelemetryCache : public QObject
{
    Q_OBJECT

private slots:
    void init()
    {
        // Any warning not announced by ignoreMessage() fails the test: a good cache is silent.
        QTest::failOnWarning(QRegularExpression(QStringLiteral(".")));
    }

    void secondConnectSendsNoItemRequest_data()
    {
        QTest::addColumn<vehicle::FirmwareVersion>("firmware");
        QTest::newRow("2026.04 (supervisor.info u16)") << kCurrent;
        QTest::newRow("2017 (supervisor.info u8)") << kOld;
    }

    void secondConnectSendsNoItemRequest()
    {
        QFETCH(vehicle::FirmwareVersion, firmware);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());

        Connect cold(firmware, dir.path());
        QCOMPARE(stateOf(cold.client), QStringLiteral("Streaming"));
        QCOMPARE(cold.wire.tocInfo, 1);
        QCOMPARE(cold.wire.tocItems(), kTocItems);
        QCOMPARE(cold.client.cachedTocItems(), std::uint16_t{0});
        const QString file = radio::TocCache(dir.path()).fileFor(cold.client.tocCrc());
        QVERIFY2(QFile::exists(file), qPrintable(file));
        QCOMPARE(readJson(file).value(QStringLiteral("items")).toArray().size(), kTocItems);

        Connect warm(firmware, dir.path());
        QCOMPARE(stateOf(warm.client), QStringLiteral("Streaming"));
        QCOMPARE(warm.wire.tocInfo, 1); // the CRC is always asked: it is the cache's key
        QCOMPARE(warm.wire.tocItems(), 0);
        QCOMPARE(warm.wire.packets, 4); // reset, info, create, start
        QCOMPARE(warm.client.cachedTocItems(), std::uint16_t(kTocItems));

        // The same block on the wire, and the same values out of the same LogData.
        QVERIFY(!cold.wire.createBlock.isEmpty());
        QCOMPARE(warm.wire.createBlock.toHex(' '), cold.wire.createBlock.toHex(' '));
        QCOMPARE(warm.client.block().layout(), cold.client.block().layout());
        QCOMPARE(warm.client.block().valueBytes(), cold.client.block().valueBytes());
        const radio::Telemetry a = cold.sample(), b = warm.sample();
        QVERIFY(a.valid && b.valid);
        QCOMPARE(b.batteryVoltage, a.batteryVoltage);
        QCOMPARE(b.supervisorState, a.supervisorState);
        QCOMPARE(b.supervisorBits, a.supervisorBits);
        QCOMPARE(b.powerState, a.powerState);
        QCOMPARE(b.batteryVoltage, 3.71875f);
    }

    void anotherCrcDownloads()
    {
        QTemporaryDir dir;
        Connect current(kCurrent, dir.path());
        Connect old(kOld, dir.path());
        QCOMPARE(stateOf(old.client), QStringLiteral("Streaming"));
        QVERIFY(old.client.tocCrc() != current.client.tocCrc());
        QCOMPARE(old.wire.tocItems(), kTocItems);
        QCOMPARE(old.client.block().layout(), QStringLiteral("pm.vbat float, supervisor.info u8, pm.state i8"));
        QVERIFY(old.wire.createBlock != current.wire.createBlock);
        // A file per CRC, both kept.
        const radio::TocCache cache(dir.path());
        QVERIFY(QFile::exists(cache.fileFor(current.client.tocCrc())));
        QVERIFY(QFile::exists(cache.fileFor(old.client.tocCrc())));
        QCOMPARE(Connect(kCurrent, dir.path()).wire.tocItems(), 0);
        QCOMPARE(Connect(kOld, dir.path()).wire.tocItems(), 0);
    }

    void noCacheWithoutDirectory()
    {
        QCOMPARE(Connect(kCurrent, QString()).wire.tocItems(), kTocItems);
        QCOMPARE(Connect(kCurrent, QString()).wire.tocItems(), kTocItems);
    }

    void badFileIsIgnoredAndRewritten_data()
    {
        QTest::addColumn<int>("cut");        // > 0: the good file truncated to this many bytes
        QTest::addColumn<QString>("key");    // else item 0 (pm.vbat) gets key = value
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("warning"); // in the warning after the file name
        QTest::newRow("truncated") << 200 << QString() << QJsonValue() << "not JSON";
        QTest::newRow("garbage") << -1 << QString() << QJsonValue() << "not JSON";
        QTest::newRow("type not a byte") << 0 << "type" << QJsonValue(300) << "items[0].type: expected a whole number 0..255";
        // Valid as a file, but the block cannot use it: the client, not the file check, says so.
        QTest::newRow("pm.vbat typed 9 (no log.h type)") << 0 << "type" << QJsonValue(9) << "pm.vbat: has log type 9";
        QTest::newRow("pm.vbat renamed: nothing to log")
            << 0 << "name" << QJsonValue(QStringLiteral("vbatt")) << "all 12 items cached and none is pm.vbat";
        QTest::newRow("count of another TOC") << 0 << "count" << QJsonValue(13) << "count: 13 items: the drone's TOC with this CRC has 12";
    }

    void badFileIsIgnoredAndRewritten()
    {
        QFETCH(int, cut);
        QFETCH(QString, key);
        QFETCH(QJsonValue, value);
        QFETCH(QString, warning);

        QTemporaryDir dir;
        const Connect first(kCurrent, dir.path());
        const QString file = radio::TocCache(dir.path()).fileFor(first.client.tocCrc());
        QFile original(file);
        QVERIFY(original.open(QIODevice::ReadOnly));
        const QByteArray good = original.readAll();
        original.close();
        QJsonObject root = QJsonDocument::fromJson(good).object();
        QByteArray bad;
        if (cut > 0)
            bad = good.left(cut);
        else if (cut < 0)
            bad = QByteArray("\xff\xfe{\"format\"\x00", 12);
        else if (key == QLatin1String("count")) {
            root[key] = value;
            bad = QJsonDocument(root).toJson();
        } else
            bad = withItem(root, 0, key, value);
        writeBytes(file, bad);

        QTest::ignoreMessage(QtWarningMsg, QRegularExpression(QRegularExpression::escape(warning)));
        Connect again(kCurrent, dir.path());
        QCOMPARE(stateOf(again.client), QStringLiteral("Streaming"));
        QCOMPARE(again.wire.tocItems(), kTocItems); // downloaded as if there were no file
        QCOMPARE(again.wire.createBlock.toHex(' '), first.wire.createBlock.toHex(' '));
        QCOMPARE(again.client.cachedTocItems(), std::uint16_t{0});

        // Replaced by the download: valid again, the same bytes as the first connect wrote, and
        // the next connect uses it.
        QFile rewritten(file);
        QVERIFY(rewritten.open(QIODevice::ReadOnly));
        QCOMPARE(rewritten.readAll(), good);
        QCOMPARE(Connect(kCurrent, dir.path()).wire.tocItems(), 0);
    }

    /// A file holding only the first items (a client that needed fewer variables wrote it): the
    /// client asks for the rest only, from the first missing id, and stores the longer TOC.
    void prefixFileFetchesTheRest()
    {
        QTemporaryDir dir;
        const Connect first(kCurrent, dir.path());
        const QString file = radio::TocCache(dir.path()).fileFor(first.client.tocCrc());
        QJsonObject root = readJson(file);
        QJsonArray items = root.value(QStringLiteral("items")).toArray();
        while (items.size() > 5)
            items.removeLast(); // pm.vbat .. stabilizer.pitch, no supervisor.info
        root[QStringLiteral("items")] = items;
        writeBytes(file, QJsonDocument(root).toJson());

        Connect resumed(kCurrent, dir.path());
        QCOMPARE(stateOf(resumed.client), QStringLiteral("Streaming"));
        QCOMPARE(resumed.client.cachedTocItems(), std::uint16_t{5});
        QCOMPARE(resumed.wire.tocItemIds, (std::vector<int>{5, 6, 7, 8, 9, 10, 11}));
        QCOMPARE(resumed.wire.createBlock.toHex(' '), first.wire.createBlock.toHex(' '));
        QCOMPARE(readJson(file).value(QStringLiteral("items")).toArray().size(), kTocItems);
        QCOMPARE(Connect(kCurrent, dir.path()).wire.tocItems(), 0);
    }

    /// Four drones of one firmware on one simulated Crazyradio, connecting at once as the engine
    /// does: the cold connect downloads on each drone (all start before any finished), the warm
    /// one on none. Counted on every packet handed to the radio.
    void swarmThroughTheRadio()
    {
        QTemporaryDir dir;
        const auto connectSwarm = [&dir](std::vector<int> &itemRequests) {
            testsupport::ClosedLoop loop(testsupport::lineOfDrones(4));
            std::vector<radio::TelemetryClient> clients;
            for (int i = 0; i < 4; ++i)
                clients.emplace_back(i, Connect::settingsFor(dir.path()));
            std::vector<Wire> wires(4);
            for (int tick = 0; tick < 300; ++tick) {
                loop.world.advanceBy(0.01);
                const double t = loop.world.time();
                radio::LinkReply r;
                while (loop.world.radio().poll(r)) {
                    if (r.hasPayload)
                        clients[static_cast<std::size_t>(r.drone)].handleReply(r.payload, t);
                }
                for (std::size_t i = 0; i < clients.size(); ++i) {
                    if (const std::optional<crtp::Packet> request = clients[i].nextRequest(t)) {
                        wires[i].count(*request);
                        loop.world.radio().send(static_cast<int>(i), *request);
                    }
                    loop.world.radio().send(static_cast<int>(i), crtp::Packet()); // keeps the acks coming
                }
            }
            itemRequests.clear();
            for (std::size_t i = 0; i < clients.size(); ++i) {
                QVERIFY2(clients[i].isStreaming(), qPrintable(clients[i].lastError().toString()));
                itemRequests.push_back(wires[i].tocItems());
            }
        };
        std::vector<int> cold, warm;
        connectSwarm(cold);
        // At least one drone downloaded (in fact each does: they all ask before the first is done).
        QVERIFY(std::accumulate(cold.begin(), cold.end(), 0) >= kTocItems);
        connectSwarm(warm);
        qInfo("GET_ITEM_V2 requests per drone: cold %d %d %d %d, warm %d %d %d %d", cold[0], cold[1], cold[2], cold[3],
            warm[0], warm[1], warm[2], warm[3]);
        QCOMPARE(warm, (std::vector<int>{0, 0, 0, 0}));
    }
};

QTEST_GUILESS_MAIN(TestTelemetryCache)
#include "tst_telemetrycache.moc"

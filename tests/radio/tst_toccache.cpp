// TocCache: one JSON file per log TOC CRC (TocCache.h). What is stored reads back item for item;
// a file that is corrupt, truncated, renamed or for another TOC is never trusted: read() names the
// file and the field, lookup() misses with a warning; writes are atomic and replace a bad file.

#include "radio/TocCache.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

using swarm::crtp::Port;
using swarm::crtp::TocItemReply;
using swarm::radio::CachedToc;
using swarm::radio::TocCache;

Q_DECLARE_METATYPE(std::function<void(QJsonObject &)>)

namespace {

using Edit = std::function<void(QJsonObject &)>;

constexpr std::uint32_t kCrc = 0x0A1B2C3D;

CachedToc sampleToc()
{
    CachedToc toc;
    toc.crc = kCrc;
    toc.count = 5;
    toc.items = {
        TocItemReply{Port::Log, 0, 7, "pm", "vbat"},
        TocItemReply{Port::Log, 1, 4, "pm", "state"},
        TocItemReply{Port::Log, 2, 1, "pm", "batteryLevel"},
        TocItemReply{Port::Log, 3, 2, "supervisor", "info"},
    };
    return toc;
}

QJsonObject readJson(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(file.readAll()).object();
}

void writeBytes(const QString &path, const QByteArray &bytes)
{
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(file.write(bytes), bytes.size());
}

QJsonObject item(const QJsonObject &root, int i)
{
    return root.value(QStringLiteral("items")).toArray().at(i).toObject();
}

void setItem(QJsonObject &root, int i, const QString &key, const QJsonValue &value)
{
    QJsonArray items = root.value(QStringLiteral("items")).toArray();
    QJsonObject o = items.at(i).toObject();
    if (value.isUndefined())
        o.remove(key);
    else
        o[key] = value;
    items[i] = o;
    root[QStringLiteral("items")] = items;
}

} // namespace

class TestTocCache : public QObject
{
    Q_OBJECT

private slots:
    void storesAFilePerCrcAndReadsItBack()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const TocCache cache(dir.filePath(QStringLiteral("cache/toc"))); // created on the first store
        const CachedToc toc = sampleToc();
        QVERIFY(cache.store(toc).ok());

        // cflib's name: the CRC as 8 upper-case hex digits.
        QCOMPARE(cache.fileFor(kCrc), dir.filePath(QStringLiteral("cache/toc/0A1B2C3D.json")));
        QCOMPARE(QDir(cache.directory()).entryList(QDir::Files), QStringList{QStringLiteral("0A1B2C3D.json")});
        const QJsonObject root = readJson(cache.fileFor(kCrc));
        QCOMPARE(root.value(QStringLiteral("crc")).toString(), QStringLiteral("0A1B2C3D"));
        QCOMPARE(root.value(QStringLiteral("count")).toInt(), 5);
        QCOMPARE(item(root, 3).value(QStringLiteral("group")).toString(), QStringLiteral("supervisor"));

        const auto read = cache.read(kCrc, 5);
        QVERIFY2(read.ok(), qPrintable(read.ok() ? QString() : read.error().toString()));
        QCOMPARE(read->crc, kCrc);
        QCOMPARE(read->count, std::uint16_t{5});
        QVERIFY(read->items == toc.items);
        QVERIFY(!read->complete()); // a prefix: the client stopped once it had its variables

        // Another CRC is another file, and a miss.
        QVERIFY(!cache.lookup(kCrc + 1, 5));
        QCOMPARE(cache.read(kCrc + 1, 5).error().what, QStringLiteral("no such file"));
    }

    void rejectsAFileItCannotTrust_data()
    {
        QTest::addColumn<Edit>("edit");
        QTest::addColumn<QString>("field"); // Error.where after the file name
        QTest::addColumn<QString>("what");

        const auto set = [](const char *key, QJsonValue value) {
            return Edit([key = QString::fromLatin1(key), value](QJsonObject &o) { o[key] = value; });
        };
        const auto setIn = [](int i, const char *key, QJsonValue value) {
            return Edit([i, key = QString::fromLatin1(key), value](QJsonObject &o) { setItem(o, i, key, value); });
        };
        QTest::newRow("another format") << set("format", QStringLiteral("cflib")) << "format" << "expected \"swarmstation-log-toc\"";
        QTest::newRow("format version 2") << set("version", 2) << "version" << "expected 1";
        QTest::newRow("V1 TOC protocol") << set("toc_protocol", 1) << "toc_protocol" << "expected 2";
        QTest::newRow("file renamed: crc of another TOC") << set("crc", QStringLiteral("DEADBEEF")) << "crc"
                                                          << "expected \"0A1B2C3D\"";
        QTest::newRow("crc as a number") << set("crc", 169553981) << "crc" << "expected \"0A1B2C3D\"";
        QTest::newRow("count differs from the drone's") << set("count", 6) << "count"
                                                        << "6 items: the drone's TOC with this CRC has 5";
        QTest::newRow("count not whole") << set("count", 5.5) << "count" << "expected a whole number 1..65535";
        QTest::newRow("count missing") << Edit([](QJsonObject &o) { o.remove(QStringLiteral("count")); }) << "count" << "whole number";
        QTest::newRow("items not an array") << set("items", QJsonObject{}) << "items" << "expected an array";
        QTest::newRow("no items") << set("items", QJsonArray{}) << "items" << "0 entries: expected 1..5";
        QTest::newRow("more items than the count") << Edit([](QJsonObject &o) {
            QJsonArray items = o.value(QStringLiteral("items")).toArray();
            items.append(QJsonObject{{QStringLiteral("id"), 4}, {QStringLiteral("type"), 7}, {QStringLiteral("group"), QStringLiteral("a")}, {QStringLiteral("name"), QStringLiteral("b")}});
            items.append(QJsonObject{{QStringLiteral("id"), 5}, {QStringLiteral("type"), 7}, {QStringLiteral("group"), QStringLiteral("a")}, {QStringLiteral("name"), QStringLiteral("c")}});
            o[QStringLiteral("items")] = items;
        }) << "items" << "6 entries: expected 1..5";
        QTest::newRow("item not an object") << Edit([](QJsonObject &o) {
            QJsonArray items = o.value(QStringLiteral("items")).toArray();
            items[1] = 3;
            o[QStringLiteral("items")] = items;
        }) << "items[1]" << "expected an object";
        QTest::newRow("id out of order") << setIn(2, "id", 3) << "items[2].id" << "expected 2";
        QTest::newRow("id as text") << setIn(0, "id", QStringLiteral("0")) << "items[0].id" << "expected 0";
        QTest::newRow("type 256") << setIn(1, "type", 256) << "items[1].type" << "0..255";
        QTest::newRow("type -1") << setIn(1, "type", -1) << "items[1].type" << "0..255";
        QTest::newRow("type 7.5") << setIn(0, "type", 7.5) << "items[0].type" << "0..255";
        QTest::newRow("type missing") << setIn(0, "type", QJsonValue(QJsonValue::Undefined)) << "items[0].type" << "0..255";
        QTest::newRow("empty group") << setIn(0, "group", QString()) << "items[0].group" << "non-empty printable ASCII";
        QTest::newRow("group not a string") << setIn(0, "group", 5) << "items[0].group" << "non-empty printable ASCII";
        QTest::newRow("name with a NUL") << setIn(3, "name", QStringLiteral("in\u0000fo")) << "items[3].name"
                                         << "non-empty printable ASCII";
        QTest::newRow("name not ASCII") << setIn(3, "name", QStringLiteral("inf\u00f6")) << "items[3].name"
                                        << "non-empty printable ASCII";
        QTest::newRow("name too long for a TOC entry") << setIn(3, "name", QStringLiteral("abcdefghijklmnop"))
                                                       << "items[3]" << "supervisor.abcdefghijklmnop is longer";
        QTest::newRow("a variable twice") << setIn(1, "name", QStringLiteral("vbat")) << "items[1]" << "pm.vbat appears twice";
    }

    void rejectsAFileItCannotTrust()
    {
        QFETCH(Edit, edit);
        QFETCH(QString, field);
        QFETCH(QString, what);

        QTemporaryDir dir;
        const TocCache cache(dir.path());
        QVERIFY(cache.store(sampleToc()).ok());
        const QString path = cache.fileFor(kCrc);
        QJsonObject root = readJson(path);
        QVERIFY(cache.read(kCrc, 5).ok());
        edit(root);
        writeBytes(path, QJsonDocument(root).toJson());

        const auto read = cache.read(kCrc, 5);
        QVERIFY(!read.ok());
        QCOMPARE(read.error().where, path + QStringLiteral(": ") + field);
        QVERIFY2(read.error().what.contains(what), qPrintable(read.error().what));

        // A client sees a miss, with the reason in a warning.
        QTest::ignoreMessage(QtWarningMsg,
            QRegularExpression(QStringLiteral("^log TOC cache: ignoring ") + QRegularExpression::escape(path + QStringLiteral(": ") + field)));
        QVERIFY(!cache.lookup(kCrc, 5));
    }

    void rejectsBytesThatAreNoToc_data()
    {
        QTest::addColumn<QByteArray>("bytes");
        QTest::addColumn<QString>("what");
        QTest::newRow("empty file") << QByteArray() << "not JSON";
        QTest::newRow("not JSON") << QByteArray("\x00\x01garbage", 9) << "not JSON";
        QTest::newRow("a JSON array") << QByteArray("[1,2]") << "expected a JSON object";
    }

    void rejectsBytesThatAreNoToc()
    {
        QFETCH(QByteArray, bytes);
        QFETCH(QString, what);
        QTemporaryDir dir;
        const TocCache cache(dir.path());
        writeBytes(cache.fileFor(kCrc), bytes);
        const auto read = cache.read(kCrc, 5);
        QVERIFY(!read.ok());
        QCOMPARE(read.error().where, cache.fileFor(kCrc));
        QVERIFY2(read.error().what.contains(what), qPrintable(read.error().what));
    }

    /// Every cut of a good file (a write torn by a crash without QSaveFile, a full disk) is refused.
    void rejectsEveryTruncation()
    {
        QTemporaryDir dir;
        const TocCache cache(dir.path());
        QVERIFY(cache.store(sampleToc()).ok());
        QFile file(cache.fileFor(kCrc));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray whole = file.readAll();
        file.close();
        // The last bytes are the closing brace and a newline: the cut must reach into the JSON.
        const qsizetype end = whole.lastIndexOf('}');
        // Every 5th cut (each costs a write and a read), and every one of the last 40 bytes.
        for (qsizetype n = 0; n < end; n += n < end - 40 ? 5 : 1) {
            writeBytes(cache.fileFor(kCrc), whole.left(n));
            QVERIFY2(!cache.read(kCrc, 5).ok(), qPrintable(QStringLiteral("%1 of %2 bytes accepted").arg(n).arg(whole.size())));
        }
    }

    void storeReplacesABadFileAtomically()
    {
        QTemporaryDir dir;
        const TocCache cache(dir.path());
        writeBytes(cache.fileFor(kCrc), "{\"format\": \"swarmst");
        QVERIFY(!cache.read(kCrc, 5).ok());
        QVERIFY(cache.store(sampleToc()).ok());
        QVERIFY(cache.read(kCrc, 5).ok());
        // QSaveFile renamed its temporary file over the old one: nothing else is left behind.
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("0A1B2C3D.json")});
    }

    void storeNamesTheFileItCannotWrite()
    {
        QTemporaryDir dir;
        writeBytes(dir.filePath(QStringLiteral("file")), "x");
        const TocCache cache(dir.filePath(QStringLiteral("file/toc"))); // a folder under a file
        const auto stored = cache.store(sampleToc());
        QVERIFY(!stored.ok());
        QCOMPARE(stored.error().where, dir.filePath(QStringLiteral("file/toc")));
    }

    void disabledWithoutDirectory()
    {
        const TocCache cache;
        QVERIFY(!cache.enabled());
        QVERIFY(cache.fileFor(kCrc).isEmpty());
        QVERIFY(cache.store(sampleToc()).ok());
        QVERIFY(!cache.lookup(kCrc, 5));
    }

    void defaultDirectory()
    {
        const QByteArray saved = qgetenv("SWARMSTATION_TOC_CACHE");
        const QByteArray savedXdg = qgetenv("XDG_CACHE_HOME");
        qputenv("SWARMSTATION_TOC_CACHE", "off");
        QVERIFY(TocCache::defaultDirectory().isEmpty());
        qputenv("SWARMSTATION_TOC_CACHE", "/somewhere/toc");
        QCOMPARE(TocCache::defaultDirectory(), QStringLiteral("/somewhere/toc"));
        qunsetenv("SWARMSTATION_TOC_CACHE");
        qputenv("XDG_CACHE_HOME", "/xdg/cache");
        QCOMPARE(TocCache::defaultDirectory(), QStringLiteral("/xdg/cache/swarmstation/toc"));
        qputenv("SWARMSTATION_TOC_CACHE", saved);
        if (savedXdg.isNull())
            qunsetenv("XDG_CACHE_HOME");
        else
            qputenv("XDG_CACHE_HOME", savedXdg);
    }
};

QTEST_GUILESS_MAIN(TestTocCache)
#include "tst_toccache.moc"

// Readers open the run store read-only and leave nothing behind (docs/run-store.md, Reading a
// store read-only): immutable in a folder that is not writable, a plain read-only open that still
// sees a live writer otherwise, and no -wal/-shm left after the last reader closes. Tests run as
// root in CI, where permission bits do not stop writes, so every check compares the folder's
// listing rather than trusting an error.

#include "ReadOnlyFolder.h"
#include "RunStoreTestSupport.h"

#include "log/RunReader.h"
#include "log/RunStore.h"
#include "log/Schema.h"
#include "log/SqliteConnection.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <optional>
#include <vector>

using namespace swarm;
using namespace swarm::log;
using namespace swarm::log::test;

namespace {

QStringList readOnlyTestNames(const QString &folder)
{
    return QDir(folder).entryList(QDir::Files | QDir::Hidden | QDir::System, QDir::Name);
}


} // namespace

class TestRunStoreReadOnly : public QObject
{
    Q_OBJECT

private slots:
    void readerLeavesNothing_data();
    void readerLeavesNothing();
    void immutableOnlyWithoutWriter();
    void readerSeesLiveWriterInReadOnlyFolder();
    void readerBesideLiveWriterKeepsItsFiles();
    void lastOfTwoReadersRemovesTheFiles();
    void olderSchemaIsReadNotMigrated_data();
    void olderSchemaIsReadNotMigrated();

private:
    /// A folder with one closed store of one run (`samples` ticks of 2 drones).
    QString makeStore(const QString &name, int samples = 20);

    QTemporaryDir m_dir;
};

QString TestRunStoreReadOnly::makeStore(const QString &name, int samples)
{
    const QString folder = m_dir.filePath(name);
    QDir().mkpath(folder);
    const QString path = QDir(folder).filePath(QStringLiteral("runs.db"));
    RunStore store;
    if (!store.open(path) || !store.startRun(makeRunInfo(name), makeDrones(2)))
        return {};
    for (int k = 0; k < samples; ++k) {
        for (int d = 0; d < 2; ++d)
            store.record(makeSample(d, 0.01 * k));
    }
    if (!store.finishRun())
        return {};
    store.close();
    return path;
}

void TestRunStoreReadOnly::readerLeavesNothing_data()
{
    QTest::addColumn<bool>("readOnlyFolder");
    QTest::newRow("archive: file 0444, folder 0555") << true;
    QTest::newRow("writable folder") << false;
}

void TestRunStoreReadOnly::readerLeavesNothing()
{
    QFETCH(bool, readOnlyFolder);
    const QString path = makeStore(QStringLiteral("nothing-%1").arg(readOnlyFolder));
    QVERIFY(!path.isEmpty());
    const QString folder = QFileInfo(path).absolutePath();
    std::optional<FolderMadeReadOnly> archived;
    if (readOnlyFolder) {
        archived.emplace(folder, path);
        QVERIFY(archived->ok());
    }
    const QStringList before = folderListing(folder);
    QCOMPARE(before.size(), 1);
    {
        auto reader = RunReader::open(path);
        QVERIFY2(reader, qPrintable(reader ? QString() : reader.error().toString()));
        auto runs = reader.value().listRuns();
        QVERIFY(runs);
        QCOMPARE(runs.value().size(), std::size_t{1});
        QCOMPARE(reader.value().sampleCount(runs.value().front().id).value(), qint64{40});
        QCOMPARE(reader.value().integrityCheck().value(), QStringLiteral("ok"));
    }
    QCOMPARE(folderListing(folder), before);
}

void TestRunStoreReadOnly::immutableOnlyWithoutWriter()
{
    const QString path = makeStore(QStringLiteral("immutable"));
    QVERIFY(!path.isEmpty());
    const QString folder = QFileInfo(path).absolutePath();
    {
        auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadOnly);
        QVERIFY(db);
        QVERIFY(db.value().isReadOnly());
        QVERIFY(!db.value().isImmutable()); // writable folder: a writer may come, read through the WAL
    }
    {
        FolderMadeReadOnly archived(folder, path);
        QVERIFY(archived.ok());
        auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadOnly);
        QVERIFY(db);
        QVERIFY(db.value().isReadOnly());
        QVERIFY(db.value().isImmutable());
        QCOMPARE(db.value().path(), path); // errors name the file, not the URI
    }
    // A -wal next to it means a writer may be at work: never immutable then.
    RunStore writer;
    QVERIFY(writer.open(path));
    {
        FolderMadeReadOnly archived(folder);
        QVERIFY(archived.ok());
        auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadOnly);
        QVERIFY(db);
        QVERIFY(!db.value().isImmutable());
    }
}

void TestRunStoreReadOnly::readerSeesLiveWriterInReadOnlyFolder()
{
    const QString folder = m_dir.filePath(QStringLiteral("live"));
    QVERIFY(QDir().mkpath(folder));
    const QString path = QDir(folder).filePath(QStringLiteral("runs.db"));
    RunStore store;
    QVERIFY(store.open(path));
    auto run = store.startRun(makeRunInfo(QStringLiteral("live")), makeDrones(2));
    QVERIFY(run);
    for (int k = 0; k < 10; ++k)
        QVERIFY(store.record(makeSample(0, 0.01 * k)));
    QVERIFY(store.flush());
    {
        // The folder goes read-only under the running writer (its -wal and -shm already exist).
        FolderMadeReadOnly locked(folder);
        QVERIFY(locked.ok());
        const QStringList names = readOnlyTestNames(folder);
        auto reader = RunReader::open(path);
        QVERIFY2(reader, qPrintable(reader ? QString() : reader.error().toString()));
        QCOMPARE(reader.value().run(run.value()).value().status, RunStatus::Running);
        QCOMPARE(reader.value().sampleCount(run.value()).value(), qint64{10});
        for (int k = 10; k < 25; ++k)
            QVERIFY(store.record(makeSample(0, 0.01 * k)));
        QVERIFY(store.flush());
        QCOMPARE(reader.value().sampleCount(run.value()).value(), qint64{25}); // the next query sees the batch
        reader = RunReader::open(path); // close one reader, open another
        QVERIFY(reader);
        QCOMPARE(readOnlyTestNames(folder), names);
    }
    QVERIFY(store.finishRun());
    store.close();
    QCOMPARE(readOnlyTestNames(folder), QStringList{QStringLiteral("runs.db")});
}

void TestRunStoreReadOnly::readerBesideLiveWriterKeepsItsFiles()
{
    const QString folder = m_dir.filePath(QStringLiteral("beside"));
    QVERIFY(QDir().mkpath(folder));
    const QString path = QDir(folder).filePath(QStringLiteral("runs.db"));
    RunStore store;
    QVERIFY(store.open(path));
    auto run = store.startRun(makeRunInfo(QStringLiteral("beside")), makeDrones(1));
    QVERIFY(run);
    QVERIFY(store.flush());
    {
        auto reader = RunReader::open(path);
        QVERIFY(reader);
        QCOMPARE(reader.value().listRuns().value().size(), std::size_t{1});
    }
    // The reader's close must not take the writer's -wal/-shm away.
    QVERIFY(QFileInfo::exists(path + QStringLiteral("-wal")));
    QVERIFY(QFileInfo::exists(path + QStringLiteral("-shm")));
    for (int k = 0; k < 5; ++k)
        QVERIFY(store.record(makeSample(0, 0.01 * k)));
    QVERIFY(store.flush());
    QVERIFY(store.finishRun());
    QVERIFY(!store.lastError());
    store.close();
    QCOMPARE(readOnlyTestNames(folder), QStringList{QStringLiteral("runs.db")});
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    QCOMPARE(reader.value().sampleCount(run.value()).value(), qint64{5});
}

void TestRunStoreReadOnly::lastOfTwoReadersRemovesTheFiles()
{
    const QString path = makeStore(QStringLiteral("two"));
    QVERIFY(!path.isEmpty());
    const QString folder = QFileInfo(path).absolutePath();
    const QStringList before = folderListing(folder);
    std::optional<Result<RunReader>> first(RunReader::open(path));
    QVERIFY(*first);
    {
        auto second = RunReader::open(path);
        QVERIFY(second);
        QVERIFY(second.value().listRuns());
    }
    // The first reader still reads through them: they stay.
    QVERIFY(QFileInfo::exists(path + QStringLiteral("-wal")));
    QVERIFY(QFileInfo::exists(path + QStringLiteral("-shm")));
    QVERIFY(first->value().listRuns());
    first.reset();
    QCOMPARE(folderListing(folder), before);
}

void TestRunStoreReadOnly::olderSchemaIsReadNotMigrated_data()
{
    QTest::addColumn<bool>("readOnlyFolder");
    QTest::newRow("archive") << true;
    QTest::newRow("writable folder") << false;
}

void TestRunStoreReadOnly::olderSchemaIsReadNotMigrated()
{
    QFETCH(bool, readOnlyFolder);
    const QString folder = m_dir.filePath(QStringLiteral("v1-%1").arg(readOnlyFolder));
    QVERIFY(QDir().mkpath(folder));
    const QString path = QDir(folder).filePath(QStringLiteral("old.db"));
    {
        // A file of the first release: schema version 1 (no telemetry table), one finished run.
        const std::vector<Migration> v1(builtInMigrations().begin(), builtInMigrations().begin() + 1);
        auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadWriteCreate);
        QVERIFY(db);
        QVERIFY(db.value().exec("PRAGMA journal_mode=WAL", QStringLiteral("wal")));
        QVERIFY(migrate(db.value(), v1));
        QVERIFY(db.value().exec("INSERT INTO runs (started_at, mission_name, status, ended_at) VALUES "
                                "('2026-01-01T00:00:00.000Z', 'first-release', 'finished', '2026-01-01T00:01:00.000Z');"
                                "INSERT INTO samples (run_id, drone, t, flight_state) VALUES (1, 0, 0.5, 1);",
                                QStringLiteral("filling")));
    }
    std::optional<FolderMadeReadOnly> archived;
    if (readOnlyFolder) {
        archived.emplace(folder, path);
        QVERIFY(archived->ok());
    }
    const QStringList before = folderListing(folder);
    QCOMPARE(before.size(), 1);
    {
        auto reader = RunReader::open(path);
        QVERIFY2(reader, qPrintable(reader ? QString() : reader.error().toString()));
        QCOMPARE(reader.value().schemaVersion().value(), 1);
        QCOMPARE(reader.value().listRuns().value().front().info.missionName, QStringLiteral("first-release"));
        QCOMPARE(reader.value().samples(1).value().size(), std::size_t{1});
        auto telemetry = reader.value().telemetry(1);
        QVERIFY2(telemetry, qPrintable(telemetry ? QString() : telemetry.error().toString()));
        QVERIFY(telemetry.value().empty());
    }
    QCOMPARE(folderListing(folder), before); // not migrated: not a byte, not a file
    auto again = RunReader::open(path);
    QVERIFY(again);
    QCOMPARE(again.value().schemaVersion().value(), 1);
}

QTEST_GUILESS_MAIN(TestRunStoreReadOnly)
#include "tst_runstorereadonly.moc"

// Schema version and migrations.

#include "RunStoreTestSupport.h"

#include "log/RunReader.h"
#include "log/RunStore.h"
#include "log/Schema.h"
#include "log/SqliteConnection.h"

#include <QTemporaryDir>
#include <QTest>

#include <vector>

using namespace swarm;
using namespace swarm::log;
using namespace swarm::log::test;

class TestRunSchema : public QObject
{
    Q_OBJECT

private slots:
    void freshFileIsCurrentVersion();
    void reopenDoesNotMigrateAgain();
    void migrationStepsApplyInOrderAndKeepData();
    void failedMigrationRollsBack();
    void newerFileIsRefused();

private:
    QTemporaryDir m_dir;
    QString file(const char *name) const { return m_dir.filePath(QString::fromLatin1(name)); }
};

void TestRunSchema::freshFileIsCurrentVersion()
{
    const QString path = file("fresh.db");
    {
        RunStore store;
        QVERIFY(store.open(path));
    }
    QCOMPARE(currentSchemaVersion(), 1);
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT MAX(version) FROM schema_version"), qint64{1});
    QCOMPARE(raw.scalar("PRAGMA user_version"), qint64{1});
    for (const char *table : {"runs", "drones", "samples", "timing", "events", "radio_packets", "flight_states"}) {
        const QByteArray sql = QByteArray("SELECT COUNT(*) FROM sqlite_master WHERE type='table' AND name='") + table + "'";
        QVERIFY2(raw.scalar(sql.constData()) == 1, table);
    }
    for (const char *index : {"samples_run_t", "timing_run_t", "events_run_t", "radio_packets_run_t"}) {
        const QByteArray sql = QByteArray("SELECT COUNT(*) FROM sqlite_master WHERE type='index' AND name='") + index + "'";
        QVERIFY2(raw.scalar(sql.constData()) == 1, index);
    }
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM flight_states"), qint64{8});
    QCOMPARE(raw.text("SELECT name FROM flight_states WHERE id = 4"), QString::fromLatin1(flightStateName(FlightState::Formation)));
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    QCOMPARE(reader.value().schemaVersion().value(), 1);
}

void TestRunSchema::reopenDoesNotMigrateAgain()
{
    const QString path = file("reopen.db");
    for (int i = 0; i < 3; ++i) {
        RunStore store;
        QVERIFY(store.open(path));
        QVERIFY(store.startRun(makeRunInfo(QStringLiteral("r%1").arg(i)), makeDrones(1)));
        QVERIFY(store.finishRun());
    }
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM schema_version"), qint64{1});
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM runs"), qint64{3});
}

void TestRunSchema::migrationStepsApplyInOrderAndKeepData()
{
    // A future v2 and v3 on top of the real v1, to exercise the mechanism a real v2 will use.
    const QString path = file("migrate.db");
    {
        RunStore store;
        QVERIFY(store.open(path));
        QVERIFY(store.startRun(makeRunInfo(QStringLiteral("before-migration")), makeDrones(2)));
        QVERIFY(store.record(makeSample(0, 0.5)));
        QVERIFY(store.finishRun());
    }
    std::vector<Migration> steps(builtInMigrations().begin(), builtInMigrations().end());
    steps.push_back({2, "runs.operator", "ALTER TABLE runs ADD COLUMN operator TEXT; UPDATE runs SET operator = 'unknown';"});
    steps.push_back({3, "samples.battery_v", "ALTER TABLE samples ADD COLUMN battery_v REAL;"});
    {
        auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadWriteCreate);
        QVERIFY(db);
        QCOMPARE(schemaVersion(db.value()).value(), 1);
        const Status migrated = migrate(db.value(), steps);
        QVERIFY2(migrated, qPrintable(migrated ? QString() : migrated.error().toString()));
        QCOMPARE(schemaVersion(db.value()).value(), 3);
    }
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM schema_version"), qint64{3});
    QCOMPARE(raw.scalar("PRAGMA user_version"), qint64{3});
    QCOMPARE(raw.text("SELECT operator FROM runs"), QStringLiteral("unknown"));
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM samples WHERE battery_v IS NULL"), qint64{1});
    QCOMPARE(raw.text("SELECT mission_name FROM runs"), QStringLiteral("before-migration"));
}

void TestRunSchema::failedMigrationRollsBack()
{
    const QString path = file("failed.db");
    {
        RunStore store;
        QVERIFY(store.open(path));
    }
    std::vector<Migration> steps(builtInMigrations().begin(), builtInMigrations().end());
    steps.push_back({2, "broken", "ALTER TABLE runs ADD COLUMN ok_so_far TEXT; ALTER TABLE nope ADD COLUMN x;"});
    auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadWriteCreate);
    QVERIFY(db);
    const Status migrated = migrate(db.value(), steps);
    QVERIFY(!migrated);
    QCOMPARE(migrated.error().where, path);
    QVERIFY2(migrated.error().what.contains(QStringLiteral("version 2")), qPrintable(migrated.error().toString()));
    QCOMPARE(schemaVersion(db.value()).value(), 1);
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM pragma_table_info('runs') WHERE name = 'ok_so_far'"), qint64{0});
}

void TestRunSchema::newerFileIsRefused()
{
    const QString path = file("newer.db");
    {
        RunStore store;
        QVERIFY(store.open(path));
    }
    {
        RawDb raw(path);
        QCOMPARE(raw.exec("INSERT INTO schema_version (version, applied_at) VALUES (99, '2030-01-01T00:00:00Z')"), SQLITE_OK);
    }
    RunStore store;
    const Status opened = store.open(path);
    QVERIFY(!opened);
    QVERIFY2(opened.error().what.contains(QStringLiteral("newer")), qPrintable(opened.error().toString()));
    auto reader = RunReader::open(path);
    QVERIFY(!reader);
    QVERIFY(reader.error().what.contains(QStringLiteral("99")));
}

QTEST_GUILESS_MAIN(TestRunSchema)
#include "tst_runschema.moc"

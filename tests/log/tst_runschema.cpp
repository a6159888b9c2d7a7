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
    QCOMPARE(currentSchemaVersion(), 4);
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT MAX(version) FROM schema_version"), qint64{4});
    QCOMPARE(raw.scalar("PRAGMA user_version"), qint64{4});
    for (const char *table : {"runs", "drones", "samples", "timing", "events", "radio_packets", "flight_states", "telemetry"}) {
        const QByteArray sql = QByteArray("SELECT COUNT(*) FROM sqlite_master WHERE type='table' AND name='") + table + "'";
        QVERIFY2(raw.scalar(sql.constData()) == 1, table);
    }
    for (const char *index : {"samples_run_t", "timing_run_t", "events_run_t", "radio_packets_run_t", "telemetry_run_t"}) {
        const QByteArray sql = QByteArray("SELECT COUNT(*) FROM sqlite_master WHERE type='index' AND name='") + index + "'";
        QVERIFY2(raw.scalar(sql.constData()) == 1, index);
    }
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM flight_states"), qint64{11});
    for (int code = 0; code < 11; ++code) {
        const QByteArray sql = "SELECT name FROM flight_states WHERE id = " + QByteArray::number(code);
        QCOMPARE(raw.text(sql.constData()), QString::fromLatin1(flightStateName(static_cast<FlightState>(code))));
    }
    QCOMPARE(raw.text("SELECT name FROM flight_states WHERE id = 4"), QString::fromLatin1(flightStateName(FlightState::Formation)));
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    QCOMPARE(reader.value().schemaVersion().value(), 4);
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
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM schema_version"), qint64{currentSchemaVersion()});
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM runs"), qint64{3});
}

void TestRunSchema::migrationStepsApplyInOrderAndKeepData()
{
    // A v1 file (written by the first release) migrates to the current schema, then two
    // future steps on top exercise the mechanism further versions will use.
    const QString path = file("migrate.db");
    const std::vector<Migration> v1(builtInMigrations().begin(), builtInMigrations().begin() + 1);
    {
        auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadWriteCreate);
        QVERIFY(db);
        QVERIFY(migrate(db.value(), v1));
    }
    QCOMPARE(RawDb(path).exec("INSERT INTO runs (started_at, mission_name) VALUES ('2026-01-01T00:00:00Z', 'before-migration');"
                              "INSERT INTO samples (run_id, drone, t, flight_state) VALUES (1, 0, 0.5, 1);"),
             SQLITE_OK);
    {
        RunStore store;
        QVERIFY(store.open(path)); // migrates v1 -> current, marks the 'running' run aborted
    }
    const int current = currentSchemaVersion();
    std::vector<Migration> steps(builtInMigrations().begin(), builtInMigrations().end());
    steps.push_back({current + 1, "runs.operator", "ALTER TABLE runs ADD COLUMN operator TEXT; UPDATE runs SET operator = 'unknown';"});
    steps.push_back({current + 2, "samples.battery_v", "ALTER TABLE samples ADD COLUMN battery_v REAL;"});
    {
        auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadWriteCreate);
        QVERIFY(db);
        QCOMPARE(schemaVersion(db.value()).value(), current);
        const Status migrated = migrate(db.value(), steps);
        QVERIFY2(migrated, qPrintable(migrated ? QString() : migrated.error().toString()));
        QCOMPARE(schemaVersion(db.value()).value(), current + 2);
    }
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM schema_version"), qint64{current + 2});
    QCOMPARE(raw.scalar("PRAGMA user_version"), qint64{current + 2});
    QCOMPARE(raw.text("SELECT operator FROM runs"), QStringLiteral("unknown"));
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM samples WHERE battery_v IS NULL"), qint64{1});
    QCOMPARE(raw.text("SELECT mission_name FROM runs"), QStringLiteral("before-migration"));
    QCOMPARE(raw.text("SELECT status FROM runs"), QStringLiteral("aborted"));
    // v2 renamed code 1 and added the engine's states, v3 crashed; the v1 sample keeps its code.
    QCOMPARE(raw.text("SELECT f.name FROM samples s JOIN flight_states f ON f.id = s.flight_state"), QStringLiteral("ready"));
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM flight_states"), qint64{11});
}

void TestRunSchema::failedMigrationRollsBack()
{
    const QString path = file("failed.db");
    {
        RunStore store;
        QVERIFY(store.open(path));
    }
    const int current = currentSchemaVersion();
    std::vector<Migration> steps(builtInMigrations().begin(), builtInMigrations().end());
    steps.push_back({current + 1, "broken", "ALTER TABLE runs ADD COLUMN ok_so_far TEXT; ALTER TABLE nope ADD COLUMN x;"});
    auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadWriteCreate);
    QVERIFY(db);
    const Status migrated = migrate(db.value(), steps);
    QVERIFY(!migrated);
    QCOMPARE(migrated.error().where, path);
    QVERIFY2(migrated.error().what.contains(QStringLiteral("version %1").arg(current + 1)), qPrintable(migrated.error().toString()));
    QCOMPARE(schemaVersion(db.value()).value(), current);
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

// Schema version and migrations.

#include "RunStoreTestSupport.h"

#include "log/RunReader.h"
#include "log/RunStore.h"
#include "log/RunTables.h"
#include "log/Schema.h"
#include "log/SqliteConnection.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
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
    void runTablesAreTheSchemasTables();
    void flightStatesAreStoredAsTheirCodes();
    void nullReadsAsAbsent();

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
    QCOMPARE(currentSchemaVersion(), 5);
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT MAX(version) FROM schema_version"), qint64{5});
    QCOMPARE(raw.scalar("PRAGMA user_version"), qint64{5});
    for (const char *table : {"runs", "drones", "samples", "timing", "events", "radio_packets", "flight_states", "telemetry",
                              "studies", "study_runs"}) {
        const QByteArray sql = QByteArray("SELECT COUNT(*) FROM sqlite_master WHERE type='table' AND name='") + table + "'";
        QVERIFY2(raw.scalar(sql.constData()) == 1, table);
    }
    for (const char *index : {"samples_run_t", "timing_run_t", "events_run_t", "radio_packets_run_t", "telemetry_run_t",
                              "study_runs_study"}) {
        const QByteArray sql = QByteArray("SELECT COUNT(*) FROM sqlite_master WHERE type='index' AND name='") + index + "'";
        QVERIFY2(raw.scalar(sql.constData()) == 1, index);
    }
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM flight_states"), qint64{11});
    for (int code = 0; code < 11; ++code) {
        const QByteArray sql = "SELECT name FROM flight_states WHERE id = " + QByteArray::number(code);
        const std::optional<FlightState> state = flightStateFromCode(code);
        QVERIFY(state);
        QCOMPARE(raw.text(sql.constData()), QString::fromLatin1(flightStateName(*state)));
    }
    QCOMPARE(raw.text("SELECT name FROM flight_states WHERE id = 4"),
             QString::fromLatin1(flightStateName(FlightState::InFormation)));
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    QCOMPARE(reader.value().schemaVersion().value(), 5);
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

void TestRunSchema::runTablesAreTheSchemasTables()
{
    // The export and the deleter know the tables only from runTables(): every table of a fresh
    // store that holds rows of a run is in it, with the columns SQLite has, in SQLite's order.
    const QString path = file("tables.db");
    {
        RunStore store;
        QVERIFY(store.open(path));
    }
    RawDb raw(path);
    QStringList listed;
    for (const RunTable &table : runTables()) {
        listed << QLatin1String(table.name);
        QStringList expected, actual;
        for (const RunColumn &c : table.columns)
            expected << QLatin1String(c.name);
        const QByteArray count = QByteArray("SELECT COUNT(*) FROM pragma_table_info('") + table.name + "')";
        for (qint64 i = 0; i < raw.scalar(count.constData()); ++i) {
            const QByteArray name = QByteArray("SELECT name FROM pragma_table_info('") + table.name
                + "') WHERE cid = " + QByteArray::number(i);
            actual << raw.text(name.constData());
        }
        QCOMPARE(actual, expected);
        const QByteArray runColumn = QByteArray("SELECT COUNT(*) FROM pragma_table_info('") + table.name
            + "') WHERE name = '" + table.runColumn + "'";
        QVERIFY2(raw.scalar(runColumn.constData()) == 1, table.name);
    }
    const qint64 withRunId = raw.scalar("SELECT COUNT(*) FROM sqlite_master m WHERE m.type = 'table' AND "
                                        "EXISTS (SELECT 1 FROM pragma_table_info(m.name) WHERE name = 'run_id')");
    QCOMPARE(withRunId + 1, qint64(listed.size())); // + runs itself
}

void TestRunSchema::flightStatesAreStoredAsTheirCodes()
{
    // The codes of the stores already written (schema v1 to v3, docs/run-store.md): a state
    // recorded through the store must land in samples.flight_state as exactly this integer,
    // named so in flight_states.
    using S = FlightState;
    struct Stored
    {
        S state;
        int code;
        const char *name;
    };
    const Stored stored[] = {
        {S::Idle, 0, "idle"},         {S::Ready, 1, "ready"},           {S::TakingOff, 2, "taking_off"},
        {S::Hovering, 3, "hovering"}, {S::InFormation, 4, "formation"}, {S::Landing, 5, "landing"},
        {S::Landed, 6, "landed"},     {S::Emergency, 7, "emergency"},   {S::Connecting, 8, "connecting"},
        {S::Lost, 9, "lost"},         {S::Crashed, 10, "crashed"}};
    const QString path = file("states.db");
    qint64 run = 0;
    {
        RunStore store;
        QVERIFY(store.open(path));
        auto started = store.startRun(makeRunInfo(QStringLiteral("states")), makeDrones(1));
        QVERIFY(started);
        run = started.value();
        for (std::size_t i = 0; i < std::size(stored); ++i) {
            SampleRecord s = makeSample(0, 0.01 * static_cast<double>(i));
            s.flightState = stored[i].state;
            QVERIFY(store.record(s));
        }
        QVERIFY(store.finishRun());
    }
    RawDb raw(path);
    for (std::size_t i = 0; i < std::size(stored); ++i) {
        const QByteArray at = " FROM samples s JOIN flight_states f ON f.id = s.flight_state WHERE s.t = "
            + QByteArray::number(0.01 * static_cast<double>(i), 'g', 17);
        QCOMPARE(raw.scalar(("SELECT s.flight_state" + at).constData()), qint64{stored[i].code});
        QCOMPARE(raw.text(("SELECT f.name" + at).constData()), QLatin1String(stored[i].name));
    }
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    auto samples = reader.value().samples(run);
    QVERIFY(samples);
    QCOMPARE(samples.value().size(), std::size(stored));
    for (std::size_t i = 0; i < std::size(stored); ++i) {
        QVERIFY(samples.value()[i].flightStateKnown);
        QCOMPARE(samples.value()[i].flightState, stored[i].state);
    }
}

void TestRunSchema::nullReadsAsAbsent()
{
    // RunReader's NULL policy (RunReader.h): a NULL REAL is NaN, a NULL or unknown state is not
    // known, never 0 or idle.
    const QString path = file("nulls.db");
    {
        RunStore store;
        QVERIFY(store.open(path));
    }
    QCOMPARE(
        RawDb(path).exec(
            "INSERT INTO runs (started_at, mission_name, status) VALUES ('2026-01-01T00:00:00Z', 'nulls', 'finished');"
            "INSERT INTO samples (run_id, drone, t, x, flight_state) VALUES (1, 0, 0.5, NULL, NULL);"
            "INSERT INTO samples (run_id, drone, t, x, flight_state) VALUES (1, 0, 0.6, 0.25, 42);"
            "INSERT INTO timing (run_id, tick, t, loop_period_s, status) VALUES (1, 0, 0.5, NULL, NULL);"),
        SQLITE_OK);
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    auto samples = reader.value().samples(1);
    QVERIFY(samples);
    QCOMPARE(samples.value().size(), std::size_t{2});
    QVERIFY(std::isnan(samples.value()[0].position[0]));
    QVERIFY(std::isnan(samples.value()[0].referencePosition[2]));
    QVERIFY(!samples.value()[0].flightStateKnown);
    QCOMPARE(samples.value()[1].position[0], 0.25);
    QVERIFY(!samples.value()[1].flightStateKnown); // a code this build does not know
    auto timing = reader.value().timing(1);
    QVERIFY(timing);
    QCOMPARE(timing.value().size(), std::size_t{1});
    QVERIFY(std::isnan(timing.value()[0].loopPeriodS));
    QVERIFY(timing.value()[0].status.isNull());
    QCOMPARE(reader.value().lastSampleTime(1).value(), std::optional<double>(0.6));
    QCOMPARE(reader.value().lastSampleTime(2).value(), std::optional<double>());
}

QTEST_GUILESS_MAIN(TestRunSchema)
#include "tst_runschema.moc"

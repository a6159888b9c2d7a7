// The CSV export and the deleting of a run (core/log's RunCsvExporter and RunDeleter, used by
// swarmstation-cli export and the runs browser), judged by the files written and the rows left
// in the store, counted with a connection of the test's own.

#include "RunStoreTestSupport.h"

#include "log/RunCsvExporter.h"
#include "log/RunDeleter.h"
#include "log/RunStore.h"
#include "log/Schema.h"
#include "log/SqliteConnection.h"
#include "log/StudyStore.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <limits>

using namespace swarm;
using namespace swarm::log;
using namespace swarm::log::test;

namespace {

constexpr int kTicks = 40;
constexpr int kDrones = 2;

/// The tables of a run and the column naming the run in each (docs/run-store.md).
const char *const kTables[][2] = {{"runs", "id"},         {"drones", "run_id"}, {"samples", "run_id"},
                                  {"timing", "run_id"},   {"events", "run_id"}, {"radio_packets", "run_id"},
                                  {"telemetry", "run_id"},    {"study_runs", "run_id"}};

qint64 rowsOf(RawDb &raw, const char *table, const char *runColumn, qint64 run)
{
    const QByteArray sql =
        QByteArray("SELECT COUNT(*) FROM ") + table + " WHERE " + runColumn + " = " + QByteArray::number(run);
    return raw.scalar(sql.constData());
}

QStringList linesOf(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

} // namespace

class TestRunExport : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void exportWritesEveryColumnOfTheRun();
    void exportOfAnOlderSchemaHasTheSameColumns();
    void deleteRemovesEveryRowOfThatRunOnly();
    void deleteRefusesARunBeingRecorded();

private:
    qint64 writeRun(RunStore &store, const QString &mission, int offset);
    QString file(const QString &name) const { return m_dir.filePath(name); }

    QTemporaryDir m_dir;
    QString m_db;
    qint64 m_first = 0;
    qint64 m_second = 0;
};

qint64 TestRunExport::writeRun(RunStore &store, const QString &mission, int offset)
{
    auto run = store.startRun(makeRunInfo(mission), makeDrones(kDrones));
    if (!run)
        return 0;
    for (int k = 0; k < kTicks; ++k) {
        for (int d = 0; d < kDrones; ++d) {
            SampleRecord s = makeSample(d, 0.01 * k);
            s.position[0] = 0.1 * offset + 1.0 / (3.0 + k + d); // no short decimal: the digits must survive
            if (k == 7 && d == 1)
                s.velocity[2] = std::numeric_limits<double>::quiet_NaN(); // stored as NULL
            store.record(s);
        }
        store.record(TimingRecord{k, 0.01 * k, 0.01, 0.002, 0.004, 1e-4, QStringLiteral("ok")});
    }
    store.record(EventRecord{0.2, 1, QStringLiteral("safety.geofence"), QStringLiteral("cf1 at 2.1 m, \"outside\"")});
    const std::uint8_t setpoint[] = {0x30, 0x00, 0xff, static_cast<std::uint8_t>(offset)};
    store.record(RadioPacketRecord::make(0.01, 1, PacketDirection::Up, setpoint, sizeof setpoint));
    store.record(TelemetryRecord{0, 0.1, std::numeric_limits<double>::quiet_NaN(), 100.0, -1});
    store.record(TelemetryRecord{0, 0.2, 4.05, 96.5, 3, 0x7});
    store.finishRun();
    return run.value();
}

void TestRunExport::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_db = file(QStringLiteral("runs.db"));
    RunStore store;
    QVERIFY(store.open(m_db));
    m_first = writeRun(store, QStringLiteral("first"), 1);
    m_second = writeRun(store, QStringLiteral("second"), 2);
    QVERIFY(m_first > 0 && m_second > 0);
    store.close();
    // Both runs are cells of a study: its rows are the run's rows too (docs/run-store.md).
    auto studies = StudyStore::open(m_db);
    QVERIFY(studies);
    auto study = studies.value().createStudy(QStringLiteral("export"), QStringLiteral("swarmstation-cli study"));
    QVERIFY(study);
    QVERIFY(studies.value().addRun(study.value(), m_first, {QStringLiteral("first"), QStringLiteral("consensus"), 2, 7, true}));
    QVERIFY(studies.value().addRun(study.value(), m_second, {QStringLiteral("second"), QStringLiteral("consensus"), 2, 8, false}));
}

void TestRunExport::exportWritesEveryColumnOfTheRun()
{
    const QString dir = file(QStringLiteral("export/first"));
    auto exported = RunCsvExporter::exportRun(m_db, m_first, dir);
    QVERIFY2(exported, qPrintable(exported ? QString() : exported.error().toString()));

    // Every column of docs/run-store.md (schema version 5), in the schema's order.
    const char *const headers[][2] = {
        {"runs", "id,started_at,mission_name,mission_json,controller,parameters_json,software_version,status,ended_at"},
        {"drones", "run_id,drone,name,uri,rigid_body_id"},
        {"samples",
         "run_id,drone,t,x,y,z,vx,vy,vz,yaw,ref_x,ref_y,ref_z,ref_vx,ref_vy,ref_vz,cmd_roll_deg,"
         "cmd_pitch_deg,cmd_yaw_rate_dps,cmd_thrust,flight_state"},
        {"timing", "run_id,tick,t,loop_period_s,controller_s,latency_s,residual,status,share_messages,shares_lost"},
        {"events", "id,run_id,t,drone,kind,message"},
        {"radio_packets", "run_id,t,drone,direction,bytes"},
        {"telemetry", "run_id,drone,t,battery_v,link_quality_pct,supervisor_state,supervisor_known"},
        {"study_runs", "study_id,run_id,mission,controller,drones,seed,faults"},
    };
    RawDb raw(m_db);
    QCOMPARE(exported.value().size(), std::size(headers));
    for (std::size_t i = 0; i < std::size(headers); ++i) {
        const QString name = QLatin1String(headers[i][0]) + QStringLiteral(".csv");
        const QStringList lines = linesOf(QDir(dir).filePath(name));
        QVERIFY2(!lines.isEmpty(), qPrintable(name));
        QCOMPARE(lines.constFirst(), QLatin1String(headers[i][1]));
        const qint64 stored = rowsOf(raw, kTables[i][0], kTables[i][1], m_first);
        QVERIFY2(stored > 0, kTables[i][0]);
        QCOMPARE(qint64(lines.size() - 1), stored);
        QCOMPARE(exported.value()[i].fileName, name);
        QCOMPARE(exported.value()[i].rows, stored);
        for (const QString &line : lines) // one field per column, none of the other run's rows
            QVERIFY2(!line.contains(QStringLiteral("second")), qPrintable(line));
    }

    // A sample's x reads back to the very double in the store; NULL is an empty field.
    const QStringList samples = linesOf(QDir(dir).filePath(QStringLiteral("samples.csv")));
    const QStringList row = samples.at(1 + 7 * kDrones + 1).split(QLatin1Char(','));
    QCOMPARE(row.size(), 21);
    QCOMPARE(row.at(1), QStringLiteral("1"));
    QCOMPARE(row.at(3).toDouble(), 0.1 + 1.0 / (3.0 + 7 + 1));
    QVERIFY(row.at(8).isEmpty());              // vz
    QCOMPARE(row.at(20), QStringLiteral("4")); // formation
    const QStringList telemetry = linesOf(QDir(dir).filePath(QStringLiteral("telemetry.csv")));
    QCOMPARE(telemetry.at(1), QStringLiteral("%1,0,0.1,,100,,").arg(m_first));
    QCOMPARE(telemetry.at(2), QStringLiteral("%1,0,0.2,4.05,96.5,3,7").arg(m_first));
    QVERIFY(linesOf(QDir(dir).filePath(QStringLiteral("events.csv")))
                .at(1)
                .endsWith(QStringLiteral(",safety.geofence,\"cf1 at 2.1 m, \"\"outside\"\"\"")));
    QVERIFY(linesOf(QDir(dir).filePath(QStringLiteral("radio_packets.csv")))
                .at(1)
                .endsWith(QStringLiteral(",0.01,1,up,3000ff01")));
    QCOMPARE(linesOf(QDir(dir).filePath(QStringLiteral("study_runs.csv"))).at(1),
             QStringLiteral("1,%1,first,consensus,2,7,1").arg(m_first));

    // README.txt names every column with its unit, and the flight state codes.
    const QString readme = linesOf(QDir(dir).filePath(QStringLiteral("README.txt"))).join(QLatin1Char('\n'));
    for (const auto &header : headers) {
        for (const QString &column : QString::fromLatin1(header[1]).split(QLatin1Char(',')))
            QVERIFY2(readme.contains(QStringLiteral("\n  ") + column), qPrintable(column));
    }
    for (const char *unit : {"s since run start", "m/s", "deg/s", "rad", "0..65535", "pm.vbat, V", "%"})
        QVERIFY2(readme.contains(QLatin1String(unit)), unit);
    QVERIFY(readme.contains(QStringLiteral("\n   4 formation")));
    QVERIFY(readme.contains(QStringLiteral("\n  10 crashed")));
    QCOMPARE(RunCsvExporter::fileNames().size(), qsizetype(std::size(headers) + 1));
    for (const QString &name : RunCsvExporter::fileNames())
        QVERIFY2(QFile::exists(QDir(dir).filePath(name)), qPrintable(name));
}

void TestRunExport::exportOfAnOlderSchemaHasTheSameColumns()
{
    // A schema v1 file, as the first release wrote it: no telemetry table.
    const QString path = file(QStringLiteral("v1.db"));
    {
        auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadWriteCreate);
        QVERIFY(db);
        const std::vector<Migration> v1(builtInMigrations().begin(), builtInMigrations().begin() + 1);
        QVERIFY(migrate(db.value(), v1));
    }
    QCOMPARE(
        RawDb(path).exec(
            "INSERT INTO runs (started_at, mission_name, status) VALUES ('2026-01-01T00:00:00Z', 'old', 'finished');"
            "INSERT INTO samples (run_id, drone, t, x, flight_state) VALUES (1, 0, 0.5, 0.25, 1);"),
        SQLITE_OK);
    const QString dir = file(QStringLiteral("export/v1"));
    auto exported = RunCsvExporter::exportRun(path, 1, dir);
    QVERIFY2(exported, qPrintable(exported ? QString() : exported.error().toString()));
    const QStringList telemetry = linesOf(QDir(dir).filePath(QStringLiteral("telemetry.csv")));
    QCOMPARE(
        telemetry,
        QStringList{QStringLiteral("run_id,drone,t,battery_v,link_quality_pct,supervisor_state,supervisor_known")});
    QCOMPARE(linesOf(QDir(dir).filePath(QStringLiteral("samples.csv"))).at(1),
             QStringLiteral("1,0,0.5,0.25,,,,,,,,,,,,,,,,,1"));

    auto deleted = RunDeleter::deleteRun(path, 1);
    QVERIFY2(deleted, qPrintable(deleted ? QString() : deleted.error().toString()));
    QCOMPARE(deleted.value(), qint64{2});
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM runs") + raw.scalar("SELECT COUNT(*) FROM samples"), qint64{0});
}

void TestRunExport::deleteRemovesEveryRowOfThatRunOnly()
{
    const QString path = file(QStringLiteral("delete.db"));
    QVERIFY(QFile::copy(m_db, path));
    RawDb raw(path);
    std::vector<qint64> first, second;
    qint64 total = 0;
    for (const auto &table : kTables) {
        first.push_back(rowsOf(raw, table[0], table[1], m_first));
        second.push_back(rowsOf(raw, table[0], table[1], m_second));
        QVERIFY2(first.back() > 0, table[0]);
        total += first.back();
    }
    auto deleted = RunDeleter::deleteRun(path, m_first);
    QVERIFY2(deleted, qPrintable(deleted ? QString() : deleted.error().toString()));
    QCOMPARE(deleted.value(), total);
    for (std::size_t i = 0; i < std::size(kTables); ++i) {
        QVERIFY2(rowsOf(raw, kTables[i][0], kTables[i][1], m_first) == 0, kTables[i][0]);
        QVERIFY2(rowsOf(raw, kTables[i][0], kTables[i][1], m_second) == second[i], kTables[i][0]);
    }
    QCOMPARE(raw.text("PRAGMA integrity_check"), QStringLiteral("ok"));

    auto again = RunDeleter::deleteRun(path, m_first);
    QVERIFY(!again);
    QCOMPARE(again.error().where, path);
    QVERIFY2(again.error().what.contains(QStringLiteral("no run %1").arg(m_first)),
             qPrintable(again.error().toString()));
}

void TestRunExport::deleteRefusesARunBeingRecorded()
{
    const QString path = file(QStringLiteral("running.db"));
    RunStore store;
    QVERIFY(store.open(path));
    auto running = store.startRun(makeRunInfo(QStringLiteral("running")), makeDrones(1));
    QVERIFY(running);
    QVERIFY(store.record(makeSample(0, 0.0)));
    QVERIFY(store.flush());
    auto refused = RunDeleter::deleteRun(path, running.value());
    QVERIFY(!refused);
    QVERIFY2(refused.error().what.contains(QStringLiteral("still being recorded")),
             qPrintable(refused.error().toString()));
    RawDb raw(path);
    QCOMPARE(rowsOf(raw, "runs", "id", running.value()), qint64{1});
    QCOMPARE(rowsOf(raw, "samples", "run_id", running.value()), qint64{1});
    QCOMPARE(rowsOf(raw, "drones", "run_id", running.value()), qint64{1});
}

QTEST_GUILESS_MAIN(TestRunExport)
#include "tst_runexport.moc"

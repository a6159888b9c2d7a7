// The studies of a run store (core/log/StudyStore, docs/study.md "The study in the store"): the
// schema step that adds them, the rows a study writes and reads, errors that name what is
// missing, and several writers on one file. Judged by the rows in the file, counted with a
// connection of the test's own (RawDb).

#include "RunStoreTestSupport.h"

#include "log/RunReader.h"
#include "log/RunStore.h"
#include "log/Schema.h"
#include "log/SqliteConnection.h"
#include "log/StudyStore.h"

#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <limits>
#include <thread>
#include <vector>

using namespace swarm;
using namespace swarm::log;
using namespace swarm::log::test;

namespace {

/// A file as the previous release wrote it (schema version 4) with one finished run that has a
/// timing row.
void writeVersion4File(const QString &path)
{
    {
        auto db = SqliteConnection::open(path, SqliteConnection::Mode::ReadWriteCreate);
        QVERIFY(db);
        const std::vector<Migration> v4(builtInMigrations().begin(), builtInMigrations().begin() + 4);
        QVERIFY(migrate(db.value(), v4));
    }
    QCOMPARE(RawDb(path).exec("INSERT INTO runs (started_at, mission_name, controller, status) "
                              "VALUES ('2026-11-01T10:00:00Z', 'old-square', 'cgmres-mpc', 'finished');"
                              "INSERT INTO drones (run_id, drone, name) VALUES (1, 0, 'cf0');"
                              "INSERT INTO timing (run_id, tick, t, controller_s, status) VALUES (1, 0, 0.01, 0.002, 'ok');"),
             SQLITE_OK);
}

qint64 startFinishedRun(RunStore &store, const QString &mission)
{
    auto run = store.startRun(makeRunInfo(mission), makeDrones(2));
    if (!run || !store.finishRun())
        return 0;
    return run.value();
}

QString errorText(const Status &status) { return status ? QString() : status.error().toString(); }

} // namespace

class TestStudyStore : public QObject
{
    Q_OBJECT

private slots:
    void migrationFromVersion4KeepsTheRuns();
    void studiesAndTheirRunsAreStoredAndRead();
    void unknownStudyIsNamed();
    void badCellOrRunIsRefused();
    void readOnlyOpenOfAnOlderFileHasNoStudies();
    void parallelWritersOpenOneFreshFile();

private:
    QTemporaryDir m_dir;
    QString file(const char *name) const { return m_dir.filePath(QString::fromLatin1(name)); }
};

void TestStudyStore::migrationFromVersion4KeepsTheRuns()
{
    const QString path = file("v4.db");
    writeVersion4File(path);
    {
        auto store = StudyStore::open(path);
        QVERIFY2(store, qPrintable(store ? QString() : store.error().toString()));
        QVERIFY(store.value().studies().value().empty());
    }
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT MAX(version) FROM schema_version"), qint64{5});
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM runs"), qint64{1});
    QCOMPARE(raw.text("SELECT mission_name FROM runs WHERE id = 1"), QStringLiteral("old-square"));
    QCOMPARE(raw.text("SELECT status FROM runs WHERE id = 1"), QStringLiteral("finished"));
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM drones WHERE run_id = 1"), qint64{1});
    // The old timing row keeps its values; the new columns are NULL there (not recorded).
    QCOMPARE(raw.text("SELECT status FROM timing WHERE run_id = 1"), QStringLiteral("ok"));
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM timing WHERE share_messages IS NULL AND shares_lost IS NULL"), qint64{1});
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM studies") + raw.scalar("SELECT COUNT(*) FROM study_runs"), qint64{0});
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    QCOMPARE(reader.value().listRuns().value().size(), std::size_t{1});
}

void TestStudyStore::studiesAndTheirRunsAreStoredAndRead()
{
    const QString path = file("study.db");
    RunStore runs;
    QVERIFY(runs.open(path));
    const qint64 a = startFinishedRun(runs, QStringLiteral("square"));
    const qint64 b = startFinishedRun(runs, QStringLiteral("square"));
    const qint64 c = startFinishedRun(runs, QStringLiteral("line"));
    QVERIFY(a > 0 && b > 0 && c > 0);

    auto opened = StudyStore::open(path);
    QVERIFY2(opened, qPrintable(opened ? QString() : opened.error().toString()));
    StudyStore &store = opened.value();
    auto first = store.createStudy(QStringLiteral("first"), QStringLiteral("swarmstation-cli study --seeds 2"));
    auto second = store.createStudy(QStringLiteral("second"), QString());
    QVERIFY(first && second);
    const std::uint64_t bigSeed = std::numeric_limits<std::uint64_t>::max() - 3; // beyond int64
    const StudyCell cellB{QStringLiteral("square"), QStringLiteral("centralized_mpc"), 4, bigSeed, false};
    const StudyCell cellA{QStringLiteral("square"), QStringLiteral("decentralized_mpc"), 4, 1, true};
    const Status addedB = store.addRun(first.value(), b, cellB);
    QVERIFY2(addedB, qPrintable(errorText(addedB)));
    QVERIFY(store.addRun(first.value(), a, cellA));
    QVERIFY(store.addRun(second.value(), c, {QStringLiteral("line"), QStringLiteral("consensus"), 2, 9, false}));
    QVERIFY(store.finishStudy(first.value(), true));
    QVERIFY(store.finishStudy(second.value(), false));

    // The rows as another process sees them.
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM studies"), qint64{2});
    QCOMPARE(raw.text(("SELECT status FROM studies WHERE id = " + QByteArray::number(first.value())).constData()),
             QStringLiteral("finished"));
    QCOMPARE(raw.text(("SELECT status FROM studies WHERE id = " + QByteArray::number(second.value())).constData()),
             QStringLiteral("aborted"));
    QCOMPARE(raw.text(("SELECT controller FROM study_runs WHERE run_id = " + QByteArray::number(a)).constData()),
             QStringLiteral("decentralized_mpc"));
    QCOMPARE(raw.scalar(("SELECT faults FROM study_runs WHERE run_id = " + QByteArray::number(a)).constData()), qint64{1});
    QVERIFY(raw.text("SELECT started_at FROM studies WHERE name = 'first'").endsWith(QLatin1Char('Z')));

    // Read back by a read-only store: newest first, runs in the order added.
    auto reading = StudyStore::openReadOnly(path);
    QVERIFY(reading);
    auto studies = reading.value().studies();
    QVERIFY(studies);
    QCOMPARE(studies.value().size(), std::size_t{2});
    QCOMPARE(studies.value()[0].name, QStringLiteral("second"));
    QCOMPARE(studies.value()[1].name, QStringLiteral("first"));
    QCOMPARE(studies.value()[1].command, QStringLiteral("swarmstation-cli study --seeds 2"));
    QCOMPARE(studies.value()[1].status, QStringLiteral("finished"));
    QCOMPARE(studies.value()[1].runCount, 2);
    QVERIFY(studies.value()[0].command.isNull());
    auto study = reading.value().study(first.value());
    QVERIFY(study);
    QCOMPARE(study.value().runCount, 2);
    QVERIFY(QDateTime::fromString(study.value().startedAt, Qt::ISODateWithMs).isValid());
    auto members = reading.value().runs(first.value());
    QVERIFY(members);
    QCOMPARE(members.value().size(), std::size_t{2});
    QCOMPARE(members.value()[0].runId, b);
    QCOMPARE(members.value()[0].cell, cellB);
    QCOMPARE(members.value()[1].runId, a);
    QCOMPARE(members.value()[1].cell, cellA);
    // A writable store reads the same.
    QCOMPARE(store.runs(second.value()).value().front().cell.controller, QStringLiteral("consensus"));
}

void TestStudyStore::unknownStudyIsNamed()
{
    const QString path = file("unknown.db");
    auto opened = StudyStore::open(path);
    QVERIFY(opened);
    StudyStore &store = opened.value();
    RunStore runs;
    QVERIFY(runs.open(path));
    const qint64 run = startFinishedRun(runs, QStringLiteral("square"));
    QVERIFY(run > 0);
    const StudyCell cell{QStringLiteral("square"), QStringLiteral("consensus"), 2, 1, false};

    const Status added = store.addRun(42, run, cell);
    QVERIFY(!added);
    QCOMPARE(added.error().where, path);
    QVERIFY2(added.error().what.contains(QStringLiteral("no study 42")), qPrintable(added.error().toString()));
    const auto read = store.runs(42);
    QVERIFY(!read);
    QVERIFY2(read.error().what.contains(QStringLiteral("no study 42")), qPrintable(read.error().toString()));
    const auto info = store.study(42);
    QVERIFY(!info);
    QVERIFY2(info.error().what.contains(QStringLiteral("no study 42")), qPrintable(info.error().toString()));
    const Status finished = store.finishStudy(42, true);
    QVERIFY(!finished);
    QVERIFY2(finished.error().what.contains(QStringLiteral("no study 42")), qPrintable(finished.error().toString()));
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM study_runs") + raw.scalar("SELECT COUNT(*) FROM studies"), qint64{0});
}

void TestStudyStore::badCellOrRunIsRefused()
{
    const QString path = file("badcell.db");
    RunStore runs;
    QVERIFY(runs.open(path));
    const qint64 run = startFinishedRun(runs, QStringLiteral("square"));
    auto opened = StudyStore::open(path);
    QVERIFY(opened);
    StudyStore &store = opened.value();
    auto study = store.createStudy(QStringLiteral("cells"), QString());
    QVERIFY(study);
    const StudyCell good{QStringLiteral("square"), QStringLiteral("potential_field"), 3, 5, false};

    StudyCell noDrones = good;
    noDrones.drones = 0;
    const Status zero = store.addRun(study.value(), run, noDrones);
    QVERIFY(!zero);
    QVERIFY2(zero.error().what.contains(QStringLiteral("drones: 0")), qPrintable(zero.error().toString()));
    StudyCell noMission = good;
    noMission.mission.clear();
    const Status unnamed = store.addRun(study.value(), run, noMission);
    QVERIFY(!unnamed);
    QVERIFY2(unnamed.error().what.contains(QStringLiteral("mission")), qPrintable(unnamed.error().toString()));
    const Status missingRun = store.addRun(study.value(), run + 100, good);
    QVERIFY(!missingRun);
    QVERIFY2(missingRun.error().what.contains(QStringLiteral("no run %1").arg(run + 100)),
             qPrintable(missingRun.error().toString()));
    QVERIFY(store.addRun(study.value(), run, good));
    const Status twice = store.addRun(study.value(), run, good);
    QVERIFY(!twice);
    QVERIFY2(twice.error().what.contains(QStringLiteral("already belongs to study %1").arg(study.value())),
             qPrintable(twice.error().toString()));
    QVERIFY(!store.createStudy(QStringLiteral("  "), QString()));
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM study_runs"), qint64{1});
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM studies"), qint64{1});
}

void TestStudyStore::readOnlyOpenOfAnOlderFileHasNoStudies()
{
    const QString path = file("old-readonly.db");
    writeVersion4File(path);
    auto store = StudyStore::openReadOnly(path);
    QVERIFY2(store, qPrintable(store ? QString() : store.error().toString()));
    auto studies = store.value().studies();
    QVERIFY(studies);
    QVERIFY(studies.value().empty());
    const auto runs = store.value().runs(1);
    QVERIFY(!runs);
    QVERIFY2(runs.error().what.contains(QStringLiteral("no study 1")), qPrintable(runs.error().toString()));
    QVERIFY(!store.value().createStudy(QStringLiteral("refused"), QString()));
    // Never migrated nor written.
    RawDb raw(path);
    QCOMPARE(raw.scalar("SELECT MAX(version) FROM schema_version"), qint64{4});
    QCOMPARE(raw.scalar("SELECT COUNT(*) FROM sqlite_master WHERE name IN ('studies', 'study_runs')"), qint64{0});

    QVERIFY(!StudyStore::openReadOnly(file("absent.db")));
}

void TestStudyStore::parallelWritersOpenOneFreshFile()
{
    // The parallel cells of a study open one file at once, the first of them a fresh one: each
    // migration step re-reads the version under the write lock, so none applies a step twice.
    constexpr int writers = 6;
    for (int round = 0; round < 4; ++round) {
        const QString path = m_dir.filePath(QStringLiteral("parallel-%1.db").arg(round));
        std::atomic<int> ready{0};
        std::vector<QString> failures(writers);
        std::vector<std::thread> threads;
        for (int i = 0; i < writers; ++i) {
            threads.emplace_back([&, i] {
                ++ready;
                while (ready.load() < writers)
                    std::this_thread::yield();
                auto store = StudyStore::open(path);
                if (!store) {
                    failures[static_cast<std::size_t>(i)] = store.error().toString();
                    return;
                }
                auto study = store.value().createStudy(QStringLiteral("writer %1").arg(i), QString());
                if (!study)
                    failures[static_cast<std::size_t>(i)] = study.error().toString();
            });
        }
        for (std::thread &t : threads)
            t.join();
        for (const QString &failure : failures)
            QVERIFY2(failure.isEmpty(), qPrintable(failure));
        RawDb raw(path);
        QCOMPARE(raw.scalar("SELECT COUNT(*) FROM studies"), qint64{writers});
        QCOMPARE(raw.scalar("SELECT COUNT(*) FROM schema_version"), qint64{currentSchemaVersion()});
    }
}

QTEST_GUILESS_MAIN(TestStudyStore)
#include "tst_studystore.moc"

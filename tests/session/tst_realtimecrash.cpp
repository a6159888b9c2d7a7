// A real-time run killed with SIGKILL (docs/architecture.md, Threads: the logger commits batches at
// most RunStoreOptions::maxBatchLatency apart, so a crash loses at most that much): the file passes
// PRAGMA integrity_check, the samples reach to within 1 s of the kill, and the next RunStore to
// open the file marks the run 'aborted'.

#include "log/RunReader.h"
#include "log/RunStore.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

using namespace swarm;

class TestRealTimeCrash : public QObject
{
    Q_OBJECT

private slots:
    void killedRunIsIntactAndMarkedAborted();
};

namespace {

/// The id of the store's first run once it has samples; 0 while the file, the run or its
/// samples are not there yet.
qint64 runWithSamples(const QString &db)
{
    if (!QFileInfo::exists(db))
        return 0;
    auto reader = log::RunReader::open(db);
    if (!reader)
        return 0;
    auto runs = reader.value().listRuns();
    if (!runs || runs.value().empty())
        return 0;
    const qint64 id = runs.value().front().id;
    auto count = reader.value().sampleCount(id);
    return count && count.value() > 0 ? id : 0;
}

} // namespace

void TestRealTimeCrash::killedRunIsIntactAndMarkedAborted()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString db = dir.filePath(QStringLiteral("crash.db"));

    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_DATA_HOME"), dir.filePath(QStringLiteral("xdg")));
    process.setProcessEnvironment(env);
    const QDateTime launched = QDateTime::currentDateTimeUtc();
    QElapsedTimer clock;
    clock.start();
    process.start(QStringLiteral(SWARM_CLI), {QStringLiteral("simulate"), QStringLiteral("--realtime"), QStringLiteral("--db"), db});
    QVERIFY2(process.waitForStarted(10000), qPrintable(process.errorString()));

    // About 3 s into the flight, and only once samples are in the file.
    qint64 runId = 0;
    while ((runId == 0 || clock.elapsed() < 3000) && clock.elapsed() < 30000) {
        QTest::qWait(100);
        QVERIFY2(process.state() == QProcess::Running, qPrintable(QString::fromUtf8(process.readAllStandardError())));
        if (runId == 0)
            runId = runWithSamples(db);
    }
    QVERIFY2(runId > 0, "no samples in the run store within 30 s");
    const double killedAfter = static_cast<double>(clock.elapsed()) / 1000.0; // s since launch
    process.kill(); // SIGKILL: no handler runs, no last batch is written
    QVERIFY(process.waitForFinished(10000));
    QCOMPARE(process.exitStatus(), QProcess::CrashExit);

    auto reader = log::RunReader::open(db);
    QVERIFY2(reader, qPrintable(reader ? QString() : reader.error().toString()));
    auto integrity = reader.value().integrityCheck();
    QVERIFY(integrity);
    QCOMPARE(integrity.value(), QStringLiteral("ok"));
    auto run = reader.value().run(runId);
    QVERIFY(run);
    QCOMPARE(run.value().status, log::RunStatus::Running); // nobody has said otherwise yet

    // Run time 0 is (within milliseconds) when the run row was written: the start-up before it
    // (process, mission, store, schema) does not count as flight.
    const double startUp = static_cast<double>(launched.msecsTo(run.value().info.startedAt)) / 1000.0;
    const double flownWhenKilled = killedAfter - startUp;
    auto samples = reader.value().samples(runId);
    QVERIFY(samples);
    QVERIFY(!samples.value().empty());
    double lastSample = 0.0;
    for (const log::SampleRecord &s : samples.value())
        lastSample = std::max(lastSample, s.t);
    qInfo("start-up %.3f s, killed %.3f s after launch = %.3f s into the run; last sample at t = %.3f s (%.3f s lost); %zu samples",
          startUp, killedAfter, flownWhenKilled, lastSample, flownWhenKilled - lastSample, samples.value().size());
    QVERIFY2(startUp >= 0.0 && startUp < 10.0, qPrintable(QString::number(startUp)));
    QVERIFY2(lastSample >= flownWhenKilled - 1.0, "more than 1 s of samples lost");
    QVERIFY2(lastSample <= flownWhenKilled + 0.1, "samples later than the kill: the run clock is not the wall clock");
    // At 100 Hz with 4 drones, the samples cover the flight without gaps.
    QVERIFY2(static_cast<double>(samples.value().size()) >= 4 * 100 * (lastSample - 1.0), qPrintable(QString::number(samples.value().size())));

    {
        log::RunStore store;
        QVERIFY(store.open(db));
        QCOMPARE(store.abortedOnOpen(), 1);
        store.close();
    }
    auto after = log::RunReader::open(db);
    QVERIFY(after);
    auto aborted = after.value().run(runId);
    QVERIFY(aborted);
    QCOMPARE(aborted.value().status, log::RunStatus::Aborted);
    QVERIFY(aborted.value().endedAt.isValid());
    auto check = after.value().integrityCheck();
    QVERIFY(check);
    QCOMPARE(check.value(), QStringLiteral("ok"));
}

QTEST_GUILESS_MAIN(TestRealTimeCrash)
#include "tst_realtimecrash.moc"

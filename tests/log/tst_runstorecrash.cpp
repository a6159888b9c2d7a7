// Crash safety: a writer killed with SIGKILL mid-run leaves a consistent file, its run is marked
// aborted on the next open, and at most ~1 s of samples is missing.

#include "RunStoreTestSupport.h"

#include "log/RunReader.h"
#include "log/RunStore.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <thread>

using namespace swarm;
using namespace swarm::log;
using namespace swarm::log::test;

class TestRunStoreCrash : public QObject
{
    Q_OBJECT

private slots:
    void killedWriterLosesAtMostOneSecond();

private:
    QTemporaryDir m_dir;
};

void TestRunStoreCrash::killedWriterLosesAtMostOneSecond()
{
    const QString path = m_dir.filePath(QStringLiteral("crash.db"));
    QProcess child;
    child.setProcessChannelMode(QProcess::SeparateChannels);
    child.start(QStringLiteral(SWARM_CRASH_WRITER), {path});
    QVERIFY2(child.waitForStarted(5000), qPrintable(child.errorString()));
    QVERIFY2(child.waitForReadyRead(10000), child.readAllStandardError().constData());
    QElapsedTimer sinceStart;
    sinceStart.start();
    const QByteArray line = child.readLine().trimmed();
    QVERIFY2(line.startsWith("started "), line.constData());
    const qint64 runId = line.mid(8).toLongLong();
    QVERIFY(runId > 0);

    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    child.kill(); // SIGKILL on Unix: no destructor, no final commit
    const double killT = static_cast<double>(sinceStart.elapsed()) / 1000.0;
    QVERIFY(child.waitForFinished(5000));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);

    {
        // What survived before any recovery: the committed WAL frames.
        auto reader = RunReader::open(path);
        QVERIFY2(reader, qPrintable(reader ? QString() : reader.error().toString()));
        QCOMPARE(reader.value().integrityCheck().value(), QStringLiteral("ok"));
        QCOMPARE(reader.value().run(runId).value().status, RunStatus::Running);
    }

    RunStore store;
    QVERIFY(store.open(path));
    QCOMPARE(store.abortedOnOpen(), 1);
    store.close();

    auto reader = RunReader::open(path);
    QVERIFY(reader);
    QCOMPARE(reader.value().integrityCheck().value(), QStringLiteral("ok"));
    const RunSummary run = reader.value().run(runId).value();
    QCOMPARE(run.status, RunStatus::Aborted);
    QVERIFY(run.endedAt.isValid());
    const auto samples = reader.value().samples(runId).value();
    QVERIFY(!samples.empty());
    const double lastT = samples.back().t;
    const qint64 count = static_cast<qint64>(samples.size());
    const qint64 required = static_cast<qint64>((killT - 1.0) * 100.0) * 4;
    qInfo("killed at %.3f s: %lld samples survived (last t = %.3f s, lost %.3f s); required >= %lld",
          killT, static_cast<long long>(count), lastT, killT - lastT, static_cast<long long>(required));
    QVERIFY(lastT >= killT - 1.0);
    QVERIFY(count >= required);
    QVERIFY(reader.value().timing(runId).value().size() >= static_cast<std::size_t>(required / 4));
    bool abortEvent = false;
    const std::vector<EventRecord> events = reader.value().events(runId).value();
    for (const EventRecord &e : events)
        abortEvent = abortEvent || e.kind == QStringLiteral("run.aborted");
    QVERIFY(abortEvent);
    // ended_at = started_at + last sample time, so the run's duration is still known.
    const double duration = static_cast<double>(run.info.startedAt.msecsTo(run.endedAt)) / 1000.0;
    QVERIFY(std::abs(duration - lastT) < 0.01);
}

QTEST_GUILESS_MAIN(TestRunStoreCrash)
#include "tst_runstorecrash.moc"

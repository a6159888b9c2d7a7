// A read-only or locked database never blocks or crashes the caller: failures are counted,
// visible in lastError() and logged as events once the file accepts writes again.

#include "RunStoreTestSupport.h"

#include "log/RunReader.h"
#include "log/RunStore.h"

#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <unistd.h>

#include <thread>

using namespace swarm;
using namespace swarm::log;
using namespace swarm::log::test;
using namespace std::chrono_literals;

class TestRunStoreFailures : public QObject
{
    Q_OBJECT

private slots:
    void readOnlyFileSurfacesTheErrorAndNeverBlocks();
    void lockedDatabaseIsCountedAndRecovers();
    void closeIsBoundedWhileLocked();

private:
    QTemporaryDir m_dir;
    QString file(const char *name) const { return m_dir.filePath(QString::fromLatin1(name)); }
};

void TestRunStoreFailures::readOnlyFileSurfacesTheErrorAndNeverBlocks()
{
    const QString original = file("original.db");
    {
        RunStore store;
        QVERIFY(store.open(original));
        QVERIFY(store.startRun(makeRunInfo(QStringLiteral("ro")), makeDrones(1)));
        QVERIFY(store.record(makeSample(0, 0.0)));
        QVERIFY(store.finishRun());
    }
    const QString copy = file("readonly.db");
    QVERIFY(QFile::copy(original, copy));
    QVERIFY(QFile::setPermissions(copy, QFileDevice::ReadOwner | QFileDevice::ReadGroup | QFileDevice::ReadOther));
    // root ignores 0444; the immutable attribute stops root too. Undo it on every exit path.
    bool immutable = false;
    if (::geteuid() == 0)
        immutable = QProcess::execute(QStringLiteral("chattr"), {QStringLiteral("+i"), copy}) == 0;
    const auto undo = qScopeGuard([&] {
        if (immutable)
            QProcess::execute(QStringLiteral("chattr"), {QStringLiteral("-i"), copy});
    });
    // Last resort when running as root without chattr: SQLite's own read-only URI.
    const QString target = ::geteuid() == 0 && !immutable ? QStringLiteral("file:") + copy + QStringLiteral("?mode=ro")
                                                          : copy;

    RunStore store;
    const Status opened = store.open(target);
    QVERIFY(!opened);
    QVERIFY2(opened.error().toString().contains(copy), qPrintable(opened.error().toString()));
    QVERIFY2(opened.error().what.contains(QStringLiteral("read-only")), qPrintable(opened.error().toString()));
    QVERIFY(store.lastError());
    QVERIFY(!store.startRun(makeRunInfo(QStringLiteral("ro2")), {}));

    QElapsedTimer clock;
    clock.start();
    for (int i = 0; i < 10000; ++i)
        QVERIFY(!store.record(makeSample(i % 4, 0.01 * i)));
    QVERIFY2(clock.elapsed() < 100, "record() must not block on a read-only store");
    QCOMPARE(store.stats().dropped, quint64{10000});

    // The original content is intact and still readable.
    auto reader = RunReader::open(copy);
    QVERIFY2(reader, qPrintable(reader ? QString() : reader.error().toString()));
    QCOMPARE(reader.value().listRuns().value().size(), std::size_t{1});
}

void TestRunStoreFailures::lockedDatabaseIsCountedAndRecovers()
{
    const QString path = file("locked.db");
    RunStore store;
    QVERIFY(store.open(path));
    const qint64 runId = store.startRun(makeRunInfo(QStringLiteral("locked")), makeDrones(4)).value();

    RawDb other(path);
    QCOMPARE(other.exec("BEGIN EXCLUSIVE"), SQLITE_OK);

    // One second of a 4-drone, 100 Hz flight while the file is locked: every call returns at once.
    QElapsedTimer clock;
    clock.start();
    qint64 slowestNs = 0;
    for (int tick = 0; tick < 100; ++tick) {
        for (int d = 0; d < 4; ++d) {
            QElapsedTimer call;
            call.start();
            QVERIFY(store.record(makeSample(d, 0.01 * tick)));
            slowestNs = std::max(slowestNs, call.nsecsElapsed());
        }
        std::this_thread::sleep_for(10ms);
    }
    qInfo("slowest record() while locked: %lld us", static_cast<long long>(slowestNs / 1000));
    QVERIFY(slowestNs < 20'000'000); // 20 ms: far below any busy timeout, i.e. never waited on sqlite
    QVERIFY(store.stats().writeErrors > 0);
    QCOMPARE(store.stats().written, quint64{0});
    const auto error = store.lastError();
    QVERIFY(error);
    QCOMPARE(error->where, path);
    QVERIFY2(error->what.contains(QStringLiteral("locked")) || error->what.contains(QStringLiteral("busy")),
             qPrintable(error->toString()));

    QCOMPARE(other.exec("COMMIT"), SQLITE_OK);
    QVERIFY(store.flush());
    QCOMPARE(store.stats().written, quint64{400});
    QCOMPARE(store.stats().lost, quint64{0});
    QVERIFY(store.finishRun());

    auto reader = RunReader::open(path);
    QVERIFY(reader);
    QCOMPARE(reader.value().sampleCount(runId).value(), qint64{400});
    bool errorEvent = false;
    const std::vector<EventRecord> events = reader.value().events(runId).value();
    for (const EventRecord &e : events)
        errorEvent = errorEvent || e.kind == QStringLiteral("log.write_error");
    QVERIFY2(errorEvent, "the lock failure is recorded in the run itself");
}

void TestRunStoreFailures::closeIsBoundedWhileLocked()
{
    const QString path = file("closelocked.db");
    RunStoreOptions options;
    options.shutdownTimeout = 500ms;
    RunStore store(options);
    QVERIFY(store.open(path));
    QVERIFY(store.startRun(makeRunInfo(QStringLiteral("close")), makeDrones(1)));
    RawDb other(path);
    QCOMPARE(other.exec("BEGIN EXCLUSIVE"), SQLITE_OK);
    for (int i = 0; i < 100; ++i)
        QVERIFY(store.record(makeSample(0, 0.01 * i)));
    QElapsedTimer clock;
    clock.start();
    store.close();
    qInfo("close() with the file locked took %lld ms", static_cast<long long>(clock.elapsed()));
    QVERIFY(clock.elapsed() < 1500);
    QCOMPARE(store.stats().lost, quint64{100});
    QVERIFY(!store.record(makeSample(0, 2.0)));
    QCOMPARE(other.exec("COMMIT"), SQLITE_OK);
}

QTEST_GUILESS_MAIN(TestRunStoreFailures)
#include "tst_runstorefailures.moc"

// RunStore and RunReader: round trip of every table, batching, queue overflow, the ingest hook.

#include "RunStoreTestSupport.h"

#include "log/IngestBenchmark.h"
#include "log/RunReader.h"
#include "log/RunStore.h"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>

#include <thread>

using namespace swarm;
using namespace swarm::log;
using namespace swarm::log::test;
using namespace std::chrono_literals;

class TestRunStore : public QObject
{
    Q_OBJECT

private slots:
    void roundTripEveryTable();
    void startedAtDefaultsToNowUtc();
    void batchingMakesRowsVisible_data();
    void batchingMakesRowsVisible();
    void rowsBecomeVisibleWithoutFlush();
    void queueOverflowDropsAndCountsExactly();
    void recordWithoutRunIsDropped();
    void readerErrorsNameTheFile();
    void ingestHookReportsAFigure();

private:
    QTemporaryDir m_dir;
    QString file(const char *name) const { return m_dir.filePath(QString::fromLatin1(name)); }
};

void TestRunStore::roundTripEveryTable()
{
    const QString path = file("roundtrip.db");
    qint64 runId = 0;
    std::vector<SampleRecord> written;
    {
        RunStore store;
        QVERIFY2(store.open(path), qPrintable(store.lastError() ? store.lastError()->toString() : QString()));
        auto run = store.startRun(makeRunInfo(QStringLiteral("square-4")), makeDrones(2));
        QVERIFY(run);
        runId = run.value();
        QCOMPARE(store.currentRunId(), runId);
        for (int k = 0; k < 50; ++k) {
            for (int d = 0; d < 2; ++d) {
                SampleRecord s = makeSample(d, 0.01 * k);
                s.flightState = k < 10 ? FlightState::TakingOff : FlightState::InFormation;
                QVERIFY(store.record(s));
                written.push_back(s);
            }
            QVERIFY(store.record(TimingRecord{k, 0.01 * k, 0.0100 + 1e-5 * k, 0.0031, 0.012, 1e-4 * k,
                                              k == 7 ? QStringLiteral("max_iter") : QStringLiteral("ok"), 12 + k,
                                              k % 3}));
        }
        QVERIFY(store.record(EventRecord{0.05, std::nullopt, QStringLiteral("mission.start"), QStringLiteral("takeoff all")}));
        QVERIFY(store.record(EventRecord{0.25, 1, QStringLiteral("safety.geofence"), QStringLiteral("cf1 at 2.1 m from centre")}));
        const std::uint8_t setpoint[] = {0x30, 0x00, 0x00, 0x20, 0x40, 0x00, 0x00, 0xa0, 0xc0, 0x00, 0x00, 0x00, 0x00, 0x98, 0x94};
        QVERIFY(store.record(RadioPacketRecord::make(0.01, 0, PacketDirection::Up, setpoint, sizeof setpoint)));
        const std::uint8_t ack[] = {0xff};
        QVERIFY(store.record(RadioPacketRecord::make(0.011, 0, PacketDirection::Down, ack, sizeof ack)));
        QVERIFY(store.record(TelemetryRecord{1, 0.1, std::numeric_limits<double>::quiet_NaN(), 100.0, -1}));
        // supervisor.info is a 16-bit field (supervisor.c): bits 9 and 11 must survive the store.
        QVERIFY(store.record(TelemetryRecord{1, 0.2, 4.05, 96.5, 0x0A5B, 0x07FF}));
        QVERIFY(store.finishRun());
        const RunStoreStats stats = store.stats();
        QCOMPARE(stats.accepted, quint64{100 + 50 + 2 + 2 + 2});
        QCOMPARE(stats.written, stats.accepted);
        QCOMPARE(stats.dropped, quint64{0});
        QCOMPARE(stats.writeErrors, quint64{0});
    }

    auto reader = RunReader::open(path);
    QVERIFY2(reader, qPrintable(reader ? QString() : reader.error().toString()));
    RunReader &r = reader.value();
    QCOMPARE(r.integrityCheck().value(), QStringLiteral("ok"));

    auto runs = r.listRuns();
    QVERIFY(runs);
    QCOMPARE(runs.value().size(), std::size_t{1});
    const RunSummary &run = runs.value().front();
    const RunInfo expected = makeRunInfo(QStringLiteral("square-4"));
    QCOMPARE(run.id, runId);
    QCOMPARE(run.info.startedAt, expected.startedAt);
    QCOMPARE(run.info.missionName, expected.missionName);
    QCOMPARE(run.info.missionJson, expected.missionJson);
    QCOMPARE(run.info.controller, expected.controller);
    QCOMPARE(run.info.parametersJson, expected.parametersJson);
    QCOMPARE(run.info.softwareVersion, expected.softwareVersion);
    QCOMPARE(run.status, RunStatus::Finished);
    QVERIFY(run.endedAt.isValid());
    QCOMPARE(run.endedAt.timeSpec(), Qt::UTC);

    auto drones = r.drones(runId);
    QVERIFY(drones);
    QCOMPARE(drones.value().size(), std::size_t{2});
    QCOMPARE(drones.value()[1].name, QStringLiteral("cf1"));
    QCOMPARE(drones.value()[1].uri, QStringLiteral("radio://0/80/2M/E7E7E7E701"));
    QCOMPARE(drones.value()[1].rigidBodyId, 11);

    auto samples = r.samples(runId);
    QVERIFY(samples);
    QCOMPARE(samples.value().size(), written.size());
    for (std::size_t i = 0; i < written.size(); ++i) {
        const SampleRecord &a = samples.value()[i];
        const SampleRecord &b = written[i];
        QCOMPARE(a.drone, b.drone);
        QCOMPARE(a.t, b.t);
        QCOMPARE(a.position, b.position);
        QCOMPARE(a.velocity, b.velocity);
        QCOMPARE(a.yaw, b.yaw);
        QCOMPARE(a.referencePosition, b.referencePosition);
        QCOMPARE(a.referenceVelocity, b.referenceVelocity);
        QCOMPARE(a.rollDeg, b.rollDeg);
        QCOMPARE(a.pitchDeg, b.pitchDeg);
        QCOMPARE(a.yawRateDegPerS, b.yawRateDegPerS);
        QCOMPARE(a.thrust, b.thrust);
        QCOMPARE(a.flightState, b.flightState);
    }
    QCOMPARE(r.samples(runId, 1).value().size(), std::size_t{50});

    auto timing = r.timing(runId);
    QVERIFY(timing);
    QCOMPARE(timing.value().size(), std::size_t{50});
    QCOMPARE(timing.value()[7].tick, qint64{7});
    QCOMPARE(timing.value()[7].status, QStringLiteral("max_iter"));
    QCOMPARE(timing.value()[20].loopPeriodS, 0.0100 + 1e-5 * 20);
    QCOMPARE(timing.value()[20].controllerS, 0.0031);
    QCOMPARE(timing.value()[20].latencyS, 0.012);
    QCOMPARE(timing.value()[20].residual, 1e-4 * 20);
    QCOMPARE(timing.value()[20].shareMessages, 32);
    QCOMPARE(timing.value()[20].sharesLost, 2);
    QCOMPARE(RawDb(path).scalar("SELECT SUM(share_messages) FROM timing"), qint64{50 * 12 + 49 * 50 / 2});
    QCOMPARE(RawDb(path).scalar("SELECT SUM(shares_lost) FROM timing"), qint64{49}); // 17 ones and 16 twos

    auto events = r.events(runId);
    QVERIFY(events);
    QCOMPARE(events.value().size(), std::size_t{2});
    QCOMPARE(events.value()[0].kind, QStringLiteral("mission.start"));
    QVERIFY(!events.value()[0].drone);
    QCOMPARE(events.value()[1].drone.value(), 1);
    QCOMPARE(events.value()[1].message, QStringLiteral("cf1 at 2.1 m from centre"));

    auto packets = r.radioPackets(runId);
    QVERIFY(packets);
    QCOMPARE(packets.value().size(), std::size_t{2});
    QCOMPARE(packets.value()[0].direction, PacketDirection::Up);
    QCOMPARE(packets.value()[0].bytes.size(), qsizetype{15});
    QCOMPARE(static_cast<std::uint8_t>(packets.value()[0].bytes[0]), std::uint8_t{0x30});
    QCOMPARE(packets.value()[1].direction, PacketDirection::Down);
    QCOMPARE(packets.value()[1].bytes, QByteArray("\xff", 1));

    auto telemetry = r.telemetry(runId);
    QVERIFY(telemetry);
    QCOMPARE(telemetry.value().size(), std::size_t{2});
    QVERIFY(std::isnan(telemetry.value()[0].batteryVoltage)); // NULL until the log block streams
    QCOMPARE(telemetry.value()[0].supervisorState, -1);
    QCOMPARE(telemetry.value()[1].batteryVoltage, 4.05);
    QCOMPARE(telemetry.value()[1].linkQuality, 96.5);
    QCOMPARE(telemetry.value()[1].supervisorState, 0x0A5B);
    QCOMPARE(telemetry.value()[1].supervisorKnown, 0x07FF);
    QCOMPARE(telemetry.value()[0].supervisorKnown, 0);

    // The file speaks for itself: the flight state lookup joins without our code.
    RawDb raw(path);
    QCOMPARE(raw.text("SELECT f.name FROM samples s JOIN flight_states f ON f.id = s.flight_state "
                      "ORDER BY s.t LIMIT 1"),
             QStringLiteral("taking_off"));
    QCOMPARE(raw.text("PRAGMA journal_mode"), QStringLiteral("wal"));
}

void TestRunStore::startedAtDefaultsToNowUtc()
{
    const QString path = file("now.db");
    RunStore store;
    QVERIFY(store.open(path));
    RunInfo info = makeRunInfo(QStringLiteral("now"));
    info.startedAt = QDateTime();
    const QDateTime before = QDateTime::currentDateTimeUtc().addMSecs(-1);
    QVERIFY(store.startRun(info, {}));
    QVERIFY(store.finishRun(RunStatus::Aborted));
    store.close();
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    const RunSummary run = reader.value().listRuns().value().front();
    QVERIFY(run.info.startedAt >= before);
    QVERIFY(run.info.startedAt <= QDateTime::currentDateTimeUtc());
    QCOMPARE(run.status, RunStatus::Aborted);
    RawDb raw(path);
    QVERIFY(raw.text("SELECT started_at FROM runs").endsWith(QLatin1Char('Z')));
}

void TestRunStore::batchingMakesRowsVisible_data()
{
    QTest::addColumn<int>("rows");
    QTest::addColumn<int>("maxBatchRows");
    QTest::newRow("one batch") << 400 << 20000;
    QTest::newRow("ten batches of 100") << 1000 << 100;
    QTest::newRow("4 drones x 100 Hz x 10 s") << 4000 << 1000;
}

void TestRunStore::batchingMakesRowsVisible()
{
    QFETCH(int, rows);
    QFETCH(int, maxBatchRows);
    const QString path = file("batch.db");
    QFile::remove(path);
    RunStoreOptions options;
    options.maxBatchRows = static_cast<std::size_t>(maxBatchRows);
    RunStore store(options);
    QVERIFY(store.open(path));
    const qint64 runId = store.startRun(makeRunInfo(QStringLiteral("batch")), makeDrones(4)).value();
    for (int i = 0; i < rows; ++i)
        QVERIFY(store.record(makeSample(i % 4, 0.01 * (i / 4))));
    QVERIFY(store.flush());
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    QCOMPARE(reader.value().sampleCount(runId).value(), qint64{rows});
    const RunStoreStats stats = store.stats();
    QCOMPARE(stats.written, quint64(rows));
    QVERIFY(stats.batches >= quint64(rows / maxBatchRows));
    QVERIFY(store.finishRun());
}

void TestRunStore::rowsBecomeVisibleWithoutFlush()
{
    // What bounds the loss on a crash: the logger commits a row within maxBatchLatency (250 ms)
    // even when nobody flushes. That it becomes visible to another connection is checked here;
    // how soon is a benchmark (swarmstation-bench store, docs/benchmarks.md). The 10 s bound only
    // keeps a broken logger from hanging the test.
    const QString path = file("latency.db");
    RunStore store;
    QVERIFY(store.open(path));
    const qint64 runId = store.startRun(makeRunInfo(QStringLiteral("latency")), makeDrones(1)).value();
    for (int i = 0; i < 10; ++i)
        QVERIFY(store.record(makeSample(0, 0.01 * i)));
    QElapsedTimer clock;
    clock.start();
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    while (reader.value().sampleCount(runId).value() < 10 && clock.elapsed() < 10000)
        std::this_thread::sleep_for(5ms);
    QCOMPARE(reader.value().sampleCount(runId).value(), qint64{10});
}

void TestRunStore::queueOverflowDropsAndCountsExactly()
{
    // Another connection holds the write lock, so the logger thread cannot drain: the queue
    // holds exactly its capacity and every further record is dropped and counted.
    const QString path = file("overflow.db");
    RunStoreOptions options;
    options.queueCapacity = 1024;
    RunStore store(options);
    QVERIFY(store.open(path));
    const qint64 runId = store.startRun(makeRunInfo(QStringLiteral("overflow")), makeDrones(4)).value();
    RawDb other(path);
    QCOMPARE(other.exec("BEGIN EXCLUSIVE"), SQLITE_OK);

    int accepted = 0;
    for (int i = 0; i < 5000; ++i)
        accepted += store.record(makeSample(i % 4, 0.01 * (i / 4))) ? 1 : 0;
    QCOMPARE(accepted, 1024);
    QCOMPARE(store.stats().dropped, quint64{5000 - 1024});
    QCOMPARE(store.stats().accepted, quint64{1024});

    QCOMPARE(other.exec("COMMIT"), SQLITE_OK);
    QVERIFY(store.flush());
    std::this_thread::sleep_for(400ms); // the drop event rides on the next batch
    QVERIFY(store.record(makeSample(0, 99.0)));
    QVERIFY(store.flush());
    QCOMPARE(store.stats().lost, quint64{0});

    auto reader = RunReader::open(path);
    QVERIFY(reader);
    QCOMPARE(reader.value().sampleCount(runId).value(), qint64{1025});
    bool dropEvent = false;
    const std::vector<EventRecord> events = reader.value().events(runId).value();
    for (const EventRecord &e : events) {
        if (e.kind == QStringLiteral("log.dropped")) {
            dropEvent = true;
            QVERIFY2(e.message.contains(QStringLiteral("3976")), qPrintable(e.message));
        }
    }
    QVERIFY(dropEvent);
}

void TestRunStore::recordWithoutRunIsDropped()
{
    RunStore closed;
    QVERIFY(!closed.record(makeSample(0, 0.0)));
    QCOMPARE(closed.stats().dropped, quint64{1});
    QVERIFY(!closed.startRun(makeRunInfo(QStringLiteral("x")), {}));

    RunStore store;
    QVERIFY(store.open(file("norun.db")));
    QVERIFY(!store.record(EventRecord{0.0, std::nullopt, QStringLiteral("x"), QString()}));
    QCOMPARE(store.stats().dropped, quint64{1});
    QVERIFY(!store.finishRun());
}

void TestRunStore::readerErrorsNameTheFile()
{
    const QString missing = file("does-not-exist.db");
    auto reader = RunReader::open(missing);
    QVERIFY(!reader);
    QCOMPARE(reader.error().where, missing);

    const QString notAStore = file("empty.db");
    {
        RawDb raw(notAStore);
        QCOMPARE(raw.exec("CREATE TABLE t (x)"), SQLITE_OK);
    }
    auto other = RunReader::open(notAStore);
    QVERIFY(!other);
    QCOMPARE(other.error().where, notAStore);
    QVERIFY2(other.error().what.contains(QStringLiteral("not a run store")), qPrintable(other.error().toString()));

    const QString garbage = file("garbage.db");
    {
        QFile f(garbage);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(8192, 'x'));
    }
    auto bad = RunReader::open(garbage);
    QVERIFY(!bad);
    QVERIFY2(bad.error().toString().contains(garbage), qPrintable(bad.error().toString()));
    RunStore store;
    const Status opened = store.open(garbage);
    QVERIFY(!opened);
    QVERIFY2(opened.error().toString().contains(garbage), qPrintable(opened.error().toString()));
}

void TestRunStore::ingestHookReportsAFigure()
{
    auto figure = measureIngest(file("ingest.db"), 100000);
    QVERIFY2(figure, qPrintable(figure ? QString() : figure.error().toString()));
    qInfo("ingest: %lld rows in %.3f s = %.0f rows/s, %llu dropped", static_cast<long long>(figure.value().rows),
          figure.value().seconds, figure.value().rowsPerSecond,
          static_cast<unsigned long long>(figure.value().dropped));
    QCOMPARE(figure.value().rows, qint64{100000});
    QCOMPARE(figure.value().dropped, quint64{0});
    QVERIFY(figure.value().rowsPerSecond > 0.0);
}

QTEST_GUILESS_MAIN(TestRunStore)
#include "tst_runstore.moc"

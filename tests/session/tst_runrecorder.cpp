// session::RunRecorder writes what the engine reports at a tick into the run store: the timing row
// carries the tick's share messages and lost shares (docs/run-store.md, timing), judged by the
// rows read back from the file.

#include "log/RunReader.h"
#include "log/RunStore.h"
#include "session/RunRecorder.h"

#include <QTemporaryDir>
#include <QTest>

#include <array>

using namespace swarm;

class TestRunRecorder : public QObject
{
    Q_OBJECT

private slots:
    void timingRowCarriesTheSharesOfTheTick();
};

void TestRunRecorder::timingRowCarriesTheSharesOfTheTick()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("recorder.db"));
    qint64 run = 0;
    {
        log::RunStore store;
        QVERIFY(store.open(path));
        auto started = store.startRun(log::RunInfo{{}, QStringLiteral("shares"), {}, QStringLiteral("decentralized_mpc"), {}, {}},
                                      {log::DroneInfo{0, QStringLiteral("cf0"), {}, -1}});
        QVERIFY(started);
        run = started.value();
        session::RunRecorder recorder(store);
        std::array<engine::DroneSample, 1> drones{};
        // Three ticks: sharing with losses, sharing without, and not flying (no controller).
        const std::array<std::array<int, 2>, 3> shares{{{12, 3}, {12, 0}, {0, 0}}};
        for (std::size_t k = 0; k < shares.size(); ++k) {
            engine::TickTiming timing;
            timing.tick = static_cast<std::int64_t>(k);
            timing.t = 0.01 * static_cast<double>(k);
            timing.solverStatus = "ok";
            timing.shareMessages = shares[k][0];
            timing.sharesLost = shares[k][1];
            recorder.tickCompleted(timing, drones);
        }
        QVERIFY(store.finishRun());
    }
    auto reader = log::RunReader::open(path);
    QVERIFY(reader);
    auto timing = reader.value().timing(run);
    QVERIFY(timing);
    QCOMPARE(timing.value().size(), std::size_t{3});
    QCOMPARE(timing.value()[0].shareMessages, 12);
    QCOMPARE(timing.value()[0].sharesLost, 3);
    QCOMPARE(timing.value()[1].shareMessages, 12);
    QCOMPARE(timing.value()[1].sharesLost, 0);
    QCOMPARE(timing.value()[2].shareMessages, 0);
    QCOMPARE(timing.value()[2].sharesLost, 0);
}

QTEST_GUILESS_MAIN(TestRunRecorder)
#include "tst_runrecorder.moc"

// The default mission end to end on virtual time: every drone lands, the run is in the store,
// and its formation metrics meet the MPC issue's closed-loop numbers.

#include "log/FormationMetrics.h"
#include "log/RunReader.h"
#include "mission/Mission.h"
#include "session/SimulatedSession.h"

#include <QTemporaryDir>
#include <QTest>

using namespace swarm;

class TestMissionFlight : public QObject
{
    Q_OBJECT

private slots:
    void defaultMissionLandsAndMeetsTheClosedLoopNumbers();

private:
    QTemporaryDir m_dir;
};

void TestMissionFlight::defaultMissionLandsAndMeetsTheClosedLoopNumbers()
{
    const QString db = m_dir.filePath(QStringLiteral("runs.db"));
    session::SessionOptions options;
    options.databasePath = db;
    auto session = session::SimulatedSession::create(mission::Mission::builtInDefault(), options);
    QVERIFY2(session, qPrintable(session ? QString() : session.error().toString()));
    const session::SessionResult result = session.value()->run();
    QVERIFY2(result.completed, qPrintable(result.failure));
    QVERIFY(result.allLanded);
    for (engine::FlightState s : result.finalStates)
        QCOMPARE(s, engine::FlightState::Landed);
    QCOMPARE(result.storeStats.dropped, quint64{0});
    qInfo("simulated %.1f s in %.2f s wall", result.simulatedSeconds, result.wallSeconds);

    auto reader = log::RunReader::open(db);
    QVERIFY(reader);
    auto metrics = log::computeRunMetrics(reader.value(), result.runId);
    QVERIFY2(metrics, qPrintable(metrics ? QString() : metrics.error().toString()));
    const log::RunMetrics &m = metrics.value();
    QCOMPARE(m.droneCount, 4);
    QVERIFY(m.allLanded);
    QCOMPARE(m.safetyEvents, 0);
    QVERIFY(!m.episodes.empty());
    const log::FormationEpisode &e = m.episodes.front();
    QVERIFY(e.timeToFormation);
    qInfo("T_f %.2f s, mean deviation %.1f mm, max %.1f mm, in formation %.1f %%, min distance %.3f m",
        *e.timeToFormation, e.meanDeviation * 1e3, e.maxDeviation * 1e3, e.timeInFormationPercent, *m.minInterDroneDistance);
    QVERIFY(*e.timeToFormation <= 6.0);       // issue 3: time to formation <= 6 s
    QVERIFY(e.meanDeviation < 0.02);          // mean deviation after formation < 2 cm
    QVERIFY(*m.minInterDroneDistance >= 0.9 * 0.3); // >= 0.9 R_r
}

QTEST_GUILESS_MAIN(TestMissionFlight)
#include "tst_missionflight.moc"

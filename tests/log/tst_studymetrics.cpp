// The metrics of a study's cells (core/log/StudyRunMetrics, StudySummary; docs/study.md "Metrics
// of a cell"): runs of known geometry and commands written row by row into a store, the figures
// expected from that geometry worked out by hand.

#include "RunStoreTestSupport.h"

#include "log/RunStore.h"
#include "log/StudyStore.h"
#include "log/StudySummary.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace swarm;
using namespace swarm::log;
using namespace swarm::log::test;

namespace {

constexpr double kPeriod = 0.01;
constexpr int kHoverTicks = 10;     ///< hovering first: no controller, not in the effort
constexpr int kFormationTicks = 100;
constexpr double kRadius = 0.5;     ///< R_r of the mission: collisions below 0.45 m

struct Flight
{
    QString missionJson = QStringLiteral(R"({"controller":{"problem":{"collisionRadius":0.5}}})");
    /// Distance of drone 1 from drone 0 at formation tick k.
    std::function<double(int)> separation = [](int) { return 1.0; };
    int sharesPerTick = 4;
};

/// Two drones: hovering kHoverTicks (tilted 10 degrees, which must not count), then in formation
/// kFormationTicks, 1 cm from their references, rolled 1 degree, thrust alternating 30000/30100.
qint64 writeFlight(RunStore &store, const Flight &flight)
{
    RunInfo info = makeRunInfo(QStringLiteral("pair"));
    info.missionJson = flight.missionJson;
    auto run = store.startRun(info, makeDrones(2));
    if (!run)
        return 0;
    for (int k = 0; k < kHoverTicks + kFormationTicks; ++k) {
        const bool formation = k >= kHoverTicks;
        const double t = kPeriod * k;
        for (int d = 0; d < 2; ++d) {
            SampleRecord s;
            s.drone = d;
            s.t = t;
            const double x = d == 0 ? 0.0 : (formation ? flight.separation(k - kHoverTicks) : 1.0);
            s.position = {x, 0.0, 1.0};
            s.referencePosition = {x + 0.01, 0.0, 1.0};
            s.rollDeg = formation ? 1.0 : 10.0;
            s.pitchDeg = 0.0;
            s.thrust = static_cast<std::uint16_t>(k % 2 == 0 ? 30000 : 30100);
            s.flightState = formation ? FlightState::InFormation : FlightState::Hovering;
            store.record(s);
        }
        TimingRecord timing{k, t, kPeriod, formation ? 0.002 : 0.0, 0.004, 0.0,
                            formation ? QStringLiteral("ok") : QStringLiteral("idle")};
        timing.shareMessages = formation ? flight.sharesPerTick : 0;
        timing.sharesLost = formation && k % 4 == 0 ? 1 : 0;
        store.record(timing);
    }
    if (!store.finishRun())
        return 0;
    return run.value();
}

/// Drone 1 comes within 0.4 m twice: formation ticks 30-39 and 60-64.
double twoApproaches(int k) { return (k >= 30 && k < 40) || (k >= 60 && k < 65) ? 0.4 : 1.0; }

} // namespace

class TestStudyMetrics : public QObject
{
    Q_OBJECT

private slots:
    void runMetricsFollowTheGeometryAndCommands();
    void cellsAggregateTheirSeeds();
    void badCollisionRadiusIsNamed();

private:
    QTemporaryDir m_dir;
};

void TestStudyMetrics::runMetricsFollowTheGeometryAndCommands()
{
    const QString path = m_dir.filePath(QStringLiteral("run.db"));
    RunStore store;
    QVERIFY(store.open(path));
    Flight flight;
    flight.separation = twoApproaches;
    const qint64 run = writeFlight(store, flight);
    QVERIFY(run > 0);
    store.close();

    auto reader = RunReader::open(path);
    QVERIFY(reader);
    StudyMetricsOptions options;
    options.keepSeries = true;
    const StudyCell cell{QStringLiteral("pair"), QStringLiteral("decentralized_mpc"), 2, 1, false};
    auto computed = computeStudyRunMetrics(reader.value(), StudyRun{run, cell}, options);
    QVERIFY2(computed, qPrintable(computed ? QString() : computed.error().toString()));
    const StudyRunMetrics &m = computed.value();

    QCOMPARE(m.cell, cell);
    QCOMPARE(m.collisionRadius, kRadius);
    QCOMPARE(m.episodes, 1);
    QVERIFY(m.timeToFormation);
    QCOMPARE(*m.timeToFormation, 0.0); // within 5 cm from the first formation tick
    QVERIFY(std::abs(m.meanDeviation - 0.01) < 1e-12);
    QVERIFY(std::abs(m.maxDeviation - 0.01) < 1e-12);
    QCOMPARE(m.timeInFormationPercent, 100.0);
    QVERIFY(m.minInterDroneDistance);
    QVERIFY(std::abs(*m.minInterDroneDistance - 0.4) < 1e-12);
    QCOMPARE(m.collisions, 2);

    // Each formation (drone, tick): (1 deg)^2 of roll; each but a drone's first: (100/65535)^2.
    const double roll = std::numbers::pi / 180.0, thrust = 100.0 / 65535.0;
    const double effort = 2 * kFormationTicks * roll * roll + 2 * (kFormationTicks - 1) * thrust * thrust;
    QVERIFY2(std::abs(m.controlEffort - effort) < 1e-12, qPrintable(QString::number(m.controlEffort, 'g', 17)));
    QCOMPARE(m.formationDroneTicks, qint64{2 * kFormationTicks});

    // 2 ms a tick for the two drones in formation; the hover ticks ran no controller.
    QCOMPARE(m.computePerTick.count, qint64{kFormationTicks});
    QCOMPARE(m.computePerTick.median, 0.002);
    QCOMPARE(m.computePerDrone.count, qint64{kFormationTicks});
    QCOMPARE(m.computePerDrone.median, 0.001);
    QCOMPARE(m.computePerDrone.p99, 0.001);
    QCOMPARE(m.shareMessagesPerTick, 4.0);
    QCOMPARE(m.shareMessages, qint64{4 * kFormationTicks});
    QCOMPARE(m.sharesLost, qint64{kFormationTicks / 4}); // ticks 12, 16, ..., 108
    QCOMPARE(m.shareLossPercent(), 100.0 * 25 / 400);

    QCOMPARE(m.seriesT.size(), std::size_t{kFormationTicks});
    QCOMPARE(m.seriesT.front(), kPeriod * kHoverTicks);
    QVERIFY(std::abs(m.seriesDeviation[50] - 0.01) < 1e-12);
    QCOMPARE(m.tickMinDistance.size(), std::size_t{kHoverTicks + kFormationTicks});
    QCOMPARE(m.tickMinDistance[kHoverTicks + 35], 0.4);
    QCOMPARE(m.tickMinDistance[kHoverTicks + 50], 1.0);
}

void TestStudyMetrics::cellsAggregateTheirSeeds()
{
    const QString path = m_dir.filePath(QStringLiteral("study.db"));
    RunStore store;
    QVERIFY(store.open(path));
    Flight approaching;
    approaching.separation = twoApproaches;
    const qint64 seed1 = writeFlight(store, approaching);
    const qint64 seed2 = writeFlight(store, Flight{});
    Flight quiet;
    quiet.sharesPerTick = 0;
    const qint64 other = writeFlight(store, quiet);
    const qint64 empty = store.startRun(makeRunInfo(QStringLiteral("pair")), makeDrones(2)).value();
    QVERIFY(store.finishRun(RunStatus::Aborted));
    store.close();

    auto studies = StudyStore::open(path);
    QVERIFY(studies);
    const qint64 study = studies.value().createStudy(QStringLiteral("aggregate"), QString()).value();
    const QString dmpc = QStringLiteral("decentralized_mpc"), pf = QStringLiteral("potential_field");
    QVERIFY(studies.value().addRun(study, seed1, {QStringLiteral("pair"), dmpc, 2, 1, false}));
    QVERIFY(studies.value().addRun(study, other, {QStringLiteral("pair"), pf, 2, 1, false}));
    QVERIFY(studies.value().addRun(study, seed2, {QStringLiteral("pair"), dmpc, 2, 2, false}));
    QVERIFY(studies.value().addRun(study, empty, {QStringLiteral("pair"), pf, 2, 2, false}));

    auto computed = computeStudyMetrics(path, study);
    QVERIFY2(computed, qPrintable(computed ? QString() : computed.error().toString()));
    const StudyMetrics &s = computed.value();
    QCOMPARE(s.study.name, QStringLiteral("aggregate"));
    QCOMPARE(s.runs.size(), std::size_t{3});
    QCOMPARE(s.skipped.size(), std::size_t{1}); // the run without samples
    QVERIFY2(s.skipped.front().what.contains(QStringLiteral("run %1").arg(empty)), qPrintable(s.skipped.front().toString()));
    QCOMPARE(s.cells.size(), std::size_t{2});
    const StudyCellSummary &d = s.cells[0];
    QCOMPARE(d.controller, dmpc);
    QCOMPARE(d.runIds, (std::vector<qint64>{seed1, seed2}));
    QCOMPARE(d.formed, 2);
    // Collisions 2 and 0: mean 1, sample standard deviation sqrt(2).
    QCOMPARE(d.collisions.count, 2);
    QCOMPARE(d.collisions.mean, 1.0);
    QVERIFY(std::abs(d.collisions.std - std::sqrt(2.0)) < 1e-12);
    // Closest approach 0.4 and 1.0 m.
    QVERIFY(std::abs(d.minInterDroneDistance.mean - 0.7) < 1e-12);
    QVERIFY(std::abs(d.minInterDroneDistance.std - std::sqrt(0.18)) < 1e-12);
    QCOMPARE(d.computePerDroneMedian.mean, 0.001);
    QCOMPARE(d.computePerDroneMedian.std, 0.0);
    QCOMPARE(d.shareMessagesPerTick.mean, 4.0);
    const StudyCellSummary &p = s.cells[1];
    QCOMPARE(p.controller, pf);
    QCOMPARE(p.runIds, (std::vector<qint64>{other}));
    QCOMPARE(p.collisions.std, 0.0); // one seed
    QCOMPARE(p.shareMessagesPerTick.mean, 0.0);
    QCOMPARE(p.shareLossPercent.count, 0); // nothing shared: no loss figure, not 0 %

    auto unknown = computeStudyMetrics(path, study + 10);
    QVERIFY(!unknown);
    QVERIFY2(unknown.error().what.contains(QStringLiteral("no study %1").arg(study + 10)), qPrintable(unknown.error().toString()));
}

void TestStudyMetrics::badCollisionRadiusIsNamed()
{
    const QString path = m_dir.filePath(QStringLiteral("radius.db"));
    RunStore store;
    QVERIFY(store.open(path));
    Flight flight;
    flight.missionJson = QStringLiteral(R"({"controller":{"problem":{"collisionRadius":-1}}})");
    const qint64 run = writeFlight(store, flight);
    Flight defaulted;
    defaulted.missionJson = QStringLiteral(R"({"name":"pair"})");
    const qint64 plain = writeFlight(store, defaulted);
    store.close();
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    const StudyCell cell{QStringLiteral("pair"), QStringLiteral("consensus"), 2, 1, false};
    auto bad = computeStudyRunMetrics(reader.value(), StudyRun{run, cell});
    QVERIFY(!bad);
    QVERIFY2(bad.error().what.contains(QStringLiteral("run %1: mission_json: controller.problem.collisionRadius").arg(run)),
             qPrintable(bad.error().toString()));
    // Without the key: the mission format's default, 0.3 m (docs/missions.md).
    auto fallback = computeStudyRunMetrics(reader.value(), StudyRun{plain, cell});
    QVERIFY(fallback);
    QCOMPARE(fallback.value().collisionRadius, 0.3);
}

QTEST_GUILESS_MAIN(TestStudyMetrics)
#include "tst_studymetrics.moc"

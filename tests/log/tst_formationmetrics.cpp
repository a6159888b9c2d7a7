// Formation metrics (docs/metrics.md): synthetic runs with known geometry, written through the
// real RunStore, so every metric has an exact expected value.

#include "RunStoreTestSupport.h"

#include "log/FormationMetrics.h"
#include "log/RunReader.h"
#include "log/RunStore.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <functional>
#include <limits>
#include <set>

using namespace swarm;
using namespace swarm::log;
using namespace swarm::log::test;

namespace {

constexpr double kPeriod = 0.01; // s, the nominal control period of every synthetic run

// The standard flight, in ticks k (t = 0.01 k): taking off until k = 100, formation from k = 100
// (t = 1.00) to k = 1099 (t = 10.99), landing until k = 1150, then landed until k = 1159.
constexpr int kFormationStart = 100;
constexpr int kFormationEnd = 1100; // first tick after the formation
constexpr int kTicks = 1160;

FlightState standardState(int /*drone*/, int k)
{
    if (k < kFormationStart)
        return FlightState::TakingOff;
    if (k < kFormationEnd)
        return FlightState::InFormation;
    return k < 1150 ? FlightState::Landing : FlightState::Landed;
}

/// Deviation j = k - 100 ticks into the formation: linear from 0.3 m down to 0.01 m over 2 s
/// (0.3 - 0.145 t), then 0.01 m. It crosses 0.05 m between j = 172 (0.0506) and j = 173 (0.04915).
double decayDeviation(int j) { return j < 200 ? 0.3 - 0.00145 * j : 0.01; }

double standardDeviation(int /*drone*/, int k) { return k < kFormationStart ? 0.5 : decayDeviation(k - kFormationStart); }

/// Square of side 1 m at 1 m height: the formation slots.
std::array<double, 3> slotOf(int drone)
{
    return {drone % 2 ? 0.5 : -0.5, drone / 2 ? 0.5 : -0.5, 1.0};
}

/// A synthetic flight: per drone and tick a state and a deviation along x from the slot, or an
/// absolute position with the reference on it.
struct Flight
{
    int drones = 4;
    int ticks = kTicks;
    std::function<FlightState(int, int)> state = standardState;
    std::function<double(int, int)> deviation = standardDeviation;
    std::function<std::array<double, 3>(int, int)> position; ///< overrides deviation when set
    std::set<int> missingTicks;                              ///< ticks with no sample at all
    std::vector<EventRecord> events;
    std::vector<TimingRecord> timing;
};

Result<qint64> writeFlight(const QString &path, const Flight &flight)
{
    RunStore store;
    if (auto opened = store.open(path); !opened)
        return opened.error();
    auto run = store.startRun(makeRunInfo(QStringLiteral("synthetic")), makeDrones(flight.drones));
    if (!run)
        return run.error();
    bool accepted = true;
    for (int k = 0; k < flight.ticks; ++k) {
        if (flight.missingTicks.count(k))
            continue;
        for (int d = 0; d < flight.drones; ++d) {
            SampleRecord s;
            s.drone = d;
            s.t = kPeriod * k;
            s.flightState = flight.state(d, k);
            if (flight.position) {
                s.position = flight.position(d, k);
                s.referencePosition = s.position;
            } else {
                s.referencePosition = slotOf(d);
                s.position = s.referencePosition;
                s.position[0] += flight.deviation(d, k);
            }
            accepted = store.record(s) && accepted;
        }
    }
    for (const TimingRecord &r : flight.timing)
        accepted = store.record(r) && accepted;
    for (const EventRecord &e : flight.events)
        accepted = store.record(e) && accepted;
    if (auto finished = store.finishRun(); !finished)
        return finished.error();
    if (!accepted || store.stats().written != store.stats().accepted)
        return makeError(path, QStringLiteral("the store dropped or lost records"));
    store.close();
    return run.value();
}

struct Excursion
{
    int drone;
    int fromJ, toJ; ///< ticks into the formation, inclusive
    double deviation;
};

} // namespace

Q_DECLARE_METATYPE(Excursion) // std::vector<T> of a metatype is one by itself in Qt 6
Q_DECLARE_METATYPE(swarm::log::EventRecord)

class TestFormationMetrics : public QObject
{
    Q_OBJECT

private slots:
    void timeToFormationAndDeviation_data();
    void timeToFormationAndDeviation();
    void timeInFormation_data();
    void timeInFormation();
    void perDroneTimeToFormation();
    void closestApproach_data();
    void closestApproach();
    void episodes_data();
    void episodes();
    void controllerTimingPercentiles_data();
    void controllerTimingPercentiles();
    void controllerTimingPeriodJitterLatencyStatus();
    void nullCellsAreSkipped();
    void runSummaryFields();
    void jsonKeysAndNulls();
    void errors_data();
    void errors();
    void sixtySecondsOfFourDrones();

private:
    QString file(const char *name) const { return m_dir.filePath(QString::fromLatin1(name)); }
    /// Writes `flight` to a fresh file and computes its metrics.
    RunMetrics metricsOf(const char *name, const Flight &flight, const MetricsSettings &settings = {});

    QTemporaryDir m_dir;
    int m_files = 0;
};

RunMetrics TestFormationMetrics::metricsOf(const char *name, const Flight &flight, const MetricsSettings &settings)
{
    // A fresh file per call (data rows reuse names), so the run id is always 1.
    const QString path = m_dir.filePath(QStringLiteral("%1-%2").arg(++m_files).arg(QLatin1String(name)));
    auto run = writeFlight(path, flight);
    if (!run) {
        qWarning("%s", qPrintable(run.error().toString()));
        return {};
    }
    auto reader = RunReader::open(path);
    if (!reader) {
        qWarning("%s", qPrintable(reader.error().toString()));
        return {};
    }
    auto metrics = computeRunMetrics(reader.value(), run.value(), settings);
    if (!metrics) {
        qWarning("%s", qPrintable(metrics.error().toString()));
        return {};
    }
    return metrics.value();
}

void TestFormationMetrics::timeToFormationAndDeviation_data()
{
    QTest::addColumn<double>("threshold");
    QTest::addColumn<double>("window");
    QTest::addColumn<double>("expectedTf"); // negative: never in formation
    QTest::addColumn<double>("expectedMean");
    QTest::addColumn<double>("expectedMax");
    QTest::addColumn<double>("expectedPercent");

    // The decay j = 0..199 sums to sum(0.3 - 0.00145 j); from j = 200 to 999 every tick is 0.01 m.
    // 5 cm: first below at j = 173 (0.04915 m), T_f = 1.73 s; the window runs past the end
    // (j = 999): 27 decay ticks (sum of j = 5022) and 800 ticks at 0.01 m, 827 ticks in all.
    QTest::newRow("5 cm, 10 s window") << 0.05 << 10.0 << 1.73 << (27 * 0.3 - 0.00145 * 5022 + 800 * 0.01) / 827
                                       << 0.3 - 0.00145 * 173 << 100.0;
    // 1 s window: j = 173..273 inclusive, 27 decay ticks and 74 at 0.01 m.
    QTest::newRow("5 cm, 1 s window") << 0.05 << 1.0 << 1.73 << (27 * 0.3 - 0.00145 * 5022 + 74 * 0.01) / 101
                                      << 0.3 - 0.00145 * 173 << 100.0;
    // 10 cm: first below at j = 138 (0.0999 m); 62 decay ticks (sum of j = 10447), 800 at 0.01 m.
    QTest::newRow("10 cm, 10 s window") << 0.1 << 10.0 << 1.38 << (62 * 0.3 - 0.00145 * 10447 + 800 * 0.01) / 862
                                        << 0.3 - 0.00145 * 138 << 100.0;
    // 5 mm is never reached (the floor is 1 cm): mean and max over the whole episode, 0 %.
    QTest::newRow("5 mm, never") << 0.005 << 10.0 << -1.0 << (200 * 0.3 - 0.00145 * 19900 + 800 * 0.01) / 1000
                                 << 0.3 << 0.0;
}

void TestFormationMetrics::timeToFormationAndDeviation()
{
    QFETCH(double, threshold);
    QFETCH(double, window);
    QFETCH(double, expectedTf);
    QFETCH(double, expectedMean);
    QFETCH(double, expectedMax);
    QFETCH(double, expectedPercent);

    MetricsSettings settings;
    settings.formationThreshold = threshold;
    settings.deviationWindow = window;
    const RunMetrics m = metricsOf("decay.db", Flight{}, settings);
    QCOMPARE(m.episodes.size(), std::size_t{1});
    const FormationEpisode &e = m.episodes.front();
    QCOMPARE(e.start, 1.0);
    QCOMPARE(e.end, 10.99);
    QCOMPARE(e.ticks, qint64{1000});
    if (expectedTf < 0) {
        QVERIFY(!e.timeToFormation);
    } else {
        QVERIFY(e.timeToFormation);
        QCOMPARE(*e.timeToFormation, expectedTf);
    }
    QCOMPARE(e.meanDeviation, expectedMean);
    QCOMPARE(e.maxDeviation, expectedMax);
    QCOMPARE(e.timeInFormationPercent, expectedPercent);

    // Every drone flew the same profile, so each has the episode's figures.
    QCOMPARE(e.drones.size(), std::size_t{4});
    for (int d = 0; d < 4; ++d) {
        const DroneFormationMetrics &dm = e.drones[static_cast<std::size_t>(d)];
        QCOMPARE(dm.drone, d);
        QCOMPARE(dm.name, QStringLiteral("cf%1").arg(d));
        QCOMPARE(dm.timeToFormation.has_value(), expectedTf >= 0);
        if (dm.timeToFormation)
            QCOMPARE(*dm.timeToFormation, expectedTf);
        QCOMPARE(dm.meanDeviation, expectedMean);
        QCOMPARE(dm.maxDeviation, expectedMax);
        QCOMPARE(dm.timeInFormationPercent, expectedPercent);
    }
}

void TestFormationMetrics::timeInFormation_data()
{
    QTest::addColumn<std::vector<Excursion>>("excursions");
    QTest::addColumn<double>("expectedEpisode");
    QTest::addColumn<std::vector<double>>("expectedDrones");
    QTest::addColumn<double>("expectedMax");

    // T_f is j = 173, so 827 ticks (j = 173..999) count; an excursion of 1 s is 100 of them.
    const double inside = 0.3 - 0.00145 * 173;
    QTest::newRow("no excursion") << std::vector<Excursion>{} << 100.0 << std::vector<double>{100, 100, 100, 100} << inside;
    QTest::newRow("cf2 out for 1 s") << std::vector<Excursion>{{2, 400, 499, 0.08}} << 100.0 * 727 / 827
                                     << std::vector<double>{100, 100, 100.0 * 727 / 827, 100} << 0.08;
    QTest::newRow("cf1 and cf2 out in the same second")
        << std::vector<Excursion>{{1, 400, 499, 0.08}, {2, 400, 499, 0.07}} << 100.0 * 727 / 827
        << std::vector<double>{100, 100.0 * 727 / 827, 100.0 * 727 / 827, 100} << 0.08;
    QTest::newRow("cf1 1 s and cf3 0.5 s apart")
        << std::vector<Excursion>{{1, 400, 499, 0.2}, {3, 600, 649, 0.06}} << 100.0 * 677 / 827
        << std::vector<double>{100, 100.0 * 727 / 827, 100, 100.0 * 777 / 827} << 0.2;
    QTest::newRow("cf0 just above 5 cm for 1 s") << std::vector<Excursion>{{0, 300, 399, 0.0501}} << 100.0 * 727 / 827
                                                 << std::vector<double>{100.0 * 727 / 827, 100, 100, 100} << 0.0501;
}

void TestFormationMetrics::timeInFormation()
{
    QFETCH(std::vector<Excursion>, excursions);
    QFETCH(double, expectedEpisode);
    QFETCH(std::vector<double>, expectedDrones);
    QFETCH(double, expectedMax);

    Flight flight;
    flight.deviation = [excursions](int drone, int k) {
        const int j = k - kFormationStart;
        for (const Excursion &x : excursions) {
            if (x.drone == drone && j >= x.fromJ && j <= x.toJ)
                return x.deviation;
        }
        return standardDeviation(drone, k);
    };
    const RunMetrics m = metricsOf("excursion.db", flight);
    QCOMPARE(m.episodes.size(), std::size_t{1});
    const FormationEpisode &e = m.episodes.front();
    QVERIFY(e.timeToFormation);
    QCOMPARE(*e.timeToFormation, 1.73);
    QCOMPARE(e.timeInFormationPercent, expectedEpisode);
    QCOMPARE(e.maxDeviation, expectedMax);
    QCOMPARE(e.drones.size(), expectedDrones.size());
    for (std::size_t d = 0; d < expectedDrones.size(); ++d)
        QCOMPARE(e.drones[d].timeInFormationPercent, expectedDrones[d]);
}

void TestFormationMetrics::perDroneTimeToFormation()
{
    // cf2 lags 0.5 s behind the others: its own T_f is 2.23 s, and the formation's too (every
    // drone must be within), so the others' percentages start from 2.23 s.
    Flight flight;
    flight.deviation = [](int drone, int k) {
        const int lag = drone == 2 ? 50 : 0;
        return k < kFormationStart + lag ? 0.3 : decayDeviation(k - kFormationStart - lag);
    };
    const RunMetrics m = metricsOf("lag.db", flight);
    QCOMPARE(m.episodes.size(), std::size_t{1});
    const FormationEpisode &e = m.episodes.front();
    QVERIFY(e.timeToFormation);
    QCOMPARE(*e.timeToFormation, 2.23);
    QCOMPARE(e.timeInFormationPercent, 100.0);
    QCOMPARE(e.drones.size(), std::size_t{4});
    for (const DroneFormationMetrics &d : e.drones) {
        QVERIFY(d.timeToFormation);
        QCOMPARE(*d.timeToFormation, d.drone == 2 ? 2.23 : 1.73);
        QCOMPARE(d.timeInFormationPercent, 100.0);
        // Max from the formation's T_f (j = 223): cf2 is at j = 173 of its own decay.
        QCOMPARE(d.maxDeviation, d.drone == 2 ? 0.3 - 0.00145 * 173 : 0.01);
    }
    QCOMPARE(e.maxDeviation, 0.3 - 0.00145 * 173);
}

void TestFormationMetrics::closestApproach_data()
{
    QTest::addColumn<int>("otherState");  // flight state of cf2 and cf3, parked 0.3 m apart
    QTest::addColumn<int>("lostFrom");    // cf1 is 'lost' (not airborne) over these ticks, -1: never
    QTest::addColumn<int>("lostTo");
    QTest::addColumn<double>("expected"); // negative: no airborne pair
    QTest::addColumn<int>("pairA");
    QTest::addColumn<int>("pairB");
    QTest::addColumn<double>("time");

    // cf0 flies x = -1 + 0.01 k at y = 0, cf1 x = 1 - 0.01 k at y = 0.4: they pass at k = 100.
    const int landed = static_cast<int>(FlightState::Landed), hovering = static_cast<int>(FlightState::Hovering);
    const int landing = static_cast<int>(FlightState::Landing), idle = static_cast<int>(FlightState::Idle);
    QTest::newRow("passing at 0.4 m, parked pair ignored") << landed << -1 << -1 << 0.4 << 0 << 1 << 1.0;
    QTest::newRow("parked pair hovering") << hovering << -1 << -1 << 0.3 << 2 << 3 << 0.0;
    QTest::newRow("parked pair landing counts") << landing << -1 << -1 << 0.3 << 2 << 3 << 0.0;
    // cf1 not airborne for k = 90..105: the closest airborne tick is k = 106, dx = 0.12 m.
    QTest::newRow("cf1 lost while passing") << idle << 90 << 105 << std::hypot(0.12, 0.4) << 0 << 1 << 1.06;
    QTest::newRow("cf1 lost all along") << idle << 0 << 1000 << -1.0 << -1 << -1 << 0.0;
}

void TestFormationMetrics::closestApproach()
{
    QFETCH(int, otherState);
    QFETCH(int, lostFrom);
    QFETCH(int, lostTo);
    QFETCH(double, expected);
    QFETCH(int, pairA);
    QFETCH(int, pairB);
    QFETCH(double, time);

    Flight flight;
    flight.ticks = 201;
    flight.state = [=](int drone, int k) {
        if (drone >= 2)
            return static_cast<FlightState>(otherState);
        if (drone == 1 && k >= lostFrom && k <= lostTo)
            return FlightState::Lost;
        return FlightState::InFormation;
    };
    flight.position = [](int drone, int k) -> std::array<double, 3> {
        switch (drone) {
        case 0: return {-1.0 + 0.01 * k, 0.0, 1.0};
        case 1: return {1.0 - 0.01 * k, 0.4, 1.0};
        case 2: return {5.0, 0.0, 0.5};
        default: return {5.0, 0.3, 0.5};
        }
    };
    const RunMetrics m = metricsOf("closest.db", flight);
    if (expected < 0) {
        QVERIFY(!m.minInterDroneDistance);
        QCOMPARE(m.closestPairA, -1);
        QCOMPARE(m.closestPairB, -1);
        return;
    }
    QVERIFY(m.minInterDroneDistance);
    QCOMPARE(*m.minInterDroneDistance, expected);
    QCOMPARE(m.closestPairA, pairA);
    QCOMPARE(m.closestPairB, pairB);
    QCOMPARE(m.closestPairTime, time);
}

void TestFormationMetrics::episodes_data()
{
    QTest::addColumn<std::vector<EventRecord>>("events");
    QTest::addColumn<std::vector<int>>("missingTicks");
    QTest::addColumn<int>("hoveringDrone"); // this drone hovers for k = 600..649; -1: none
    QTest::addColumn<int>("lostDrone");     // this drone is lost for k = 600..649; -1: none
    QTest::addColumn<std::vector<double>>("starts");
    QTest::addColumn<std::vector<double>>("ends");
    QTest::addColumn<std::vector<double>>("timesToFormation");

    // From t = 6.00 every drone deviates 0.2 m for 0.5 s (the new formation), then 0.01 m.
    using Events = std::vector<EventRecord>;
    using Times = std::vector<double>;
    const auto event = [](double t, const char *kind, const char *message) {
        return EventRecord{t, std::nullopt, QLatin1String(kind), QLatin1String(message)};
    };
    const Times one{1.0}, oneEnd{10.99}, oneTf{1.73};
    const Times twoStarts{1.0, 6.0}, twoEnds{5.99, 10.99}, twoTf{1.73, 0.5};
    QTest::newRow("no event: one episode") << Events{} << std::vector<int>{} << -1 << -1 << one << oneEnd << oneTf;
    QTest::newRow("command.change_formation splits")
        << Events{event(6.0, "command.change_formation", "wedge shape, spacing 0.5 m")} << std::vector<int>{} << -1 << -1
        << twoStarts << twoEnds << twoTf;
    QTest::newRow("mission.phase change_formation splits")
        << Events{event(6.0, "mission.phase", "change_formation (phase 3, 5 s)")} << std::vector<int>{} << -1 << -1
        << twoStarts << twoEnds << twoTf;
    // The session writes the phase event after tick k, the engine applies the change (and says so)
    // at tick k + 1: one change, split at the later.
    QTest::newRow("phase event and command a tick apart: one split")
        << Events{event(5.99, "mission.phase", "change_formation (phase 3, 5 s)"),
                  event(6.0, "command.change_formation", "wedge shape, spacing 0.5 m")}
        << std::vector<int>{} << -1 << -1 << twoStarts << twoEnds << twoTf;
    QTest::newRow("two changes 2 s apart")
        << Events{event(6.0, "command.change_formation", "wedge"), event(8.0, "command.change_formation", "line")}
        << std::vector<int>{} << -1 << -1 << Times{1.0, 6.0, 8.0} << Times{5.99, 7.99, 10.99} << Times{1.73, 0.5, 0.0};
    QTest::newRow("mission.phase hold does not split")
        << Events{event(6.0, "mission.phase", "hold (phase 4, 5 s)")} << std::vector<int>{} << -1 << -1 << one << oneEnd << oneTf;
    QTest::newRow("change before the formation does not split")
        << Events{event(0.5, "command.change_formation", "wedge")} << std::vector<int>{} << -1 << -1 << one << oneEnd << oneTf;
    QTest::newRow("change between two ticks splits at the next")
        << Events{event(6.005, "command.change_formation", "wedge")} << std::vector<int>{} << -1 << -1 << Times{1.0, 6.01}
        << Times{6.0, 10.99} << Times{1.73, 0.49};
    std::vector<int> stall, outage;
    for (int k = 600; k < 610; ++k)
        stall.push_back(k); // 0.11 s without ticks: a loop that stalled under load
    for (int k = 600; k <= 700; ++k)
        outage.push_back(k); // 1.02 s: the recording was interrupted
    QTest::newRow("one missing tick is no gap") << Events{} << std::vector<int>{600} << -1 << -1 << one << oneEnd << oneTf;
    QTest::newRow("a 0.11 s stall is no gap") << Events{} << stall << -1 << -1 << one << oneEnd << oneTf;
    QTest::newRow("more than 1 s without ticks splits")
        << Events{} << outage << -1 << -1 << Times{1.0, 7.01} << twoEnds << Times{1.73, 0.0};
    QTest::newRow("a hovering drone ends the episode")
        << Events{} << std::vector<int>{} << 3 << -1 << Times{1.0, 6.5} << twoEnds << Times{1.73, 0.0};
    QTest::newRow("a lost drone is not airborne: no split")
        << Events{} << std::vector<int>{} << -1 << 3 << one << oneEnd << oneTf;
}

void TestFormationMetrics::episodes()
{
    QFETCH(std::vector<EventRecord>, events);
    QFETCH(std::vector<int>, missingTicks);
    QFETCH(int, hoveringDrone);
    QFETCH(int, lostDrone);
    QFETCH(std::vector<double>, starts);
    QFETCH(std::vector<double>, ends);
    QFETCH(std::vector<double>, timesToFormation);

    Flight flight;
    flight.missingTicks = std::set<int>(missingTicks.begin(), missingTicks.end());
    flight.state = [=](int drone, int k) {
        const bool changing = k >= 600 && k < 650;
        if (changing && drone == hoveringDrone)
            return FlightState::Hovering;
        if (changing && drone == lostDrone)
            return FlightState::Lost;
        return standardState(drone, k);
    };
    flight.deviation = [](int drone, int k) {
        if (k >= 600 && k < 650)
            return 0.2;
        return standardDeviation(drone, k);
    };
    flight.events = events;
    const RunMetrics m = metricsOf("episodes.db", flight);

    QCOMPARE(m.episodes.size(), starts.size());
    for (std::size_t i = 0; i < starts.size(); ++i) {
        const FormationEpisode &e = m.episodes[i];
        QCOMPARE(e.start, starts[i]);
        QCOMPARE(e.end, ends[i]);
        QVERIFY(e.timeToFormation);
        QCOMPARE(*e.timeToFormation, timesToFormation[i]);
    }
}

void TestFormationMetrics::controllerTimingPercentiles_data()
{
    QTest::addColumn<int>("count"); // controller_s takes the values 1..count x 10 us, shuffled
    QTest::addColumn<double>("median");
    QTest::addColumn<double>("p99");

    // Nearest rank: p99 is the value of rank ceil(0.99 N).
    QTest::newRow("1000 ticks") << 1000 << 500.5e-5 << 990e-5;
    QTest::newRow("999 ticks") << 999 << 500e-5 << 990e-5;   // rank ceil(989.01) = 990
    QTest::newRow("100 ticks") << 100 << 50.5e-5 << 99e-5;
    QTest::newRow("101 ticks") << 101 << 51e-5 << 100e-5;    // rank ceil(99.99) = 100
    QTest::newRow("7 ticks") << 7 << 4e-5 << 7e-5;           // rank ceil(6.93) = 7: the max
    QTest::newRow("one tick") << 1 << 1e-5 << 1e-5;
}

void TestFormationMetrics::controllerTimingPercentiles()
{
    QFETCH(int, count);
    QFETCH(double, median);
    QFETCH(double, p99);

    Flight flight;
    flight.ticks = 10;
    // 7919 is prime, so k * 7919 mod count visits 0..count-1 once each: a fixed shuffle.
    for (int k = 0; k < count; ++k) {
        const int rank = static_cast<int>((static_cast<qint64>(k) * 7919) % count) + 1;
        flight.timing.push_back(TimingRecord{k, kPeriod * k, kPeriod, rank * 1e-5, 0.004, 0.0, QStringLiteral("ok")});
    }
    const RunMetrics m = metricsOf("percentiles.db", flight);
    QCOMPARE(m.timing.ticks, qint64{count});
    QCOMPARE(m.timing.controller.count, qint64{count});
    QCOMPARE(m.timing.controller.mean, (count + 1) / 2.0 * 1e-5);
    QCOMPARE(m.timing.controller.median, median);
    QCOMPARE(m.timing.controller.p99, p99);
    QCOMPARE(m.timing.controller.max, count * 1e-5);
    QCOMPARE(m.timing.solverNotOk, qint64{0});
}

void TestFormationMetrics::controllerTimingPeriodJitterLatencyStatus()
{
    // 1000 ticks: tick 0 has no previous tick (period 0, skipped); every 10th later tick comes
    // 2 ms late. Latency is 4 ms but once 20 ms. Every 100th tick's solver stopped at max_iter.
    // Not failures: no status, an empty one, "pid" (MPC off), and "idle" (no controller ran:
    // the engine writes controller_s = 0 then, left out of the controller statistics).
    Flight flight;
    flight.ticks = 10;
    for (int k = 0; k < 1000; ++k) {
        const double period = k == 0 ? 0.0 : (k % 10 == 0 ? 0.012 : 0.01);
        QString status = k % 100 == 0 ? QStringLiteral("max_iter") : QStringLiteral("ok");
        double controller = 0.002;
        if (k == 55)
            status = QString();
        if (k == 56)
            status = QStringLiteral("");
        if (k == 57)
            status = QStringLiteral("pid");
        if (k > 900) {
            status = QStringLiteral("idle");
            controller = 0.0;
        }
        flight.timing.push_back(TimingRecord{k, kPeriod * k, period, controller, k == 500 ? 0.02 : 0.004, 0.0, status});
    }
    const RunMetrics m = metricsOf("timing.db", flight);
    const ControlTimingMetrics &t = m.timing;
    QCOMPARE(t.ticks, qint64{1000});
    QCOMPARE(t.solverNotOk, qint64{10});
    QCOMPARE(t.controller.count, qint64{901});
    QCOMPARE(t.controller.median, 0.002);

    // 999 periods: 900 of 10 ms, 99 of 12 ms; nearest rank 990 falls among the late ones.
    QCOMPARE(t.loopPeriod.count, qint64{999});
    QCOMPARE(t.loopPeriod.mean, (900 * 0.01 + 99 * 0.012) / 999);
    QCOMPARE(t.loopPeriod.median, 0.01);
    QCOMPARE(t.loopPeriod.p99, 0.012);
    QCOMPARE(t.loopPeriod.max, 0.012);
    QCOMPARE(t.jitter.count, qint64{999});
    QCOMPARE(t.jitter.median, 0.0);
    QCOMPARE(t.jitter.p99, 0.012 - 0.01);
    QCOMPARE(t.jitter.max, 0.012 - 0.01);
    QCOMPARE(t.jitter.mean, 99 * (0.012 - 0.01) / 999);

    // One outlier in 1000 is above the 99th percentile but is the max.
    QCOMPARE(t.latency.count, qint64{1000});
    QCOMPARE(t.latency.p99, 0.004);
    QCOMPARE(t.latency.max, 0.02);
    QCOMPARE(t.latency.median, 0.004);
    QCOMPARE(t.controller.mean, 0.002);
}

void TestFormationMetrics::nullCellsAreSkipped()
{
    // cf1 has no position for 10 ticks of the formation (the engine writes NaN, SQLite stores
    // NULL); an edited file has a NULL flight state, a NULL reference and NULL timing cells.
    Flight flight;
    flight.deviation = [](int drone, int k) {
        const int j = k - kFormationStart;
        if (drone == 1 && j >= 500 && j < 510)
            return std::numeric_limits<double>::quiet_NaN();
        return standardDeviation(drone, k);
    };
    for (int k = 0; k < 100; ++k)
        flight.timing.push_back(TimingRecord{k, kPeriod * k, kPeriod, 0.001 * (k % 2 + 1), 0.004, 0.0, QStringLiteral("ok")});
    const QString path = file("nulls.db");
    auto run = writeFlight(path, flight);
    QVERIFY2(run, qPrintable(run ? QString() : run.error().toString()));
    {
        RawDb raw(path);
        QCOMPARE(raw.scalar("SELECT COUNT(*) FROM samples WHERE x IS NULL"), qint64{10});
        // cf3's last sample: unknown state, so not shown to have landed.
        QCOMPARE(raw.exec("UPDATE samples SET flight_state = NULL WHERE drone = 3 AND t > 11.585"), SQLITE_OK);
        // cf0 has no reference at j = 700: in formation, but no deviation.
        QCOMPARE(raw.exec("UPDATE samples SET ref_y = NULL WHERE drone = 0 AND t > 7.995 AND t < 8.005"), SQLITE_OK);
        // Odd ticks lose their controller time (the 2 ms ones), tick 3 its period.
        QCOMPARE(raw.exec("UPDATE timing SET controller_s = NULL WHERE tick % 2 = 1"), SQLITE_OK);
        QCOMPARE(raw.exec("UPDATE timing SET loop_period_s = NULL, latency_s = NULL, status = NULL WHERE tick = 3"), SQLITE_OK);
    }
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    auto result = computeRunMetrics(reader.value(), run.value());
    QVERIFY2(result, qPrintable(result ? QString() : result.error().toString()));
    const RunMetrics &m = result.value();

    QCOMPARE(m.episodes.size(), std::size_t{1});
    const FormationEpisode &e = m.episodes.front();
    QVERIFY(e.timeToFormation);
    QCOMPARE(*e.timeToFormation, 1.73);
    // 11 ticks without a deviation for one drone each: not shown within, so out of formation.
    QCOMPARE(e.timeInFormationPercent, 100.0 * (827 - 11) / 827);
    QCOMPARE(e.maxDeviation, 0.3 - 0.00145 * 173);
    QCOMPARE(e.drones[1].timeInFormationPercent, 100.0 * (827 - 10) / 827);
    QCOMPARE(e.drones[0].timeInFormationPercent, 100.0 * (827 - 1) / 827);
    // The mean skips the missing cells: cf1 has 817 deviations, 10 of them fewer at 0.01 m.
    QCOMPARE(e.drones[1].meanDeviation, (27 * 0.3 - 0.00145 * 5022 + 790 * 0.01) / 817);
    QVERIFY(!m.allLanded);

    QCOMPARE(m.timing.controller.count, qint64{50});
    QCOMPARE(m.timing.controller.mean, 0.001);
    QCOMPARE(m.timing.loopPeriod.count, qint64{98}); // tick 0 skipped, tick 3 NULL
    QCOMPARE(m.timing.latency.count, qint64{99});
}

void TestFormationMetrics::runSummaryFields()
{
    Flight flight;
    flight.events = {
        EventRecord{2.0, 1, QStringLiteral("safety.geofence"), QStringLiteral("cf1 at 2.1 m from centre")},
        EventRecord{3.0, std::nullopt, QStringLiteral("safety.battery"), QStringLiteral("low")},
        EventRecord{4.0, std::nullopt, QStringLiteral("mission.phase"), QStringLiteral("hold")},
        EventRecord{5.0, std::nullopt, QStringLiteral("log.safety"), QStringLiteral("not a safety event")},
    };
    RunMetrics m = metricsOf("summary.db", flight);
    QCOMPARE(m.runId, qint64{1});
    QCOMPARE(m.missionName, QStringLiteral("synthetic"));
    QCOMPARE(m.status, RunStatus::Finished);
    QCOMPARE(m.duration, 11.59);
    QCOMPARE(m.droneCount, 4);
    QCOMPARE(m.drones.size(), std::size_t{4});
    QCOMPARE(m.drones[3].name, QStringLiteral("cf3"));
    QCOMPARE(m.safetyEvents, 2);
    QVERIFY(m.allLanded);
    QCOMPARE(m.settings.formationThreshold, 0.05);

    // A drone that ends the run hovering has not landed; one that stays idle never flew.
    flight.state = [](int drone, int k) {
        if (drone == 3)
            return FlightState::Idle;
        if (drone == 2 && k >= 1150)
            return FlightState::Hovering;
        return standardState(drone, k);
    };
    m = metricsOf("summary-hovering.db", flight);
    QVERIFY(!m.allLanded);
    flight.state = [](int drone, int k) { return drone == 3 ? FlightState::Ready : standardState(drone, k); };
    m = metricsOf("summary-idle.db", flight);
    QVERIFY(m.allLanded);
    QCOMPARE(m.episodes.size(), std::size_t{1});
    QCOMPARE(m.episodes.front().drones.size(), std::size_t{3}); // cf3 was never in formation
}

void TestFormationMetrics::jsonKeysAndNulls()
{
    MetricsSettings never;
    never.formationThreshold = 0.005;
    const QJsonObject j = metricsOf("json.db", Flight{}, never).toJson();
    QCOMPARE(j[QStringLiteral("run_id")].toInteger(), qint64{1});
    QCOMPARE(j[QStringLiteral("status")].toString(), QStringLiteral("finished"));
    QCOMPARE(j[QStringLiteral("duration_s")].toDouble(), 11.59);
    QCOMPARE(j[QStringLiteral("drone_count")].toInt(), 4);
    QCOMPARE(j[QStringLiteral("settings")][QStringLiteral("formation_threshold_m")].toDouble(), 0.005);
    const QJsonArray episodes = j[QStringLiteral("episodes")].toArray();
    QCOMPARE(episodes.size(), 1);
    const QJsonObject e = episodes.at(0).toObject();
    QVERIFY(e[QStringLiteral("time_to_formation_s")].isNull());
    QCOMPARE(e[QStringLiteral("start_s")].toDouble(), 1.0);
    QCOMPARE(e[QStringLiteral("max_deviation_m")].toDouble(), 0.3);
    QCOMPARE(e[QStringLiteral("time_in_formation_pct")].toDouble(), 0.0);
    QCOMPARE(e[QStringLiteral("ticks")].toInteger(), qint64{1000});
    const QJsonObject d = e[QStringLiteral("drones")].toArray().at(2).toObject();
    QCOMPARE(d[QStringLiteral("name")].toString(), QStringLiteral("cf2"));
    QVERIFY(d[QStringLiteral("time_to_formation_s")].isNull());
    QVERIFY(d.contains(QStringLiteral("mean_deviation_m")));
    // The drones sit 1 m apart on the square: the closest pair is cf0-cf1 at the first tick.
    QCOMPARE(j[QStringLiteral("min_inter_drone_distance_m")].toDouble(), 1.0);
    QCOMPARE(j[QStringLiteral("closest_pair")][QStringLiteral("drone_a")].toInt(), 0);
    QCOMPARE(j[QStringLiteral("closest_pair")][QStringLiteral("drone_b")].toInt(), 1);
    // No timing rows: counts 0, statistics null.
    const QJsonObject timing = j[QStringLiteral("timing")].toObject();
    QCOMPARE(timing[QStringLiteral("ticks")].toInteger(), qint64{0});
    QCOMPARE(timing[QStringLiteral("controller")][QStringLiteral("count")].toInteger(), qint64{0});
    QVERIFY(timing[QStringLiteral("controller")][QStringLiteral("p99_s")].isNull());
    QVERIFY(timing[QStringLiteral("jitter")][QStringLiteral("max_s")].isNull());
    QCOMPARE(j[QStringLiteral("safety_events")].toInt(), 0);
    QCOMPARE(j[QStringLiteral("all_landed")].toBool(), true);

    // All grounded: no pair, null.
    Flight grounded;
    grounded.ticks = 10;
    grounded.state = [](int, int) { return FlightState::Landed; };
    const QJsonObject g = metricsOf("json-grounded.db", grounded).toJson();
    QVERIFY(g[QStringLiteral("min_inter_drone_distance_m")].isNull());
    QVERIFY(g[QStringLiteral("closest_pair")].isNull());
    QCOMPARE(g[QStringLiteral("episodes")].toArray().size(), 0);
}

void TestFormationMetrics::errors_data()
{
    QTest::addColumn<qint64>("runId");
    QTest::addColumn<double>("threshold");
    QTest::addColumn<QString>("where"); // "file": the store's path
    QTest::addColumn<QString>("what");

    QTest::newRow("unknown run") << qint64{7} << 0.05 << QStringLiteral("file") << QStringLiteral("no run 7 in this store");
    QTest::newRow("run 0") << qint64{0} << 0.05 << QStringLiteral("file") << QStringLiteral("no run 0 in this store");
    QTest::newRow("run without samples")
        << qint64{2} << 0.05 << QStringLiteral("file")
        << QStringLiteral("run 2 has no samples: nothing to compute metrics from");
    QTest::newRow("zero threshold") << qint64{1} << 0.0 << QStringLiteral("metrics settings")
                                    << QStringLiteral("formation threshold: expected a positive distance in m, got 0");
    QTest::newRow("NaN threshold") << qint64{1} << std::numeric_limits<double>::quiet_NaN()
                                   << QStringLiteral("metrics settings")
                                   << QStringLiteral("formation threshold: expected a positive distance in m, got nan");
}

void TestFormationMetrics::errors()
{
    QFETCH(qint64, runId);
    QFETCH(double, threshold);
    QFETCH(QString, where);
    QFETCH(QString, what);

    const QString path = file("errors.db");
    if (!QFile::exists(path)) {
        Flight flight;
        flight.ticks = 5;
        QVERIFY(writeFlight(path, flight));
        RunStore store; // run 2: started and finished, nothing recorded
        QVERIFY(store.open(path));
        QVERIFY(store.startRun(makeRunInfo(QStringLiteral("empty")), makeDrones(2)));
        QVERIFY(store.finishRun());
    }
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    MetricsSettings settings;
    settings.formationThreshold = threshold;
    auto result = computeRunMetrics(reader.value(), runId, settings);
    QVERIFY(!result);
    QCOMPARE(result.error().where, where == QStringLiteral("file") ? path : where);
    QCOMPARE(result.error().what, what);
}

void TestFormationMetrics::sixtySecondsOfFourDrones()
{
    // 60 s at 100 Hz, 4 drones: 24,000 sample rows and 6,000 timing rows.
    Flight flight;
    flight.ticks = 6000;
    flight.state = [](int, int k) {
        return k < 100 ? FlightState::TakingOff : (k < 5900 ? FlightState::InFormation : FlightState::Landed);
    };
    for (int k = 0; k < 6000; ++k)
        flight.timing.push_back(TimingRecord{k, kPeriod * k, kPeriod, 0.002, 0.004, 0.0, QStringLiteral("ok")});
    const QString path = file("sixty.db");
    auto run = writeFlight(path, flight);
    QVERIFY2(run, qPrintable(run ? QString() : run.error().toString()));
    auto reader = RunReader::open(path);
    QVERIFY(reader);
    QCOMPARE(reader.value().sampleCount(run.value()).value(), qint64{24000});

    // Its time is a benchmark (swarmstation-bench store, docs/benchmarks.md), not asserted here.
    auto result = computeRunMetrics(reader.value(), run.value());
    QVERIFY(result);
    QCOMPARE(result.value().episodes.size(), std::size_t{1});
    QCOMPARE(*result.value().episodes.front().timeToFormation, 1.73);
    QCOMPARE(result.value().timing.ticks, qint64{6000});
}

QTEST_GUILESS_MAIN(TestFormationMetrics)
#include "tst_formationmetrics.moc"

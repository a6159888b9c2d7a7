// swarmstation-bench: timing goals live here, never in pass/fail tests (machines are noisy).
//   swarmstation-bench sim --drones N --seconds S [--seed N] [--json]
//   swarmstation-bench mpc --drones N --horizon N_grid --kmax k [--solver cgmres|ipopt] [--updates U]
//                          [--speed-reference] [--controller centralized_mpc|decentralized_mpc] [--json]
//   swarmstation-bench log [--rows N] [--db FILE] [--json]
//   swarmstation-bench store [--repeats N] [--json]
//   swarmstation-bench engine [--realtime] [--seconds S] [--seed N] [--json]
//   swarmstation-bench connect [--drones 1,4,10] [--per-dongle K] [--seed N] [--json]
//   swarmstation-bench soak [--minutes M] [--seed N] [--json]

#include "BenchConnect.h"
#include "BenchDecentralizedMpc.h"
#include "BenchEngine.h"
#include "BenchLog.h"
#include "BenchMpc.h"
#include "BenchSim.h"
#include "BenchSoak.h"
#include "log/IngestBenchmark.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLoggingCategory>
#include <QTextStream>

#include <cstdio>
#include <utility>

namespace {

constexpr double kMaxEngineSeconds = 86400.0; ///< s, 24 h: `engine --seconds`

int fail(const QString &reason)
{
    QTextStream(stderr) << "swarmstation-bench: " << reason << '\n';
    return 2;
}

void print(const QJsonObject &result, bool json)
{
    QTextStream out(stdout);
    if (json) {
        out << QJsonDocument(result).toJson(QJsonDocument::Compact) << '\n';
        return;
    }
    for (auto it = result.begin(); it != result.end(); ++it)
        out << it.key() << ": " << it.value().toVariant().toString() << '\n';
}

int runSim(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Simulates N hovering drones (firmware 500 Hz, physics 1 kHz, mocap, radio) and reports the real-time factor."));
    parser.addHelpOption();
    const QCommandLineOption drones(QStringLiteral("drones"), QStringLiteral("Number of drones (1-256)."), QStringLiteral("N"), QStringLiteral("4"));
    const QCommandLineOption seconds(QStringLiteral("seconds"), QStringLiteral("Simulated seconds (> 0)."), QStringLiteral("S"), QStringLiteral("60"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed."), QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({drones, seconds, seed, json});
    parser.process(arguments);

    bool okDrones = false, okSeconds = false, okSeed = false;
    const int n = parser.value(drones).toInt(&okDrones);
    const double s = parser.value(seconds).toDouble(&okSeconds);
    const qulonglong sd = parser.value(seed).toULongLong(&okSeed);
    if (!okDrones || n < 1 || n > 256)
        return fail(QStringLiteral("--drones: expected a whole number 1-256, got \"%1\"").arg(parser.value(drones)));
    if (!okSeconds || !(s > 0.0))
        return fail(QStringLiteral("--seconds: expected a number > 0, got \"%1\"").arg(parser.value(seconds)));
    if (!okSeed)
        return fail(QStringLiteral("--seed: expected a whole number, got \"%1\"").arg(parser.value(seed)));
    print(swarm::bench::runSimBenchmark(n, s, sd), parser.isSet(json));
    return 0;
}

int runMpc(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Closed loop of the formation MPC (line -> grid, 100 Hz) on its own model; times each solver call."));
    parser.addHelpOption();
    const QCommandLineOption drones(QStringLiteral("drones"), QStringLiteral("Number of drones (1-256)."), QStringLiteral("N"), QStringLiteral("4"));
    const QCommandLineOption horizon(QStringLiteral("horizon"), QStringLiteral("Grid points N of the horizon (1-1000)."), QStringLiteral("N_grid"), QStringLiteral("20"));
    const QCommandLineOption kmax(QStringLiteral("kmax"), QStringLiteral("GMRES iterations per update (1-100)."), QStringLiteral("k"), QStringLiteral("5"));
    const QCommandLineOption solver(QStringLiteral("solver"), QStringLiteral("cgmres or ipopt."), QStringLiteral("name"), QStringLiteral("cgmres"));
    const QCommandLineOption updates(QStringLiteral("updates"), QStringLiteral("Control ticks (>= 1)."), QStringLiteral("U"), QStringLiteral("1000"));
    const QCommandLineOption speed(QStringLiteral("speed-reference"), QStringLiteral("Track a drifting grid (thesis 6.9 variant)."));
    const QCommandLineOption controller(QStringLiteral("controller"),
        QStringLiteral("Controller kind: centralized_mpc (--drones, --solver apply) or decentralized_mpc (4 and 50 drones, pools 1 and 2)."),
        QStringLiteral("K"), QStringLiteral("centralized_mpc"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({drones, horizon, kmax, solver, updates, speed, controller, json});
    parser.process(arguments);

    swarm::bench::MpcBenchmarkOptions o;
    bool ok = false;
    o.drones = parser.value(drones).toInt(&ok);
    if (!ok || o.drones < 1 || o.drones > 256)
        return fail(QStringLiteral("--drones: expected a whole number 1-256, got \"%1\"").arg(parser.value(drones)));
    o.horizonSteps = parser.value(horizon).toInt(&ok);
    if (!ok || o.horizonSteps < 1 || o.horizonSteps > 1000)
        return fail(QStringLiteral("--horizon: expected a whole number 1-1000, got \"%1\"").arg(parser.value(horizon)));
    o.kmax = parser.value(kmax).toInt(&ok);
    if (!ok || o.kmax < 1 || o.kmax > 100)
        return fail(QStringLiteral("--kmax: expected a whole number 1-100, got \"%1\"").arg(parser.value(kmax)));
    o.updates = parser.value(updates).toInt(&ok);
    if (!ok || o.updates < 1)
        return fail(QStringLiteral("--updates: expected a whole number >= 1, got \"%1\"").arg(parser.value(updates)));
    o.solver = parser.value(solver);
    if (o.solver != QLatin1String("cgmres") && o.solver != QLatin1String("ipopt"))
        return fail(QStringLiteral("--solver: expected cgmres or ipopt, got \"%1\"").arg(o.solver));
    o.speedReference = parser.isSet(speed);
    o.controller = parser.value(controller);
    // One benchmark per controller kind; a kind without one is refused by name.
    using Benchmark = QJsonObject (*)(const swarm::bench::MpcBenchmarkOptions &, QString *);
    const std::pair<const char *, Benchmark> benchmarks[] = {
        {"centralized_mpc", &swarm::bench::runMpcBenchmark},
        {"decentralized_mpc", &swarm::bench::runDecentralizedMpcBenchmark},
    };
    Benchmark run = nullptr;
    QStringList known;
    for (const auto &[name, benchmark] : benchmarks) {
        known << QLatin1String(name);
        if (o.controller == QLatin1String(name))
            run = benchmark;
    }
    if (run == nullptr)
        return fail(QStringLiteral("--controller: expected one of %1, got \"%2\"").arg(known.join(QStringLiteral(", ")), o.controller));
    QString error;
    const QJsonObject result = run(o, &error);
    if (!error.isEmpty())
        return fail(error);
    print(result, parser.isSet(json));
    return 0;
}

int runLog(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Writes sample rows through the run store (logger thread, batched WAL transactions) and reports rows/s."));
    parser.addHelpOption();
    const QCommandLineOption rows(QStringLiteral("rows"), QStringLiteral("Sample rows to write (>= 1000)."), QStringLiteral("N"), QStringLiteral("1000000"));
    const QCommandLineOption file(QStringLiteral("db"), QStringLiteral("Database file (replaced)."), QStringLiteral("FILE"), QStringLiteral("/tmp/swarmstation-bench-log.db"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({rows, file, json});
    parser.process(arguments);
    bool ok = false;
    const qint64 n = parser.value(rows).toLongLong(&ok);
    if (!ok || n < 1000)
        return fail(QStringLiteral("--rows: expected a whole number >= 1000, got \"%1\"").arg(parser.value(rows)));
    const auto figure = swarm::log::measureIngest(parser.value(file), n);
    if (!figure)
        return fail(figure.error().toString());
    QJsonObject result;
    result[QStringLiteral("benchmark")] = QStringLiteral("log");
    result[QStringLiteral("rows")] = static_cast<double>(figure->rows);
    result[QStringLiteral("seconds")] = figure->seconds;
    result[QStringLiteral("rows_per_second")] = figure->rowsPerSecond;
    result[QStringLiteral("dropped")] = static_cast<double>(figure->dropped);
    print(result, parser.isSet(json));
    return 0;
}

int runEngine(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Flies the default mission with the whole engine (session, world, run store into a temporary file): "
        "on virtual time the real-time factor; with --realtime the loop period's deviation from 10 ms."));
    parser.addHelpOption();
    const QCommandLineOption realTime(QStringLiteral("realtime"), QStringLiteral("Pace the engine thread with the wall clock."));
    const QCommandLineOption seconds(QStringLiteral("seconds"),
        QStringLiteral("Figure-eight duration in seconds, (0, 86400] (default: 20 with --realtime, else the mission's 30); "
                       "the rest of the mission adds about 28 s. Over an hour it is flown as one-hour legs."),
        QStringLiteral("S"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed."), QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({realTime, seconds, seed, json});
    parser.process(arguments);

    swarm::bench::EngineBenchmarkOptions o;
    o.realTime = parser.isSet(realTime);
    bool ok = false;
    if (parser.isSet(seconds)) {
        const double s = parser.value(seconds).toDouble(&ok);
        // A day is the longest soak worth running; the run store grows by about 0.4 GB per
        // simulated hour (docs/benchmarks.md), which bounds it more than the bench does.
        if (!ok || !(s > 0.0) || s > kMaxEngineSeconds)
            return fail(QStringLiteral("--seconds: expected a number of seconds in (0, %1] (24 h), got \"%2\"")
                            .arg(kMaxEngineSeconds).arg(parser.value(seconds)));
        o.trajectorySeconds = s;
    } else if (o.realTime) {
        o.trajectorySeconds = 20.0;
    }
    o.seed = parser.value(seed).toULongLong(&ok);
    if (!ok)
        return fail(QStringLiteral("--seed: expected a whole number, got \"%1\"").arg(parser.value(seed)));
    // The engine's events are debug lines; printing them would be timed with the flight.
    QLoggingCategory::setFilterRules(QStringLiteral("swarm.*.debug=false\nswarm.*.info=false"));
    const auto result = swarm::bench::runEngineBenchmark(o);
    if (!result)
        return fail(result.error().toString());
    print(result.value(), parser.isSet(json));
    return 0;
}

int runConnect(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Connects simulated swarms through the engine with a cold and a warm log TOC cache and reports "
        "the connect time on the run clock and the wall clock."));
    parser.addHelpOption();
    const QCommandLineOption drones(QStringLiteral("drones"), QStringLiteral("Drone counts, comma-separated (each 1-256)."),
        QStringLiteral("N,N,..."), QStringLiteral("1,4,10"));
    const QCommandLineOption perDongle(QStringLiteral("per-dongle"),
        QStringLiteral("Drones per simulated Crazyradio (1-256; default 10: up to 10 drones on one)."), QStringLiteral("K"),
        QStringLiteral("10"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed."), QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({drones, perDongle, seed, json});
    parser.process(arguments);

    swarm::bench::ConnectBenchmarkOptions o;
    o.droneCounts.clear();
    bool ok = false;
    for (const QString &count : parser.value(drones).split(QLatin1Char(','))) {
        const int n = count.trimmed().toInt(&ok);
        if (!ok || n < 1 || n > 256)
            return fail(QStringLiteral("--drones: expected whole numbers 1-256 separated by commas, got \"%1\"").arg(parser.value(drones)));
        o.droneCounts.push_back(n);
    }
    o.perDongle = parser.value(perDongle).toInt(&ok);
    if (!ok || o.perDongle < 1 || o.perDongle > 256)
        return fail(QStringLiteral("--per-dongle: expected a whole number 1-256, got \"%1\"").arg(parser.value(perDongle)));
    o.seed = parser.value(seed).toULongLong(&ok);
    if (!ok)
        return fail(QStringLiteral("--seed: expected a whole number, got \"%1\"").arg(parser.value(seed)));
    QLoggingCategory::setFilterRules(QStringLiteral("swarm.*.debug=false\nswarm.*.info=false"));
    const auto result = swarm::bench::runConnectBenchmark(o);
    if (!result)
        return fail(result.error().toString());
    if (parser.isSet(json)) {
        print(result.value(), true);
        return 0;
    }
    QTextStream out(stdout);
    out << "drones  cache  streaming_s  run_s   wall_s   toc_items  (" << o.perDongle << " drones per Crazyradio)\n";
    for (const QJsonValue &v : result->value(QStringLiteral("runs")).toArray()) {
        const QJsonObject r = v.toObject();
        out << QStringLiteral("%1  %2  %3  %4  %5  %6\n")
                   .arg(r.value(QStringLiteral("drones")).toInt(), 6)
                   .arg(r.value(QStringLiteral("cache")).toString(), 5)
                   .arg(r.value(QStringLiteral("streaming_seconds")).toDouble(), 11, 'f', 2)
                   .arg(r.value(QStringLiteral("run_seconds")).toDouble(), 6, 'f', 2)
                   .arg(r.value(QStringLiteral("wall_seconds")).toDouble(), 7, 'f', 4)
                   .arg(r.value(QStringLiteral("toc_item_requests")).toInt(), 9);
    }
    return 0;
}

int runSoak(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Flies the default mission stretched to M minutes through the engine on virtual time, with mocap dropouts and "
        "radio blackouts every simulated minute; reports the peak resident set every 10 minutes, non-finite values "
        "and rejected controller steps. Progress on stderr."));
    parser.addHelpOption();
    const QCommandLineOption minutes(QStringLiteral("minutes"), QStringLiteral("Simulated flight in minutes, 1-60."),
                                     QStringLiteral("M"), QStringLiteral("60"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed."), QStringLiteral("N"),
                                  QStringLiteral("1"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print one JSON object."));
    parser.addOptions({minutes, seed, json});
    parser.process(arguments);

    swarm::bench::SoakBenchmarkOptions o;
    bool ok = false;
    o.minutes = parser.value(minutes).toDouble(&ok);
    if (!ok || !(o.minutes >= 1.0) || o.minutes > 60.0)
        return fail(QStringLiteral("--minutes: expected a number 1-60, got \"%1\"").arg(parser.value(minutes)));
    o.seed = parser.value(seed).toULongLong(&ok);
    if (!ok)
        return fail(QStringLiteral("--seed: expected a whole number, got \"%1\"").arg(parser.value(seed)));
    QLoggingCategory::setFilterRules(QStringLiteral("swarm.*.debug=false\nswarm.*.info=false"));
    const auto result = swarm::bench::runSoakBenchmark(o);
    if (!result)
        return fail(result.error().toString());
    print(result.value(), parser.isSet(json));
    return 0;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("swarmstation-bench"));
    QStringList arguments = QCoreApplication::arguments();
    const QString usage =
        QStringLiteral("usage: swarmstation-bench sim|mpc|log|store|engine|connect|soak [--help] [options]");
    if (arguments.size() < 2 || arguments.at(1) == QStringLiteral("--help") || arguments.at(1) == QStringLiteral("-h")) {
        QTextStream(stdout)
            << usage
            << "\n  sim    real-time factor of the simulated swarm"
               "\n  mpc    update time of the formation MPC (C/GMRES or Ipopt)"
               "\n  log    sample rows per second into the SQLite run store"
               "\n  store  time of a run's metrics, and rows visible without a flush"
               "\n  engine the default mission through the engine: real-time factor, loop jitter"
               "\n  connect connect time of 1, 4, 10 simulated drones, cold and warm log TOC cache"
               "\n  soak   an hour of flight with faults: peak memory, non-finite values, rejected steps\n";
        return arguments.size() < 2 ? 2 : 0;
    }
    const QString command = arguments.takeAt(1);
    if (command == QStringLiteral("sim"))
        return runSim(arguments);
    if (command == QStringLiteral("log"))
        return runLog(arguments);
    if (command == QStringLiteral("store"))
        return swarm::bench::runStoreBenchmark(arguments); // metrics time, rows visible without a flush
    if (command == QStringLiteral("mpc"))
        return runMpc(arguments);
    if (command == QStringLiteral("engine"))
        return runEngine(arguments);
    if (command == QStringLiteral("connect"))
        return runConnect(arguments);
    if (command == QStringLiteral("soak"))
        return runSoak(arguments);
    return fail(QStringLiteral("unknown benchmark \"%1\"; %2").arg(command, usage));
}

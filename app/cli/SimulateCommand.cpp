// swarmstation-cli simulate: a mission (docs/missions.md) flown by the engine on the simulated
// world (session::SimulatedSession), recorded in the run store (docs/run-store.md), then its
// formation metrics (docs/metrics.md) computed back from the store, as for a real flight.

#include "SimulateCommand.h"

#include "CliSupport.h"
#include "RunStoreArguments.h"

#include "log/FormationMetrics.h"
#include "log/RunReader.h"
#include "mission/Mission.h"
#include "session/SimulatedSession.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonDocument>
#include <QLoggingCategory>
#include <QTextStream>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <mutex>
#include <optional>
#include <thread>

#include <unistd.h>

namespace swarm::cli {

namespace {

// --- Ctrl-C --------------------------------------------------------------------------------------
// The operator's abort semantics (reference/swarm-operator-ux.md): the first SIGINT lands every
// drone, the second stops the motors, a third kills the program (default action restored).
// The handler only counts; the flight's progress callback acts on the count (engine thread).

std::atomic<int> g_interrupts{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free counter");

void onInterrupt(int)
{
    if (g_interrupts.fetch_add(1, std::memory_order_acq_rel) + 1 >= 2) {
        struct sigaction action = {};
        action.sa_handler = SIG_DFL;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, nullptr); // async-signal-safe (POSIX)
    }
}

/// Installs onInterrupt for the flight and puts the previous handler back afterwards.
class InterruptGuard
{
public:
    InterruptGuard()
    {
        g_interrupts.store(0);
        struct sigaction action = {};
        action.sa_handler = onInterrupt;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART; // the logger's writes and the pacer's sleeps just go on
        sigaction(SIGINT, &action, &m_previous);
    }
    ~InterruptGuard() { sigaction(SIGINT, &m_previous, nullptr); }
    InterruptGuard(const InterruptGuard &) = delete;
    InterruptGuard &operator=(const InterruptGuard &) = delete;

private:
    struct sigaction m_previous = {};
};

/// Turns the interrupt count into engine commands. poll() runs on the thread that ticks the
/// engine (the progress callback), so reading the flight states there is safe.
class InterruptResponse
{
public:
    void poll(engine::SwarmEngine &engine)
    {
        const int interrupts = g_interrupts.load(std::memory_order_acquire);
        if (interrupts >= 2 && m_handled < 2) {
            engine.requestEmergencyStop();
            engine.commands().push(engine::EmergencyStopCommand{});
            m_handled = 2;
        } else if (interrupts == 1 && m_handled == 0) {
            engine.commands().push(engine::LandCommand{});
            m_handled = 1;
            m_sinceLand = 0;
        } else if (m_handled == 1 && ++m_sinceLand >= 10 && anyFlyingUp(engine)) {
            // The mission script plays on: a take-off it starts after the interrupt (one that
            // came while connecting) is landed again, about a simulated second later at most.
            engine.commands().push(engine::LandCommand{});
            m_sinceLand = 0;
        }
    }
    int handled() const { return m_handled; }

private:
    static bool anyFlyingUp(const engine::SwarmEngine &engine)
    {
        for (std::size_t i = 0; i < engine.droneCount(); ++i) {
            const engine::FlightState s = engine.state(i);
            if (s == engine::FlightState::TakingOff || s == engine::FlightState::Hovering || s == engine::FlightState::InFormation)
                return true;
        }
        return false;
    }

    int m_handled = 0;
    int m_sinceLand = 0;
};

// --- Progress on stderr --------------------------------------------------------------------------

/// Draws the progress bar (when stderr is a terminal) and the interrupt notices from its own
/// thread: in real time the progress callback runs on the engine thread, which must never wait
/// on a terminal (design.md, Threads). The callback only stores an atomic.
class ProgressReporter
{
public:
    ProgressReporter(bool bar, bool realTime) : m_bar(bar), m_realTime(realTime)
    {
        m_clock.start();
        m_thread = std::thread([this] { loop(); });
    }
    ~ProgressReporter() { finish(); }
    ProgressReporter(const ProgressReporter &) = delete;
    ProgressReporter &operator=(const ProgressReporter &) = delete;

    void set(double fraction) { m_permille.store(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000.0)), std::memory_order_relaxed); }

    void finish()
    {
        if (!m_thread.joinable())
            return;
        {
            const std::lock_guard lock(m_mutex);
            m_stop = true;
        }
        m_wake.notify_all();
        m_thread.join();
    }

private:
    void loop()
    {
        std::unique_lock lock(m_mutex);
        for (;;) {
            const bool stopping = m_stop;
            lock.unlock();
            report(stopping);
            lock.lock();
            if (stopping)
                return;
            m_wake.wait_for(lock, std::chrono::milliseconds(100), [this] { return m_stop; });
        }
    }

    void report(bool last)
    {
        QTextStream err(stderr);
        const int interrupts = g_interrupts.load(std::memory_order_acquire);
        if (interrupts > m_noticed) {
            if (m_drawn)
                err << '\n';
            m_drawn = false;
            err << (interrupts == 1 ? "swarmstation-cli: interrupted: landing every drone (Ctrl-C again stops the motors)\n"
                                    : "swarmstation-cli: interrupted again: emergency stop\n");
            m_noticed = interrupts;
        }
        if (!m_bar)
            return;
        const int permille = m_permille.load(std::memory_order_relaxed);
        if (permille / 10 != m_shown / 10 || !m_drawn || last) {
            constexpr int width = 30;
            const int filled = permille * width / 1000;
            err << QStringLiteral("\r[%1%2] %3 %")
                       .arg(QString(filled, QLatin1Char('#')), QString(width - filled, QLatin1Char(' ')))
                       .arg(permille / 10, 3);
            if (m_realTime)
                err << QStringLiteral("  %1 s").arg(static_cast<double>(m_clock.elapsed()) / 1000.0, 5, 'f', 1);
            err.flush();
            m_shown = permille;
            m_drawn = true;
        }
        if (last && m_drawn)
            err << '\n';
    }

    const bool m_bar;
    const bool m_realTime;
    QElapsedTimer m_clock;
    std::atomic<int> m_permille{0};
    std::mutex m_mutex;
    std::condition_variable m_wake;
    bool m_stop = false;
    std::thread m_thread;
    // Reporter-thread state.
    int m_shown = -1;
    int m_noticed = 0;
    bool m_drawn = false;
};

// --- The readable summary ------------------------------------------------------------------------

QString droneName(const mission::Mission &mission, std::size_t index)
{
    return index < mission.drones.size() ? mission.drones[index].name : QStringLiteral("drone %1").arg(index);
}

QString milliseconds(const log::TimingStatistics &s, double value)
{
    return s.count > 0 ? QStringLiteral("%1 ms").arg(value * 1000.0, 0, 'f', 3) : QStringLiteral("-");
}

void printEpisodes(QTextStream &out, const log::RunMetrics &m)
{
    if (m.episodes.empty()) {
        out << "Formation: no episode (never every airborne drone in formation)\n";
        return;
    }
    out << QStringLiteral("Formation %1 %2 %3 %4 %5 %6\n")
               .arg(QStringLiteral("episode"), -8)
               .arg(QStringLiteral("from"), 9)
               .arg(QStringLiteral("T_f"), 8)
               .arg(QStringLiteral("mean dev"), 9)
               .arg(QStringLiteral("max dev"), 9)
               .arg(QStringLiteral("in formation"), 13);
    for (std::size_t i = 0; i < m.episodes.size(); ++i) {
        const log::FormationEpisode &e = m.episodes[i];
        out << QStringLiteral("          %1 %2 %3 %4 %5 %6\n")
                   .arg(static_cast<int>(i) + 1, -8)
                   .arg(QStringLiteral("%1 s").arg(e.start, 0, 'f', 1), 9)
                   .arg(e.timeToFormation ? QStringLiteral("%1 s").arg(*e.timeToFormation, 0, 'f', 2) : QStringLiteral("never"), 8)
                   .arg(millimetres(e.meanDeviation), 9)
                   .arg(millimetres(e.maxDeviation), 9)
                   .arg(QStringLiteral("%1 %").arg(e.timeInFormationPercent, 0, 'f', 1), 13);
    }
}

void printMetrics(QTextStream &out, const mission::Mission &mission, const log::RunMetrics &m)
{
    printEpisodes(out, m);
    if (m.minInterDroneDistance) {
        out << QStringLiteral("Closest approach: %1 m (%2 and %3 at t = %4 s)\n")
                   .arg(*m.minInterDroneDistance, 0, 'f', 3)
                   .arg(droneName(mission, static_cast<std::size_t>(std::max(0, m.closestPairA))),
                        droneName(mission, static_cast<std::size_t>(std::max(0, m.closestPairB))))
                   .arg(m.closestPairTime, 0, 'f', 2);
    } else {
        out << "Closest approach: never two drones airborne at once\n";
    }
    const log::ControlTimingMetrics &t = m.timing;
    out << QStringLiteral("Controller step: median %1, p99 %2 (%3 ticks, %4 not ok)\n")
               .arg(milliseconds(t.controller, t.controller.median), milliseconds(t.controller, t.controller.p99))
               .arg(t.ticks)
               .arg(t.solverNotOk);
    out << QStringLiteral("Loop period: p99 jitter %1, max %2 (|period - %3 ms|)\n")
               .arg(milliseconds(t.jitter, t.jitter.p99), milliseconds(t.jitter, t.jitter.max))
               .arg(m.settings.nominalPeriod * 1000.0, 0, 'g', 3);
    out << QStringLiteral("Safety events: %1\n").arg(m.safetyEvents);
}

void printSummary(const mission::Mission &mission, const session::SessionResult &r, const std::optional<log::RunMetrics> &metrics,
                  const QString &db, std::uint64_t seed, bool realTime)
{
    QTextStream out(stdout);
    out << QStringLiteral("Mission \"%1\": %2 drones, %3, seed %4\n")
               .arg(mission.name)
               .arg(mission.drones.size())
               .arg(realTime ? QStringLiteral("real time") : QStringLiteral("virtual time"))
               .arg(seed);
    out << QStringLiteral("Recorded as run %1 in %2\n").arg(r.runId).arg(db);
    out << QStringLiteral("Simulated %1 s in %2 s of wall time (%3x); %4 records written, %5 dropped\n")
               .arg(r.simulatedSeconds, 0, 'f', 2)
               .arg(r.wallSeconds, 0, 'f', 2)
               .arg(r.wallSeconds > 0.0 ? r.simulatedSeconds / r.wallSeconds : 0.0, 0, 'f', 1)
               .arg(r.storeStats.written)
               .arg(r.storeStats.dropped);
    QStringList states;
    for (std::size_t i = 0; i < r.finalStates.size(); ++i)
        states << droneName(mission, i) + QLatin1Char(' ') + QLatin1String(engine::toString(r.finalStates[i]));
    out << QStringLiteral("Final states: %1\n").arg(states.join(QStringLiteral(", ")));
    if (metrics)
        printMetrics(out, mission, *metrics);
    out << (r.allLanded ? "Every drone landed.\n" : "NOT every drone landed.\n");
    out << (r.finished ? QStringLiteral("Run %1 finished.\n").arg(r.runId)
                       : QStringLiteral("Run %1 aborted: %2\n").arg(r.runId).arg(r.abortReason));
}

// --- Options -------------------------------------------------------------------------------------

struct SimulateRequest
{
    mission::Mission mission;
    session::SessionOptions options;
};

Result<SimulateRequest> readRequest(const QCommandLineParser &parser, const QCommandLineOption &missionOption,
                                    const QCommandLineOption &dbOption, const QCommandLineOption &seedOption)
{
    SimulateRequest request;
    if (parser.isSet(missionOption)) {
        Result<mission::Mission> loaded = mission::Mission::fromJsonFile(parser.value(missionOption));
        if (!loaded)
            return loaded.error();
        request.mission = std::move(loaded).value();
    } else {
        request.mission = mission::Mission::builtInDefault();
    }
    if (parser.isSet(seedOption)) {
        bool ok = false;
        request.options.seed = parser.value(seedOption).toULongLong(&ok);
        if (!ok)
            return makeError(QStringLiteral("--seed"), QStringLiteral("expected a whole number >= 0, got \"%1\"").arg(parser.value(seedOption)));
    }
    QString db = parser.value(dbOption);
    if (db.isEmpty())
        return makeError(QStringLiteral("--db"), QStringLiteral("expected a file name"));
    // The default store's folder does not exist before the first run.
    const QString folder = QFileInfo(db).absolutePath();
    if (!QDir().mkpath(folder))
        return makeError(folder, QStringLiteral("cannot create the run store's folder"));
    request.options.databasePath = QFileInfo(db).absoluteFilePath();
    return request;
}

} // namespace

int runSimulate(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Flies a mission on the simulated swarm with the controller engine, records the run in the "
        "run store, and prints the final states and the run's formation metrics (docs/metrics.md). "
        "Exit code 0 when the run finished (the mission's script played to its end and every drone "
        "landed), 1 when it flew but did not finish (the run is stored aborted, with the reason), "
        "2 when nothing flew or on bad input. In real time, Ctrl-C lands every drone; a second Ctrl-C stops the motors. "
        "The engine's events are in the run store (events table); QT_LOGGING_RULES=\"swarm.*=true\" also prints them."));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption missionOption(QStringLiteral("mission"),
        QStringLiteral("Mission file (docs/missions.md). Default: the built-in default mission (resources/missions/default.json)."),
        QStringLiteral("FILE"));
    const QCommandLineOption dbOption(QStringLiteral("db"),
        QStringLiteral("Run store file to record into, created (with its folder) if missing. Default: %1 (shared with the GUI; $XDG_DATA_HOME moves it).")
            .arg(defaultRunStorePath()),
        QStringLiteral("FILE"), defaultRunStorePath());
    const QCommandLineOption realTimeOption(QStringLiteral("realtime"), QStringLiteral("Pace the flight with the wall clock (the engine's own thread)."));
    const QCommandLineOption seedOption(QStringLiteral("seed"), QStringLiteral("Simulation seed; default: the mission's (simulation.seed)."), QStringLiteral("N"));
    const QCommandLineOption jsonOption(QStringLiteral("json"),
        QStringLiteral("Print one JSON object {\"session\", \"metrics\", \"db\"}; no progress bar."));
    const QCommandLineOption noPacketsOption(QStringLiteral("no-packets"), QStringLiteral("Do not record the radio packets (a smaller run store)."));
    parser.addOptions({missionOption, dbOption, realTimeOption, seedOption, jsonOption, noPacketsOption});
    if (auto exit = parseArguments(parser, help, arguments))
        return *exit;

    Result<SimulateRequest> request = readRequest(parser, missionOption, dbOption, seedOption);
    if (!request)
        return fail(request.error().toString());
    const mission::Mission &mission = request.value().mission;
    session::SessionOptions &options = request.value().options;
    options.realTime = parser.isSet(realTimeOption);
    options.recordPackets = !parser.isSet(noPacketsOption);
    const bool json = parser.isSet(jsonOption);
    const std::uint64_t seed = options.seed.value_or(mission.simulation.seed);

    // Every engine event (state changes, commands) is a debug line and goes into the run store
    // anyway; on the terminal it would bury the summary. QT_LOGGING_RULES still overrides this.
    QLoggingCategory::setFilterRules(QStringLiteral("swarm.*.debug=false\nswarm.*.info=false"));
    auto created = session::SimulatedSession::create(mission, options);
    if (!created)
        return fail(created.error().toString());
    std::unique_ptr<session::SimulatedSession> session = std::move(created).value();

    log::MetricsSettings settings;
    settings.nominalPeriod = session->engine().settings().controlPeriod;
    session::SessionResult result;
    {
        const InterruptGuard guard;
        ProgressReporter reporter(!json && isatty(STDERR_FILENO), options.realTime);
        InterruptResponse response;
        engine::SwarmEngine &engine = session->engine();
        int marked = 0; // interrupts already written into the run's fate
        result = session->run([&](double fraction) {
            reporter.set(fraction);
            response.poll(engine);
            if (response.handled() > marked) {
                marked = response.handled();
                session->markAborted(marked == 1 ? QStringLiteral("interrupted (SIGINT): every drone was told to land")
                                                 : QStringLiteral("interrupted twice (SIGINT): motors stopped"));
            }
        });
        reporter.finish();
    }
    session.reset(); // closes the store: every record is in the file before it is read back

    std::optional<log::RunMetrics> metrics;
    QString metricsError;
    auto reader = log::RunReader::open(options.databasePath);
    if (!reader) {
        metricsError = reader.error().toString();
    } else if (auto computed = log::computeRunMetrics(reader.value(), result.runId, settings)) {
        metrics = std::move(computed).value();
    } else {
        metricsError = computed.error().toString();
    }

    if (json) {
        const QJsonObject object{
            {QStringLiteral("session"), result.toJson()},
            {QStringLiteral("metrics"), metrics ? QJsonValue(metrics->toJson()) : QJsonValue()},
            {QStringLiteral("db"), options.databasePath},
        };
        QTextStream(stdout) << QJsonDocument(object).toJson(QJsonDocument::Compact) << '\n';
    } else {
        printSummary(mission, result, metrics, options.databasePath, seed, options.realTime);
    }
    if (!metrics)
        return fail(QStringLiteral("metrics of run %1: %2").arg(result.runId).arg(metricsError));
    if (result.finished)
        return 0;
    QTextStream(stderr) << "swarmstation-cli: " << (result.flew ? QString() : QStringLiteral("nothing flew: "))
                        << result.abortReason << '\n';
    return result.exitCode();
}

} // namespace swarm::cli

// swarmstation-cli simulate: a mission (docs/missions.md) flown by the engine on the simulated
// world (session::SimulatedSession), recorded in the run store (docs/run-store.md), then its
// formation metrics (docs/metrics.md) computed back from the store, as for a real flight.

#include "SimulateCommand.h"

#include "CliSupport.h"
#include "FlightReport.h"
#include "Interrupts.h"
#include "ProgressReporter.h"
#include "RunStoreArguments.h"

#include "mission/Mission.h"
#include "mission/MissionNames.h"
#include "session/SimulatedSession.h"

#include <QLoggingCategory>
#include <QTextStream>

#include <cmath>
#include <optional>

#include <unistd.h>

namespace swarm::cli {

namespace {

// --- Ctrl-C (Interrupts.h) -----------------------------------------------------------------------

/// Turns the interrupt count into engine commands. poll() runs on the thread that ticks the
/// engine (the progress callback), so reading the flight states there is safe.
class InterruptResponse
{
public:
    void poll(engine::SwarmEngine &engine)
    {
        const int interrupts = interruptCount();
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
            if (s == engine::FlightState::TakingOff || s == engine::FlightState::Hovering
                || s == engine::FlightState::InFormation)
                return true;
        }
        return false;
    }

    int m_handled = 0;
    int m_sinceLand = 0;
};

// --- The summary's first lines (FlightReport.h prints the rest) ---------------------------------

QStringList headline(const mission::Mission &mission, const session::SessionResult &r, std::uint64_t seed,
                     bool realTime)
{
    return {QStringLiteral("Mission \"%1\": %2 drones, %3, seed %4, controller %5")
                .arg(mission.name)
                .arg(mission.drones.size())
                .arg(realTime ? QStringLiteral("real time") : QStringLiteral("virtual time"))
                .arg(seed)
                .arg(mission::controllerKindName(mission.controller.kind)),
            QStringLiteral("Simulated %1 s in %2 s of wall time (%3x); %4 records written, %5 dropped")
                .arg(r.runSeconds, 0, 'f', 2)
                .arg(r.wallSeconds, 0, 'f', 2)
                .arg(r.wallSeconds > 0.0 ? r.runSeconds / r.wallSeconds : 0.0, 0, 'f', 1)
                .arg(r.storeStats.written)
                .arg(r.storeStats.dropped)};
}

// --- Options -------------------------------------------------------------------------------------

struct SimulateRequest
{
    mission::Mission mission;
    session::SessionOptions options;
};

/// --controller KIND: the mission flies that controller instead of its controller.kind, checked
/// against the mission's formations as the file's own kind is (docs/missions.md, "Controller").
Status overrideController(mission::Mission &mission, const QString &kindName, const QString &source)
{
    const std::optional<control::ControllerKind> kind = mission::controllerKindFromName(kindName);
    if (!kind)
        return makeError(QStringLiteral("--controller"),
                         QStringLiteral("expected one of %1, got \"%2\"")
                             .arg(mission::controllerKindNames().join(QStringLiteral(", ")), kindName));
    mission.controller.kind = *kind;
    return mission.validate(QStringLiteral("%1 with --controller %2").arg(source, kindName));
}

Result<SimulateRequest> readRequest(const QCommandLineParser &parser, const QCommandLineOption &missionOption,
                                    const QCommandLineOption &dbOption, const QCommandLineOption &seedOption,
                                    const QCommandLineOption &controllerOption)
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
    if (parser.isSet(controllerOption)) {
        const QString source =
            parser.isSet(missionOption) ? parser.value(missionOption) : QStringLiteral("the default mission");
        if (Status overridden = overrideController(request.mission, parser.value(controllerOption), source);
            !overridden)
            return overridden.error();
    }
    if (parser.isSet(seedOption)) {
        bool ok = false;
        request.options.seed = parser.value(seedOption).toULongLong(&ok);
        if (!ok)
            return makeError(QStringLiteral("--seed"),
                             QStringLiteral("expected a whole number >= 0, got \"%1\"").arg(parser.value(seedOption)));
    }
    Result<QString> db = runStoreToRecordInto(parser.value(dbOption));
    if (!db)
        return db.error();
    request.options.databasePath = db.value();
    return request;
}

} // namespace

int runSimulate(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Flies a mission on the simulated swarm with the controller engine, records the run in the "
                       "run store, and prints the final states and the run's formation metrics (docs/metrics.md). "
                       "Exit code 0 when the run finished (the mission's script played to its end and every drone "
                       "landed), 1 when it flew but did not finish (the run is stored aborted, with the reason), "
                       "2 when nothing flew or on bad input. In real time, Ctrl-C lands every drone; a second Ctrl-C "
                       "stops the motors. "
                       "The engine's events are in the run store (events table); QT_LOGGING_RULES=\"swarm.*=true\" "
                       "also prints them."));
    const QCommandLineOption help = parser.addHelpOption();
    const QCommandLineOption missionOption(QStringLiteral("mission"),
                                           QStringLiteral("Mission file (docs/missions.md). Default: the built-in "
                                                          "default mission (resources/missions/default.json)."),
                                           QStringLiteral("FILE"));
    const QCommandLineOption dbOption(
        QStringLiteral("db"),
        QStringLiteral("Run store file to record into, created (with its folder) if missing. Default: %1 (shared with "
                       "the GUI; $XDG_DATA_HOME moves it).")
            .arg(defaultRunStorePath()),
        QStringLiteral("FILE"), defaultRunStorePath());
    const QCommandLineOption realTimeOption(
        QStringLiteral("realtime"), QStringLiteral("Pace the flight with the wall clock (the engine's own thread)."));
    const QCommandLineOption seedOption(QStringLiteral("seed"),
                                        QStringLiteral("Simulation seed; default: the mission's (simulation.seed)."),
                                        QStringLiteral("N"));
    const QCommandLineOption controllerOption(
        QStringLiteral("controller"),
        QStringLiteral("Formation controller to fly instead of the mission's controller.kind: %1 (docs/controller.md).")
            .arg(mission::controllerKindNames().join(QStringLiteral(", "))),
        QStringLiteral("KIND"));
    const QCommandLineOption jsonOption(
        QStringLiteral("json"),
        QStringLiteral("Print one JSON object {\"session\", \"metrics\", \"db\"}; no progress bar."));
    const QCommandLineOption noPacketsOption(QStringLiteral("no-packets"),
                                             QStringLiteral("Do not record the radio packets (a smaller run store)."));
    parser.addOptions(
        {missionOption, dbOption, realTimeOption, seedOption, controllerOption, jsonOption, noPacketsOption});
    if (auto exit = parseArguments(parser, help, arguments))
        return *exit;

    Result<SimulateRequest> request = readRequest(parser, missionOption, dbOption, seedOption, controllerOption);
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

    const double nominalPeriod = session->engine().settings().controlPeriod;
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

    FlightOutput output;
    output.databasePath = options.databasePath;
    output.nominalPeriod = nominalPeriod;
    output.json = json;
    output.headline = headline(mission, result, seed, options.realTime);
    QTextStream out(stdout), err(stderr);
    return reportFlight(mission, result, output, out, err);
}

} // namespace swarm::cli

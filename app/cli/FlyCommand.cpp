// swarmstation-cli fly: a mission flown by the engine on real Crazyflies (session::HardwareSession:
// the mission's Crazyradios and a Motive server) or, with --simulate, on the simulated world in
// real time (session::SimulatedSession), through the same steps: connect, pre-flight checklist,
// the operator's authorisation (session::TakeOffGate), the mission script, the run store, the
// metrics (docs/engine.md, "Pre-flight and authorisation"; docs/missions.md).

#include "FlyCommand.h"

#include "CliSupport.h"
#include "FlightReport.h"
#include "Interrupts.h"
#include "NatNetArguments.h"
#include "OperatorConsole.h"
#include "PreflightChecklist.h"
#include "RunStoreArguments.h"

#include "engine/EngineSnapshot.h"
#include "session/HardwareSession.h"
#include "session/SimulatedSession.h"

#include <QJsonObject>
#include <QLoggingCategory>

#include <memory>
#include <optional>

namespace swarm::cli {

namespace {

struct FlyRequest
{
    mission::Mission mission;
    QString databasePath;
    std::optional<mocap::NatNetSettings> motive; ///< nothing: --simulate
    bool yes = false;
    bool json = false;
};

Result<FlyRequest> readRequest(const QCommandLineParser &parser)
{
    FlyRequest r;
    if (!parser.isSet(QStringLiteral("mission")))
        return makeError(QStringLiteral("--mission"),
                         QStringLiteral("missing; give the mission file to fly (docs/missions.md)"));
    Result<mission::Mission> loaded = mission::Mission::fromJsonFile(parser.value(QStringLiteral("mission")));
    if (!loaded)
        return loaded.error();
    r.mission = std::move(loaded).value();
    Result<QString> db = runStoreToRecordInto(parser.value(QStringLiteral("db")));
    if (!db)
        return db.error();
    r.databasePath = db.value();
    if (parser.isSet(QStringLiteral("simulate"))) {
        if (parser.isSet(QStringLiteral("server")))
            return makeError(QStringLiteral("--simulate/--server"), QStringLiteral("give one of them, not both"));
    } else {
        Result<mocap::NatNetSettings> motive = readNatNetSettings(parser);
        if (!motive)
            return motive.error();
        r.motive = motive.value();
    }
    r.yes = parser.isSet(QStringLiteral("yes"));
    r.json = parser.isSet(QStringLiteral("json"));
    return r;
}

Result<std::unique_ptr<session::FlightSession>> openSession(const FlyRequest &r,
                                                            std::shared_ptr<session::TakeOffGate> gate,
                                                            const FlyEnvironment &environment)
{
    if (!r.motive) {
        session::SessionOptions options;
        options.databasePath = r.databasePath;
        options.realTime = true; // flown as the hardware is: the operator answers while it waits
        options.takeOffGate = std::move(gate);
        auto created = session::SimulatedSession::create(r.mission, options);
        if (!created)
            return created.error();
        return std::unique_ptr<session::FlightSession>(std::move(created).value());
    }
    session::HardwareOptions options;
    options.databasePath = r.databasePath;
    options.mocap = *r.motive;
    options.transports = environment.transports;
    options.takeOffGate = std::move(gate);
    auto created = session::HardwareSession::create(r.mission, options);
    if (!created)
        return created.error();
    return std::unique_ptr<session::FlightSession>(std::move(created).value());
}

QStringList headline(const FlyRequest &r, const session::SessionResult &result)
{
    const QString where = r.motive
        ? QStringLiteral("Crazyradios and Motive at %1:%2").arg(r.motive->serverAddress).arg(r.motive->commandPort)
        : QStringLiteral("the simulated world in real time, seed %1").arg(r.mission.simulation.seed);
    return {QStringLiteral("Mission \"%1\": %2 drones, %3").arg(r.mission.name).arg(r.mission.drones.size()).arg(where),
            QStringLiteral("Flew %1 s of run time in %2 s of wall time; %3 records written, %4 dropped")
                .arg(result.runSeconds, 0, 'f', 2)
                .arg(result.wallSeconds, 0, 'f', 2)
                .arg(result.storeStats.written)
                .arg(result.storeStats.dropped)};
}

/// What the hardware itself says when the swarm stayed on the ground: the engine's refusals
/// name each drone's failed check ("radio: 87 % of packets acked"), not that the dongle behind
/// them is gone or that Motive went quiet; this names the dongle with its last USB error and
/// the server with the age of its last frame. Empty when nothing is wrong with them.
QString hardwareTrouble(session::HardwareSession &hardware, const FlyRequest &r)
{
    QStringList trouble;
    radio::CrazyradioLink &radio = hardware.radio();
    for (std::size_t d = 0; d < radio.dongleCount(); ++d) {
        const int dongle = static_cast<int>(d);
        if (const std::uint64_t errors = radio.usbErrors(dongle); errors > 0)
            trouble << QStringLiteral("dongle %1: %2 USB transfers failed, the last: %3")
                           .arg(dongle)
                           .arg(errors)
                           .arg(radio.lastUsbError(dongle));
    }
    const mocap::NatNetStatistics motive = hardware.mocap().statistics();
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - hardware.epoch()).count();
    const QString server = QStringLiteral("Motive at %1:%2").arg(r.motive->serverAddress).arg(r.motive->commandPort);
    if (motive.framesReceived == 0)
        trouble << QStringLiteral("%1: no frame received").arg(server);
    else if (now - motive.lastArrival > hardware.engine().settings().safety.mocapTimeout)
        trouble << QStringLiteral("%1: no frame for %2 s (after %3 frames)")
                       .arg(server)
                       .arg(now - motive.lastArrival, 0, 'f', 2)
                       .arg(motive.framesReceived);
    return trouble.join(QStringLiteral("; "));
}

} // namespace

int runFly(const QStringList &arguments)
{
    return runFly(arguments, FlyEnvironment{});
}

int runFly(const QStringList &arguments, const FlyEnvironment &environment)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Flies a mission: connects the mission's Crazyradios and the Motive server (or, with --simulate, the simulated "
        "world in real time), prints every drone's pre-flight checklist, asks to authorise the drones that passed "
        "(--yes: without asking), flies the mission with them (the others stay on the ground, if preflight.minDrones "
        "allows), records the run in the run store and prints its formation metrics (docs/metrics.md). Ctrl-C lands "
        "every drone; a second Ctrl-C stops the motors. Exit code 0 when the run finished, 1 when it flew but did not "
        "finish, 2 when nothing took off (the failed checks are named) or on bad input."));
    const QCommandLineOption help = parser.addHelpOption();
    parser.addOptions({
        {QStringLiteral("mission"),
         QStringLiteral("Mission file (docs/missions.md): the drones, their URIs and rigid bodies."),
         QStringLiteral("FILE")},
        {QStringLiteral("db"),
         QStringLiteral("Run store file to record into, created (with its folder) if missing. Default: %1.")
             .arg(defaultRunStorePath()),
         QStringLiteral("FILE"), defaultRunStorePath()},
        {QStringLiteral("yes"),
         QStringLiteral("Authorise the drones that passed the pre-flight check without asking.")},
        {QStringLiteral("json"),
         QStringLiteral("Print one JSON object {\"preflight\", \"session\", \"metrics\", \"db\"}; the checklist and "
                        "notices go to stderr.")},
        {QStringLiteral("simulate"),
         QStringLiteral("Fly the simulated world of the mission instead of the hardware (no --server).")},
    });
    parser.addOptions(natNetOptions());
    if (auto exit = parseArguments(parser, help, arguments))
        return *exit;
    QTextStream out(environment.out), err(environment.err);
    Result<FlyRequest> request = readRequest(parser);
    if (!request) {
        err << "swarmstation-cli: " << request.error().toString() << '\n';
        return kExitFailure;
    }
    const FlyRequest &r = request.value();

    // The engine's events go into the run store; on the terminal they would bury the checklist.
    QLoggingCategory::setFilterRules(QStringLiteral("swarm.*.debug=false\nswarm.*.info=false"));
    const auto gate = std::make_shared<session::TakeOffGate>();
    auto created = openSession(r, gate, environment);
    if (!created) {
        err << "swarmstation-cli: " << created.error().toString() << '\n';
        return kExitFailure;
    }
    std::unique_ptr<session::FlightSession> session = std::move(created).value();
    engine::SnapshotPublisher publisher(session->engine().droneCount());
    session->engine().addObserver(&publisher);
    const double nominalPeriod = session->engine().settings().controlPeriod;

    QTextStream &talk = r.json ? err : out;
    std::optional<OperatorConsole> console;
    session::SessionResult result;
    {
        const InterruptGuard guard;
        console.emplace(*session, *gate, publisher, r.mission, talk, environment.input, r.yes);
        session->start(true);
        console->run();
        // The link and the client still run until finish(): what they saw is still there.
        if (auto *hardware = dynamic_cast<session::HardwareSession *>(session.get());
            hardware && !console->refusal().isEmpty())
            console->addTrouble(hardwareTrouble(*hardware, r));
        result = session->finish();
    }
    session.reset(); // closes the store: every record is in the file before it is read back

    FlightOutput output;
    output.databasePath = r.databasePath;
    output.nominalPeriod = nominalPeriod;
    output.json = r.json;
    output.headline = headline(r, result);
    output.extra.insert(QStringLiteral("preflight"), checklistJson(r.mission, console->checks()));
    output.reason = console->refusal();
    return reportFlight(r.mission, result, output, out, err);
}

} // namespace swarm::cli

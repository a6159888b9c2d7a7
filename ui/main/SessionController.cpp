#include "main/SessionController.h"

#include "main/UiLogging.h"
#include "session/EngineConfiguration.h"
#include "session/HardwareSession.h"
#include "session/RunStoreLocation.h"
#include "session/SimulatedSession.h"

#include <QDir>
#include <QFileInfo>

namespace swarm::ui {

namespace {

/// 30 Hz: fast enough for a smooth table and strip, far below the engine's 100 Hz (docs/architecture.md,
/// Threads: the GUI reads snapshots at 30-60 Hz).
constexpr int kPollIntervalMs = 33;

} // namespace

SessionController::SessionController(SessionControllerOptions options, QObject *parent)
    : QObject(parent), m_options(std::move(options))
{
    m_pollTimer.setInterval(kPollIntervalMs);
    connect(&m_pollTimer, &QTimer::timeout, this, &SessionController::poll);
}

SessionController::~SessionController()
{
    finishCurrent();
}

QString SessionController::defaultDatabasePath()
{
    return session::defaultRunStorePath();
}

QString SessionController::databasePath() const
{
    if (!m_options.recording)
        return {};
    return m_options.databasePath.isEmpty() ? defaultDatabasePath() : m_options.databasePath;
}

bool SessionController::running() const
{
    return m_session && m_session->running();
}

Status SessionController::start(const mission::Mission &mission)
{
    session::SessionOptions options;
    options.realTime = true;
    options.seed = m_options.seed;
    options.databasePath = databasePath();
    Status started = launch(mission, [&]() -> Result<std::unique_ptr<session::FlightSession>> {
        Result<std::unique_ptr<session::SimulatedSession>> created = session::SimulatedSession::create(mission, options);
        if (!created)
            return created.error();
        return std::unique_ptr<session::FlightSession>(std::move(created).value());
    });
    if (started)
        m_backend = SessionBackend::Simulation;
    return started;
}

Status SessionController::startHardware(const mission::Mission &mission, const mocap::NatNetSettings &mocap)
{
    session::HardwareOptions options;
    options.databasePath = databasePath();
    options.mocap = mocap;
    Status started = launch(mission, [&]() -> Result<std::unique_ptr<session::FlightSession>> {
        Result<std::unique_ptr<session::HardwareSession>> created = session::HardwareSession::create(mission, options);
        if (!created)
            return created.error();
        return std::unique_ptr<session::FlightSession>(std::move(created).value());
    });
    if (started) {
        m_backend = SessionBackend::Hardware;
        m_hardwareMocap = mocap;
    }
    return started;
}

Status SessionController::launch(const mission::Mission &mission,
    const std::function<Result<std::unique_ptr<session::FlightSession>>()> &create)
{
    const QString store = databasePath();
    if (!store.isEmpty() && !QDir().mkpath(QFileInfo(store).absolutePath()))
        return makeError(store, QStringLiteral("cannot create the run store's folder"));
    // Validate before the old session goes, so a bad mission leaves the operator with the swarm
    // they had.
    if (Status valid = mission.validate(mission.name); !valid)
        return valid;
    finishCurrent();
    Result<std::unique_ptr<session::FlightSession>> created = create();
    if (!created)
        return created.error();
    m_mission = mission;
    m_formation = mission.formation;
    m_session = std::move(created).value();
    m_publisher = std::make_unique<engine::SnapshotPublisher>(m_session->engine().droneCount());
    m_session->engine().addObserver(m_publisher.get());
    if (m_options.beforeStart)
        m_options.beforeStart(*m_session);
    m_snapshot = engine::EngineSnapshot{};
    m_events.clear();
    m_session->start(m_options.playScript);
    m_runId = m_session->runId();
    m_pollTimer.start();
    qCInfo(lcUi) << "session started:" << mission.name << m_session->engine().droneCount() << "drones, recording to"
                 << (store.isEmpty() ? QStringLiteral("nothing") : store);
    emit sessionStarted();
    emit formationChanged(m_formation);
    poll();
    return Done{};
}

Status SessionController::restart()
{
    return m_backend == SessionBackend::Hardware ? startHardware(m_mission, m_hardwareMocap) : start(m_mission);
}

void SessionController::stop()
{
    finishCurrent();
}

void SessionController::finishCurrent()
{
    if (!m_session)
        return;
    m_pollTimer.stop();
    session::SessionResult result = m_session->finish();
    m_runId = result.runId;
    poll(); // the events of the last ticks
    if (m_session->running()) {
        // EngineRunner::stop() timed out and detached the engine thread, which still uses the
        // session and the publisher: keep both alive rather than free them under it.
        qCWarning(lcUi) << "the engine thread did not stop in time; its session is left to the process";
        (void)m_session.release();
        (void)m_publisher.release();
    }
    m_session.reset();
    m_publisher.reset();
    emit sessionStopped(result);
}

Status SessionController::flushRecording(std::chrono::milliseconds timeout)
{
    if (!m_session || databasePath().isEmpty())
        return makeError(QStringLiteral("run store"), QStringLiteral("this session records nothing"));
    return m_session->store().flush(timeout);
}

void SessionController::poll()
{
    if (!m_publisher)
        return;
    if (m_publisher->read(m_snapshot))
        emit snapshotUpdated(m_snapshot);
    m_events.clear();
    m_publisher->takeEvents(m_events);
    if (!m_events.empty())
        emit eventsArrived(m_events);
}

void SessionController::push(engine::EngineCommand command)
{
    if (!m_session) {
        qCWarning(lcUi) << "no session: command" << engine::commandName(command) << "dropped";
        return;
    }
    m_session->engine().commands().push(std::move(command));
}

void SessionController::connectSwarm(const engine::DroneSelection &drones)
{
    push(engine::ConnectCommand{drones});
}

void SessionController::disconnectSwarm(const engine::DroneSelection &drones)
{
    push(engine::DisconnectCommand{drones});
}

void SessionController::takeOff(const engine::DroneSelection &drones, double height)
{
    push(engine::TakeOffCommand{drones, height});
}

void SessionController::goToFormation()
{
    push(engine::GoToFormationCommand{});
}

void SessionController::move(const engine::MoveFormationCommand &move)
{
    push(move);
}

void SessionController::changeFormation(const formation::FormationSpec &formation)
{
    m_formation = formation;
    push(engine::ChangeFormationCommand{formation});
    emit formationChanged(m_formation);
}

Status SessionController::applyController(const mission::ControllerSettings &controller, formation::Taxonomy taxonomy)
{
    // The same checks as a mission file with these settings, before anything reaches the engine.
    mission::Mission next = m_mission;
    next.controller = controller;
    next.formation = m_formation;
    next.formation.taxonomy = taxonomy;
    if (Status valid = next.validate(QStringLiteral("controller settings")); !valid)
        return valid;
    m_mission.controller = controller; // a restart flies them too
    push(engine::SetControllerCommand{session::formationLoopSettingsFor(controller)});
    if (taxonomy != m_formation.taxonomy)
        changeFormation(next.formation);
    return Done{};
}

void SessionController::authorise(const engine::DroneSelection &drones)
{
    push(engine::AuthoriseCommand{drones});
}

void SessionController::arm(const engine::DroneSelection &drones, bool arm)
{
    push(engine::ArmCommand{drones, arm});
}

void SessionController::hold(const engine::DroneSelection &drones)
{
    push(engine::HoldCommand{drones});
}

void SessionController::stopMotors(const engine::DroneSelection &drones)
{
    push(engine::StopCommand{drones});
}

void SessionController::restartDrones(const engine::DroneSelection &drones)
{
    push(engine::RestartCommand{drones});
}

void SessionController::land(const engine::DroneSelection &drones)
{
    push(engine::LandCommand{drones});
}

void SessionController::emergencyStop(const engine::DroneSelection &drones)
{
    if (!m_session)
        return;
    if (drones.empty())
        m_session->engine().requestEmergencyStop();
    push(engine::EmergencyStopCommand{drones});
}

} // namespace swarm::ui

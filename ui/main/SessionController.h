#pragma once

#include "engine/EngineCommand.h"
#include "engine/EngineSnapshot.h"
#include "mission/Mission.h"
#include "mocap/NatNetSettings.h"
#include "session/FlightSession.h"
#include "util/Result.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace swarm::ui {

/// What flies the session: the simulated swarm, or Crazyflies over Crazyradios under Motive.
enum class SessionBackend { Simulation, Hardware };

/// How the GUI's session is set up.
struct SessionControllerOptions
{
    /// Run store file; defaultDatabasePath() when empty. recording = false records nothing.
    QString databasePath;
    bool recording = true;
    /// Play the mission's script (connect, take off, ...) instead of waiting for the operator.
    bool playScript = false;
    std::optional<std::uint64_t> seed; ///< overrides the mission's simulation seed
    /// Called with each new session before its engine thread starts, the only moment observers
    /// may be added to its engine (FlightSession): e.g. a view of the simulated world's truth.
    std::function<void(session::FlightSession &)> beforeStart;
};

/**
 * The GUI's side of one flight session: a session::FlightSession of a mission on real time, the
 * simulated swarm (SimulatedSession) or the hardware (HardwareSession), read by a 30 Hz timer on
 * the GUI thread (docs/architecture.md, Threads). The engine never waits on the GUI: the
 * snapshot is copied out of the SnapshotPublisher, commands go through the engine's queue, and
 * the emergency stop additionally sets the engine's atomic flag. The only blocking call is the
 * bounded finish() at restart() and stop().
 */
class SessionController : public QObject
{
    Q_OBJECT

public:
    explicit SessionController(SessionControllerOptions options = {}, QObject *parent = nullptr);
    ~SessionController() override;

    /// The run store shared with the CLI (session::defaultRunStorePath, e.g.
    /// ~/.local/share/swarmstation/runs.db).
    static QString defaultDatabasePath();

    /// Finishes the current session (if any) and starts one of `mission`. A mission that does not
    /// validate leaves the previous session running; the error names the file and field. If the
    /// new session cannot be set up after that (the run store cannot be opened), none runs.
    Status start(const mission::Mission &mission);
    /// The same on hardware (session::HardwareSession): the mission's radio URIs over the
    /// Crazyradios, motion capture from the Motive server. An error (no dongle, no server) names
    /// what is missing; the previous session has then already ended, none runs.
    Status startHardware(const mission::Mission &mission, const mocap::NatNetSettings &mocap);
    SessionBackend backend() const { return m_backend; }
    /// New controller settings and formation taxonomy, validated like a mission file: from the
    /// next go-to-formation, or live while the formation flies (engine::SetControllerCommand; a
    /// new taxonomy is a change of formation). The session's mission keeps them for a restart.
    Status applyController(const mission::ControllerSettings &controller, formation::Taxonomy taxonomy);
    /// Finishes the session and starts a fresh one of the same mission and backend (new run).
    Status restart();
    /// Finishes the session (bounded); the window then shows the last snapshot, frozen.
    void stop();

    bool running() const;
    const mission::Mission &mission() const { return m_mission; }
    const SessionControllerOptions &options() const { return m_options; }
    /// Where this session records, empty when not recording.
    QString databasePath() const;
    qint64 runId() const { return m_runId; }
    /// The formation go-to-formation flies (the mission's, or the last change of formation).
    const formation::FormationSpec &formation() const { return m_formation; }
    const engine::EngineSnapshot &snapshot() const { return m_snapshot; }
    /// Waits (at most `timeout`, the logger thread's, never the engine's) until what the session
    /// recorded so far is in the run store, so a reader sees it: the metrics at a sortie's end.
    Status flushRecording(std::chrono::milliseconds timeout);

public slots:
    void connectSwarm(const engine::DroneSelection &drones = {});
    /// Closes the links of the drones on the ground (engine::DisconnectCommand).
    void disconnectSwarm(const engine::DroneSelection &drones = {});
    void takeOff(const engine::DroneSelection &drones, double height);
    void goToFormation();
    void move(const engine::MoveFormationCommand &move);
    void changeFormation(const formation::FormationSpec &formation);
    /// Runs the pre-flight check of these drones on the ground and authorises those that pass.
    void authorise(const engine::DroneSelection &drones);
    /// Arms (or disarms) these drones on the ground; the firmware answers with
    /// supervisor.armed / supervisor.disarmed / supervisor.arming_refused.
    void arm(const engine::DroneSelection &drones, bool arm);
    /// The abort levels (docs/gui.md): hold where they are, land, motors off (not locked).
    void hold(const engine::DroneSelection &drones = {});
    void land(const engine::DroneSelection &drones = {});
    void stopMotors(const engine::DroneSelection &drones = {});
    /// Reboots these drones over the radio (clears a locked supervisor); the engine reconnects
    /// them by itself.
    void restartDrones(const engine::DroneSelection &drones);
    /// Every drone (empty selection): the engine's atomic flag, then the queued command as well,
    /// so the stop is in the run's event log even if the flag is seen first.
    void emergencyStop(const engine::DroneSelection &drones = {});

signals:
    /// A new session runs (new mission, new run id, maybe another number of drones).
    void sessionStarted();
    /// The session finished; the engine no longer ticks.
    void sessionStopped(const swarm::session::SessionResult &result);
    /// The formation go-to-formation flies changed: a new session, or a change of formation.
    void formationChanged(const swarm::formation::FormationSpec &formation);
    void snapshotUpdated(const swarm::engine::EngineSnapshot &snapshot);
    void eventsArrived(const std::vector<swarm::engine::EngineEvent> &events);

private:
    void poll();
    void push(engine::EngineCommand command);
    void finishCurrent();
    /// Replaces the session by the one `create` builds (after the current one has finished).
    Status launch(const mission::Mission &mission, const std::function<Result<std::unique_ptr<session::FlightSession>>()> &create);

    SessionControllerOptions m_options;
    mission::Mission m_mission;
    formation::FormationSpec m_formation;
    // Declared before the session: destroyed after it, since the engine thread writes into it.
    std::unique_ptr<engine::SnapshotPublisher> m_publisher;
    std::unique_ptr<session::FlightSession> m_session;
    SessionBackend m_backend = SessionBackend::Simulation;
    mocap::NatNetSettings m_hardwareMocap; ///< of the last hardware start, for restart()
    engine::EngineSnapshot m_snapshot;
    std::vector<engine::EngineEvent> m_events;
    QTimer m_pollTimer;
    qint64 m_runId = 0;
};

} // namespace swarm::ui

#pragma once

#include "engine/EngineRunner.h"
#include "log/RunStore.h"
#include "mission/Mission.h"
#include "session/FlightSession.h"
#include "session/MissionScript.h"
#include "session/RecordedRun.h"
#include "session/SessionResult.h"
#include "session/TakeOffGate.h"
#include "sim/SimulatedWorld.h"

#include <chrono>
#include <functional>
#include <memory>

namespace swarm::session {

struct SessionOptions
{
    QString databasePath;         ///< run store file; empty: nothing is recorded
    /// An open run store to record into instead of opening databasePath (RecordedRun::shareStore).
    std::shared_ptr<log::RunStore> store;
    bool realTime = false;        ///< pace the simulation with the wall clock (engine thread)
    std::optional<std::uint64_t> seed; ///< overrides the mission's simulation seed
    std::optional<engine::SafetySettings> safety; ///< overrides the mission's safety rules
    /// Fault drill: the formation controller rejects this many steps from `rejectAt` on.
    int injectedRejections = 0;
    double rejectAt = 0.0;
    bool recordPackets = true;
    /// The operator authorises the take-off through this gate (MissionScript); none: the script
    /// takes off every drone by itself.
    std::shared_ptr<TakeOffGate> takeOffGate;
};

/**
 * A mission flown on the simulated world: the world of the mission's drones, simulation
 * settings and scheduled faults; the engine on the world's radio and mocap; the mission script;
 * and the run store recording it all. The same engine drives hardware (HardwareSession) on a
 * real RadioLink and MocapSource; nothing in it branches on simulation.
 */
class SimulatedSession final : public FlightSession
{
public:
    static Result<std::unique_ptr<SimulatedSession>> create(const mission::Mission &mission, const SessionOptions &options);
    ~SimulatedSession() override;

    /// Flies the whole mission (blocking). progress(fraction) is called about every simulated
    /// tenth of a second from the calling (virtual time) or engine (real time) thread.
    SessionResult run(const std::function<void(double)> &progress = {});

    /// Interactive use (the GUI): starts the engine thread on real time and returns. With
    /// `playScript` the mission's phases run as in run(); without, the swarm waits for commands
    /// (engine().commands()). Add observers before starting.
    void start(bool playScript) override;
    bool running() const override { return m_runner && m_runner->running(); }
    /// Stops the engine thread (bounded), finishes the run in the store and reports.
    SessionResult finish() override;
    /// The operator cut the mission short (Ctrl-C): the run is stored aborted, with `reason` as
    /// its last event, however the script ends. From the thread that ticks the engine (run()'s
    /// progress callback) or before finish().
    void markAborted(const QString &reason) override { m_abortReason = reason; }

    engine::SwarmEngine &engine() override { return *m_engine; }
    sim::SimulatedWorld &world() { return *m_world; }
    log::RunStore &store() override { return m_record.store(); }
    qint64 runId() const override { return m_record.runId(); }

private:
    SimulatedSession(const mission::Mission &mission, const SessionOptions &options);
    bool afterTick(double t, const std::function<void(double)> &progress);

    mission::Mission m_mission;
    SessionOptions m_options;
    std::unique_ptr<sim::SimulatedWorld> m_world;
    std::unique_ptr<engine::SwarmEngine> m_engine;
    std::unique_ptr<engine::EngineRunner> m_runner;
    RecordedRun m_record;
    MissionScript m_script;
    bool m_rejectionsInjected = false;
    double m_lastProgress = -1.0;
    bool m_playScript = true;
    QString m_abortReason; ///< set by markAborted()
    std::chrono::steady_clock::time_point m_started;
};

} // namespace swarm::session

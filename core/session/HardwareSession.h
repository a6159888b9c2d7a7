#pragma once

#include "engine/EngineRunner.h"
#include "mission/Mission.h"
#include "mocap/NatNetClient.h"
#include "radio/CrazyradioLink.h"
#include "session/FlightSession.h"
#include "session/HardwareOptions.h"
#include "session/MissionScript.h"
#include "session/RecordedRun.h"

#include <chrono>
#include <memory>

namespace swarm::session {

/**
 * A mission flown on real Crazyflies: the engine on a CrazyradioLink (one radio thread per
 * dongle) and a NatNetClient (Motive), the mission script, and the run store (backend
 * "hardware"). Real time only: the world moves by itself, so the runner's catch-up is empty and
 * there is no virtual-time run().
 *
 * One clock: the session fixes a steady-clock epoch before it opens the link and the client and
 * hands both one SteadyClock from it (util/Clock.h); radio replies, mocap arrivals and engine
 * ticks are all seconds since that epoch
 * (EngineRunner::startRealTime with the epoch), so the safety supervisor's mocap age and the
 * logged latencies subtract times of one clock.
 */
class HardwareSession final : public FlightSession
{
public:
    /// Validates the mission (a mission with scheduled faults is refused: they exist only in the
    /// simulated world), opens the dongles and starts the NatNet client. Errors name the URI or
    /// dongle, or the server and port. Nothing is sent to a drone before start().
    static Result<std::unique_ptr<HardwareSession>> create(const mission::Mission &mission, const HardwareOptions &options);
    ~HardwareSession() override;
    HardwareSession(const HardwareSession &) = delete;
    HardwareSession &operator=(const HardwareSession &) = delete;

    void start(bool playScript) override;
    /// Stops the engine thread, then the NatNet client and the radio threads (each bounded),
    /// and ends the run (RecordedRun::conclude: allLanded from the engine's flight states).
    SessionResult finish() override;
    bool running() const override { return m_runner && m_runner->running(); }
    void markAborted(const QString &reason) override { m_abortReason = reason; }

    engine::SwarmEngine &engine() override { return *m_engine; }
    log::RunStore &store() override { return m_record.store(); }
    qint64 runId() const override { return m_record.runId(); }

    radio::CrazyradioLink &radio() { return *m_radio; }
    mocap::NatNetClient &mocap() { return *m_mocap; }
    /// The run clock's zero (steady clock).
    std::chrono::steady_clock::time_point epoch() const { return m_epoch; }

private:
    HardwareSession(const mission::Mission &mission, const HardwareOptions &options);
    static Result<std::unique_ptr<radio::CrazyradioLink>> openRadio(const mission::Mission &mission,
                                                                    const HardwareOptions &options,
                                                                    std::shared_ptr<const Clock> clock);
    void stopAll();

    mission::Mission m_mission;
    HardwareOptions m_options;
    std::chrono::steady_clock::time_point m_epoch;
    // Destroyed in reverse: the runner (engine thread) first, the producers it reads last.
    std::unique_ptr<radio::CrazyradioLink> m_radio;
    std::unique_ptr<mocap::NatNetClient> m_mocap;
    std::unique_ptr<engine::SwarmEngine> m_engine;
    RecordedRun m_record;
    std::unique_ptr<engine::EngineRunner> m_runner;
    MissionScript m_script;
    bool m_playScript = true;
    QString m_abortReason;
    std::chrono::steady_clock::time_point m_started;
};

} // namespace swarm::session

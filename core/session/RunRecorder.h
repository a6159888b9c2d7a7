#pragma once

#include "engine/EngineObserver.h"
#include "log/RunStore.h"

namespace swarm::session {

/// Writes what the engine produces into the run store (docs/run-store.md): one sample per drone
/// per tick, one timing row per tick, every event, telemetry and, if enabled, every radio packet.
/// Runs on the engine thread and never blocks: RunStore::record only queues (a full queue drops
/// and counts, and the drop count becomes a 'log.dropped' event).
class RunRecorder : public engine::EngineObserver
{
public:
    explicit RunRecorder(log::RunStore &store) : m_store(store) {}

    void tickCompleted(const engine::TickTiming &timing, std::span<const engine::DroneSample> drones) override;
    void eventRaised(const engine::EngineEvent &event) override;
    void telemetryReceived(double t, int drone, const engine::DroneTelemetry &telemetry) override;
    void packetExchanged(double t, int drone, bool up, const crtp::Packet &packet) override;

private:
    log::RunStore &m_store;
    log::SampleRecord m_sample;
    log::TimingRecord m_timing;
    const char *m_statusLiteral = nullptr;
    QString m_statusText;
};

} // namespace swarm::session

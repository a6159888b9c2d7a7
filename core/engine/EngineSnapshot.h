#pragma once

#include "engine/EngineObserver.h"

#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace swarm::engine {

/// The latest state of the swarm for a user interface: what the engine produced at its last
/// tick, plus the events since the reader's last look.
struct EngineSnapshot
{
    TickTiming timing;
    std::vector<DroneSample> drones;
    std::vector<DroneTelemetry> telemetry;
    std::vector<DroneReadiness> readiness;
    std::uint64_t sequence = 0; ///< increases with every tick; equal means nothing new
};

/// An EngineObserver that keeps the latest tick for readers on other threads
/// (docs/architecture.md, Threads: the GUI reads snapshots on a timer and never makes the engine
/// wait). The engine side copies into preallocated storage under a mutex held for a few
/// microseconds; readers copy out. Events are kept in a bounded queue (oldest dropped and counted) until taken.
class SnapshotPublisher : public EngineObserver
{
public:
    explicit SnapshotPublisher(std::size_t droneCount, std::size_t maxEvents = 4096);

    /// Copies the latest snapshot into `out` (reusing its storage); false if nothing new since
    /// `out.sequence`.
    bool read(EngineSnapshot &out) const;
    /// Moves the events raised since the last call into `out` (appended).
    void takeEvents(std::vector<EngineEvent> &out);
    std::uint64_t droppedEvents() const;

    void tickCompleted(const TickTiming &timing, std::span<const DroneSample> drones) override;
    void eventRaised(const EngineEvent &event) override;
    void telemetryReceived(double t, int drone, const DroneTelemetry &telemetry) override;
    void packetExchanged(double, int, bool, const crtp::Packet &) override {}
    void readinessUpdated(double t, std::span<const DroneReadiness> drones) override;

private:
    mutable std::mutex m_mutex;
    EngineSnapshot m_latest;
    std::deque<EngineEvent> m_events;
    std::size_t m_maxEvents;
    std::uint64_t m_dropped = 0;
};

} // namespace swarm::engine

#include "engine/EngineSnapshot.h"

#include <algorithm>

namespace swarm::engine {

SnapshotPublisher::SnapshotPublisher(std::size_t droneCount, std::size_t maxEvents) : m_maxEvents(maxEvents)
{
    m_latest.drones.resize(droneCount);
    m_latest.telemetry.resize(droneCount);
    m_latest.readiness.resize(droneCount);
}

bool SnapshotPublisher::read(EngineSnapshot &out) const
{
    const std::lock_guard lock(m_mutex);
    if (out.sequence == m_latest.sequence && out.drones.size() == m_latest.drones.size())
        return false;
    out.timing = m_latest.timing;
    out.drones.assign(m_latest.drones.begin(), m_latest.drones.end());
    out.telemetry.assign(m_latest.telemetry.begin(), m_latest.telemetry.end());
    out.readiness.assign(m_latest.readiness.begin(), m_latest.readiness.end());
    out.sequence = m_latest.sequence;
    return true;
}

void SnapshotPublisher::takeEvents(std::vector<EngineEvent> &out)
{
    const std::lock_guard lock(m_mutex);
    std::move(m_events.begin(), m_events.end(), std::back_inserter(out));
    m_events.clear();
}

std::uint64_t SnapshotPublisher::droppedEvents() const
{
    const std::lock_guard lock(m_mutex);
    return m_dropped;
}

void SnapshotPublisher::tickCompleted(const TickTiming &timing, std::span<const DroneSample> drones)
{
    const std::lock_guard lock(m_mutex);
    m_latest.timing = timing;
    std::copy_n(drones.begin(), std::min(drones.size(), m_latest.drones.size()), m_latest.drones.begin());
    ++m_latest.sequence;
}

void SnapshotPublisher::eventRaised(const EngineEvent &event)
{
    const std::lock_guard lock(m_mutex);
    if (m_events.size() >= m_maxEvents) {
        m_events.pop_front();
        ++m_dropped;
    }
    m_events.push_back(event);
}

void SnapshotPublisher::telemetryReceived(double, int drone, const DroneTelemetry &telemetry)
{
    const std::lock_guard lock(m_mutex);
    if (drone >= 0 && static_cast<std::size_t>(drone) < m_latest.telemetry.size())
        m_latest.telemetry[static_cast<std::size_t>(drone)] = telemetry;
}

void SnapshotPublisher::readinessUpdated(double, std::span<const DroneReadiness> drones)
{
    const std::lock_guard lock(m_mutex);
    std::copy_n(drones.begin(), std::min(drones.size(), m_latest.readiness.size()), m_latest.readiness.begin());
}

} // namespace swarm::engine

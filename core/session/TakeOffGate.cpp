#include "session/TakeOffGate.h"

namespace swarm::session {

void TakeOffGate::post(std::vector<DroneCheck> checks)
{
    {
        const std::lock_guard lock(m_mutex);
        m_checks = std::move(checks);
    }
    m_posted.notify_all();
}

std::optional<engine::DroneSelection> TakeOffGate::answer() const
{
    const std::lock_guard lock(m_mutex);
    return m_answer;
}

std::optional<std::vector<DroneCheck>> TakeOffGate::waitForChecks(std::chrono::milliseconds timeout) const
{
    std::unique_lock lock(m_mutex);
    m_posted.wait_for(lock, timeout, [this] { return m_checks.has_value(); });
    return m_checks;
}

void TakeOffGate::decide(engine::DroneSelection drones)
{
    const std::lock_guard lock(m_mutex);
    m_answer = std::move(drones);
}

} // namespace swarm::session

#include "main/SortieWatch.h"

namespace swarm::ui {

namespace {

bool down(engine::FlightState s)
{
    using S = engine::FlightState;
    // Idle and Connecting: restarted or reconnected after a stop, down all the same.
    return s == S::Landed || s == S::Emergency || s == S::Crashed || s == S::Ready || s == S::Idle || s == S::Connecting;
}

} // namespace

void SortieWatch::reset()
{
    m_flew.clear();
}

void SortieWatch::setSnapshot(const engine::EngineSnapshot &snapshot)
{
    if (m_flew.size() != snapshot.drones.size())
        m_flew.assign(snapshot.drones.size(), false);
    bool anyFlew = false, allDown = true;
    for (std::size_t i = 0; i < snapshot.drones.size(); ++i) {
        const engine::FlightState s = snapshot.drones[i].state;
        if (engine::isAirborne(s))
            m_flew[i] = true;
        if (m_flew[i]) {
            anyFlew = true;
            allDown = allDown && down(s);
        }
    }
    if (!anyFlew || !allDown)
        return;
    std::vector<int> drones;
    for (std::size_t i = 0; i < m_flew.size(); ++i) {
        if (m_flew[i])
            drones.push_back(static_cast<int>(i));
    }
    m_flew.assign(m_flew.size(), false);
    emit sortieEnded(drones, snapshot.timing.t);
}

} // namespace swarm::ui

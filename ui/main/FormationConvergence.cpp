#include "main/FormationConvergence.h"

#include "log/FormationMetrics.h"

namespace swarm::ui {

double FormationConvergence::threshold()
{
    return log::MetricsSettings{}.formationThreshold;
}

void FormationConvergence::reset(std::size_t droneCount)
{
    m_arrived.assign(droneCount, false);
}

std::optional<double> FormationConvergence::error(const engine::DroneSample &drone)
{
    if (!engine::isAirborne(drone.state) || !drone.estimate.valid)
        return std::nullopt;
    return (drone.estimate.position - drone.referencePosition).norm();
}

void FormationConvergence::update(std::span<const engine::DroneSample> drones)
{
    if (drones.size() != m_arrived.size())
        reset(drones.size());
    const double limit = threshold();
    for (std::size_t i = 0; i < drones.size(); ++i) {
        const std::optional<double> e = error(drones[i]);
        if (drones[i].state != engine::FlightState::InFormation || !e)
            m_arrived[i] = false;
        else if (m_arrived[i])
            m_arrived[i] = *e <= limit + kHysteresis;
        else
            m_arrived[i] = *e < limit;
    }
}

} // namespace swarm::ui

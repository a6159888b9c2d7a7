// SwarmEngine: the pre-flight check of the drones on the ground (docs/engine.md, "Pre-flight and authorisation").

#include "engine/SwarmEngine.h"

#include <cmath>
#include <limits>

namespace swarm::engine {

void SwarmEngine::watchGround(double t)
{
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        Drone &d = m_drones[i];
        const FlightState state = d.flight.state();
        const bool onTheGround =
            state == FlightState::Connecting || state == FlightState::Ready || state == FlightState::Landed;
        if (!onTheGround || m_tracker.age(i, t) > SwarmTracker::kFreshPose) {
            if (!onTheGround)
                d.restPoses.clear();
            continue;
        }
        d.restPoses.push(t, m_tracker.estimate(i).position);
    }
}

bool SwarmEngine::trackedLongEnough(std::size_t drone, double t) const
{
    return m_drones[drone].restPoses.spread(t, m_settings.preflight.steadyWindow).second
        >= PreflightCheck::kCoveredShare * m_settings.preflight.steadyWindow;
}

PreflightReport SwarmEngine::preflight(std::size_t drone, double t) const
{
    const Drone &d = m_drones[drone];
    const radio::Telemetry &onboard = d.telemetryClient.telemetry();
    PreflightInput in;
    in.ackRate = m_radio.statistics(static_cast<int>(drone)).ackRate();
    in.lostInARow = m_radio.statistics(static_cast<int>(drone)).consecutiveLost();
    in.firmware = vehicle::toString(m_settings.drones[drone].firmware);
    in.supervisor = d.supervisor;
    in.batteryVoltage = onboard.valid && onboard.batteryVoltageKnown() ? onboard.batteryVoltage : std::numeric_limits<double>::quiet_NaN();
    in.mocapAge = m_tracker.age(drone, t);
    in.position = m_tracker.estimate(drone).position;
    in.yaw = m_tracker.estimate(drone).yaw;
    in.expectedYaw = m_settings.drones[drone].expectedYaw;
    const auto [spread, window] = d.restPoses.spread(t, m_settings.preflight.steadyWindow);
    in.positionSpread = spread;
    in.spreadWindow = window;
    in.nearestDrone = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < m_drones.size(); ++j) {
        if (j != drone && m_tracker.estimate(j).valid)
            in.nearestDrone = std::min(in.nearestDrone, (m_tracker.estimate(j).position - in.position).norm());
    }
    // The radio budget: every drone of the mission on this dongle takes one exchange a period.
    in.dongle = m_radio.dongleOf(static_cast<int>(drone));
    in.dongleDrones = 0;
    for (std::size_t j = 0; j < m_drones.size(); ++j)
        in.dongleDrones += m_radio.dongleOf(static_cast<int>(j)) == in.dongle ? 1 : 0;
    in.exchangeTime = m_radio.exchangeTime(in.dongle);
    in.controlPeriod = m_settings.controlPeriod;
    return m_preflight.check(in);
}

} // namespace swarm::engine

#include "engine/HoverLoop.h"

#include "engine/RpytOutput.h"

#include <cmath>
#include <limits>

namespace swarm::engine {

namespace {
constexpr double kFirstTickPeriod = 0.01; // s, the control period, until two ticks give dt
constexpr double kMaxGap = 0.1; // s between ticks before the loop counts as resumed
}

HoverLoop::HoverLoop(std::vector<int> rigidBodyIds, const vehicle::VehicleParameters &vehicle,
    vehicle::FirmwareVersion firmware)
    : m_tracker(std::move(rigidBodyIds)), m_thrustMap(vehicle, firmware), m_targets(m_tracker.droneCount()),
      m_rollOverride(m_tracker.droneCount(), std::numeric_limits<double>::quiet_NaN()),
      m_controllers(m_tracker.droneCount(), control::HoverPidController(vehicle.mass)),
      m_last(m_tracker.droneCount()), m_unlocked(m_tracker.droneCount(), false)
{
}

void HoverLoop::tick(double t, mocap::MocapSource &mocap, radio::RadioLink &link)
{
    // After a pause (another loop flew the drones) the integrals restart from zero.
    const bool resumed = m_lastTick >= 0.0 && t - m_lastTick > kMaxGap;
    const double dt = m_lastTick < 0.0 || resumed ? kFirstTickPeriod : t - m_lastTick;
    m_lastTick = t;
    if (resumed) {
        for (control::HoverPidController &controller : m_controllers)
            controller.reset();
    }
    m_tracker.refresh(mocap);
    for (std::size_t i = 0; i < m_tracker.droneCount(); ++i) {
        crtp::RpytSetpoint sp; // zero thrust: the first packet unlocks the RPYT thrust lock
        const DroneEstimate &e = m_tracker.estimate(i);
        if (m_unlocked[i] && m_targets[i].motorsOn && e.valid) {
            const Eigen::Vector3d force =
                m_controllers[i].update(e.position, e.velocity, m_targets[i].position, Eigen::Vector3d::Zero(), dt);
            sp = rpytForForce(force, e.yaw, 0.0, kMaxTilt, m_thrustMap);
            if (!std::isnan(m_rollOverride[i]))
                sp.roll = static_cast<float>(m_rollOverride[i]);
        } else {
            m_controllers[i].reset();
        }
        m_unlocked[i] = true;
        m_last[i] = sp;
        link.send(static_cast<int>(i), crtp::encode(crtp::UplinkMessage{sp}));
    }
}

} // namespace swarm::engine

#include "engine/HoverLoop.h"

#include "control/ForceToAttitude.h"

#include <cmath>
#include <limits>

namespace swarm::engine {

namespace {
constexpr double kDefaultPeriod = 0.01;
}

HoverLoop::HoverLoop(std::vector<int> rigidBodyIds, const vehicle::VehicleParameters &vehicle,
    vehicle::FirmwareVersion firmware)
    : m_rigidBodyIds(std::move(rigidBodyIds)), m_thrustMap(vehicle, firmware), m_targets(m_rigidBodyIds.size()),
      m_rollOverride(m_rigidBodyIds.size(), std::numeric_limits<double>::quiet_NaN()),
      m_estimators(m_rigidBodyIds.size()), m_controllers(m_rigidBodyIds.size(), control::HoverPidController(vehicle.mass)),
      m_last(m_rigidBodyIds.size()), m_unlocked(m_rigidBodyIds.size(), false)
{
    m_frame.bodies.reserve(m_rigidBodyIds.size());
}

void HoverLoop::tick(double t, mocap::MocapSource &mocap, radio::RadioLink &link)
{
    const double dt = m_lastTick < 0.0 ? kDefaultPeriod : t - m_lastTick;
    m_lastTick = t;
    if (mocap.takeLatest(m_frame)) {
        for (std::size_t i = 0; i < m_rigidBodyIds.size(); ++i) {
            if (const mocap::RigidBodyPose *body = m_frame.body(m_rigidBodyIds[i]))
                m_estimators[i].update(*body, m_frame.captureTime);
        }
    }
    for (std::size_t i = 0; i < m_rigidBodyIds.size(); ++i) {
        crtp::RpytSetpoint sp; // zero thrust: the first packet unlocks the RPYT thrust lock
        const DroneEstimate &e = m_estimators[i].estimate();
        if (m_unlocked[i] && m_targets[i].motorsOn && e.valid) {
            const Eigen::Vector3d force =
                m_controllers[i].update(e.position, e.velocity, m_targets[i].position, Eigen::Vector3d::Zero(), dt);
            const control::RpytValues v =
                control::toRpyt(control::attitudeForForce(force, e.yaw), 0.0, kMaxTilt, m_thrustMap);
            sp = {v.rollDeg, v.pitchDeg, v.yawRateDegPerS, v.thrust};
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

#include "engine/DronePilot.h"

#include "engine/RpytOutput.h"
#include "vehicle/StandardGravity.h"

#include <algorithm>
#include <cmath>

namespace swarm::engine {

namespace {
constexpr double kTouchdownHeight = 0.03; ///< m above the floor: the legs are down
constexpr double kTouchdownHold = 0.3;    ///< s on the floor before the motors stop
} // namespace

DronePilot::DronePilot(const vehicle::VehicleParameters &vehicle, vehicle::FirmwareVersion firmware, double maxTilt)
    : m_thrustMap(vehicle, firmware), m_controller(vehicle.mass), m_mass(vehicle.mass), m_maxTilt(maxTilt)
{
}

void DronePilot::off()
{
    m_mode = Mode::Off;
    m_targetVelocity.setZero();
    m_controller.reset();
}

void DronePilot::climb(const DroneEstimate &from, double height, double speed, double t)
{
    m_mode = Mode::Climb;
    m_target = from.position;
    m_rampStart = t;
    m_rampFrom = from.position.z();
    m_rampTo = from.position.z() + height;
    m_rampSpeed = speed;
    m_controller.reset();
}

void DronePilot::hold(const Eigen::Vector3d &position)
{
    m_mode = Mode::Hold;
    m_target = position;
    m_targetVelocity.setZero();
}

void DronePilot::descend(const DroneEstimate &from, double speed, double t)
{
    m_mode = Mode::Descend;
    m_target = from.position;
    m_rampStart = t;
    m_rampFrom = from.position.z();
    m_rampTo = 0.0; // the floor of the world frame (design.md: z up from the floor)
    m_rampSpeed = speed;
    m_floorSince = -1.0;
}

void DronePilot::blindDescent(double height, double thrustRatio, double t)
{
    // Level, with thrust * ratio: it accelerates down at (1 - ratio) g and must have reached the
    // floor after sqrt(2 h / a); half a second more for the touchdown.
    const double a = (1.0 - thrustRatio) * vehicle::kStandardGravity;
    m_mode = Mode::BlindDescent;
    m_blindRatio = thrustRatio;
    m_blindUntil = t + std::sqrt(2.0 * std::max(height, 0.0) / std::max(a, 0.1)) + 0.5;
    m_targetVelocity.setZero();
}

double DronePilot::rampPosition(double t) const
{
    const double travelled = m_rampSpeed * std::max(0.0, t - m_rampStart);
    return m_rampTo >= m_rampFrom ? std::min(m_rampTo, m_rampFrom + travelled) : std::max(m_rampTo, m_rampFrom - travelled);
}

bool DronePilot::climbFinished(const DroneEstimate &estimate, double tolerance) const
{
    return m_mode == Mode::Climb && m_target.z() >= m_rampTo && std::abs(estimate.position.z() - m_rampTo) < tolerance;
}

crtp::RpytSetpoint DronePilot::update(double t, double dt, const DroneEstimate &estimate)
{
    switch (m_mode) {
    case Mode::Off:
        return {};
    case Mode::BlindDescent:
        if (t >= m_blindUntil) {
            off();
            return {};
        }
        return rpytForForce(Eigen::Vector3d(0.0, 0.0, m_blindRatio * m_mass * vehicle::kStandardGravity), estimate.yaw, 0.0, m_maxTilt, m_thrustMap);
    case Mode::Climb:
    case Mode::Descend: {
        const double z = rampPosition(t);
        const bool ramping = z != m_rampTo;
        m_targetVelocity = Eigen::Vector3d(0.0, 0.0, ramping ? (m_rampTo > m_rampFrom ? m_rampSpeed : -m_rampSpeed) : 0.0);
        m_target.z() = z;
        if (m_mode == Mode::Descend && estimate.position.z() < kTouchdownHeight) {
            if (m_floorSince < 0.0)
                m_floorSince = t;
            if (t - m_floorSince >= kTouchdownHold) {
                off();
                return {};
            }
        }
        break;
    }
    case Mode::Hold:
        break;
    }
    const Eigen::Vector3d force = m_controller.update(estimate.position, estimate.velocity, m_target, m_targetVelocity, dt);
    return rpytForForce(force, estimate.yaw, 0.0, m_maxTilt, m_thrustMap);
}

} // namespace swarm::engine

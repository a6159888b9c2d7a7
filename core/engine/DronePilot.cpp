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
    m_rampTo = 0.0; // the floor of the world frame (docs/architecture.md: z up from the floor)
    m_rampSpeed = speed;
    m_floorSince = -1.0;
}

double DronePilot::nominalHoverForce() const { return m_mass * vehicle::kStandardGravity; }

void DronePilot::blindDescent(const DroneEstimate &from, double hoverForce, double thrustRatio, double t)
{
    m_mode = Mode::BlindDescent;
    m_blind.position = from.position;
    m_blind.velocity = from.velocity;
    m_blind.velocity.z() = std::min(0.0, from.velocity.z()); // a climb at the loss is not flown on
    m_blind.hoverForce = hoverForce;
    m_blind.ratio = thrustRatio;
    m_blind.deadline = t + kBlindDescentMaxTime;
    m_target = from.position;
    m_targetVelocity.setZero();
    m_controller.reset();
}

crtp::RpytSetpoint DronePilot::blindSetpoint(double t, double dt, double yaw)
{
    constexpr double kBrakeTime = 0.5;     // s: the horizontal velocity at the loss decays with this
    constexpr double kMaxBraking = 2.0;    // m/s^2, about 11 degrees of tilt
    BlindDescent &b = m_blind;
    if (b.position.z() <= kTouchdownHeight || t >= b.deadline) {
        off();
        return {};
    }
    // Below the drone's own hover force by the whole margin until the descent is under way, then
    // by a quarter of it: the descent speeds up gently instead of falling (at the first ratio it
    // gains (1 - ratio) g, 0.8 m/s^2 at 0.92).
    const double margin = 1.0 - b.ratio;
    const double ratio = -b.velocity.z() < kBlindDescentSpeed ? b.ratio : 1.0 - 0.25 * margin;
    Eigen::Vector2d braking = -b.velocity.head<2>() / kBrakeTime;
    if (braking.norm() > kMaxBraking)
        braking *= kMaxBraking / braking.norm();
    const double vertical = ratio * b.hoverForce;
    // Dead reckoning on the same model: the hover force balances gravity.
    const double g = vehicle::kStandardGravity;
    const Eigen::Vector3d acceleration(braking.x(), braking.y(), (ratio - 1.0) * g);
    b.velocity += dt * acceleration;
    b.position += dt * b.velocity;
    m_target = b.position;
    m_targetVelocity = b.velocity;
    const Eigen::Vector3d force(braking.x() * vertical / g, braking.y() * vertical / g, vertical);
    return rpytForForce(force, yaw, 0.0, m_maxTilt, m_thrustMap);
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
        return blindSetpoint(t, dt, estimate.yaw);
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

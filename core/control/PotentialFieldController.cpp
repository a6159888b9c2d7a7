#include "control/PotentialFieldController.h"

#include <QtGlobal>

#include <algorithm>
#include <cmath>

namespace swarm::control {

Result<std::unique_ptr<PotentialFieldController>> PotentialFieldController::create(
    int drones, const PotentialFieldSettings &settings, const AccelerationCommand &vehicle, double collisionRadius)
{
    Q_ASSERT(drones >= 1);
    Q_ASSERT(vehicle.mass > 0.0 && vehicle.gravity > 0.0 && vehicle.maxTilt > 0.0);
    Q_ASSERT(std::isfinite(collisionRadius) && collisionRadius > 0.0);
    if (Status valid = settings.validate(); !valid)
        return valid.error();
    return std::unique_ptr<PotentialFieldController>(
        new PotentialFieldController(drones, settings, vehicle, collisionRadius));
}

PotentialFieldController::PotentialFieldController(int drones, const PotentialFieldSettings &settings,
                                                   const AccelerationCommand &vehicle, double collisionRadius)
    : m_drones(drones), m_settings(settings), m_vehicle(vehicle), m_collisionRadius(collisionRadius), m_grid(drones),
      m_positions(static_cast<std::size_t>(drones)), m_desiredVelocity(static_cast<std::size_t>(drones))
{}

double PotentialFieldController::approachSpeed(double distance) const
{
    const PotentialFieldSettings &s = m_settings;
    if (distance <= s.deadZone)
        return 0.0;
    double speed = s.attractionGain * (distance - s.deadZone);
    if (distance > s.linearZone)
        speed += s.quadraticGain * (distance - s.linearZone) * (distance - s.linearZone);
    return std::min(speed, s.maxApproachSpeed);
}

ControllerTick PotentialFieldController::step(double, double, std::span<const ControlledDrone> drones,
                                              std::span<ControlCommand> out)
{
    Q_ASSERT(drones.size() == static_cast<std::size_t>(m_drones) && out.size() == drones.size());
    for (std::size_t i = 0; i < drones.size(); ++i) {
        const ControlledDrone &d = drones[i];
        Q_ASSERT(d.position.allFinite() && d.velocity.allFinite() && d.referencePosition.allFinite()
                 && d.referenceVelocity.allFinite());
        m_positions[i] = d.position;
        const Eigen::Vector3d error = d.referencePosition - d.position;
        const double distance = error.norm();
        m_desiredVelocity[i] = d.referenceVelocity;
        // Inside the dead zone the speed is 0, so the direction (undefined at 0) is never needed.
        if (const double speed = approachSpeed(distance); speed > 0.0)
            m_desiredVelocity[i] += (speed / distance) * error;
    }

    if (m_settings.repulsionGain > 0.0) {
        const double range = m_collisionRadius + m_settings.repulsionMargin;
        m_grid.build(m_positions, range);
        const double perMetre = m_settings.repulsionGain / m_settings.repulsionMargin;
        m_grid.forEachPair([&](int i, int j, double distance) {
            const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
            // Linear in the depth of the intrusion: 0 at the range (continuous), k_r at R_r.
            const Eigen::Vector3d push = (perMetre * (range - distance) / distance) * (m_positions[a] - m_positions[b]);
            m_desiredVelocity[a] += push;
            m_desiredVelocity[b] -= push;
        });
    }

    for (std::size_t i = 0; i < drones.size(); ++i) {
        const ControlledDrone &d = drones[i];
        const Eigen::Vector3d acceleration = m_settings.velocityGain * (m_desiredVelocity[i] - d.velocity);
        out[i] = m_vehicle.command(acceleration, yawRateTowards(d.yaw, d.referenceYaw, m_settings.yawGain));
    }
    return {};
}

} // namespace swarm::control

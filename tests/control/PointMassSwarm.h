#pragma once

// The drones of a formation controller's unit tests as point masses (double integrators) under
// the commanded world force and gravity: the plant the classical controllers of thesis §4.3 are
// designed on. The tests judge this plant's state, never the controller's own quantities.

#include "control/FormationController.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace swarm::control::test {

struct PointMassSwarm
{
    double mass = 0.029;
    double gravity = 9.81;
    std::vector<Eigen::Vector3d> position, velocity;
    std::vector<double> yaw;

    explicit PointMassSwarm(std::vector<Eigen::Vector3d> start)
        : position(std::move(start)), velocity(position.size(), Eigen::Vector3d::Zero()), yaw(position.size(), 0.0)
    {}

    /// Holds the commands for dt (zero-order hold, integrated exactly: constant acceleration).
    void advance(std::span<const ControlCommand> commands, double dt)
    {
        for (std::size_t i = 0; i < position.size(); ++i) {
            const Eigen::Vector3d a = commands[i].force / mass - Eigen::Vector3d(0.0, 0.0, gravity);
            position[i] += velocity[i] * dt + 0.5 * a * dt * dt;
            velocity[i] += a * dt;
            yaw[i] += commands[i].yawRate * dt;
        }
    }

    /// The controller's inputs: the true state and the slot references given.
    void observe(std::span<ControlledDrone> drones, std::span<const Eigen::Vector3d> targets,
                 const Eigen::Vector3d &slotVelocity = Eigen::Vector3d::Zero()) const
    {
        for (std::size_t i = 0; i < position.size(); ++i) {
            drones[i].position = position[i];
            drones[i].velocity = velocity[i];
            drones[i].yaw = yaw[i];
            drones[i].referencePosition = targets[i];
            drones[i].referenceVelocity = slotVelocity;
            drones[i].referenceYaw = 0.0;
        }
    }

    double worstError(std::span<const Eigen::Vector3d> targets) const
    {
        double worst = 0.0;
        for (std::size_t i = 0; i < position.size(); ++i)
            worst = std::max(worst, (position[i] - targets[i]).norm());
        return worst;
    }
};

} // namespace swarm::control::test

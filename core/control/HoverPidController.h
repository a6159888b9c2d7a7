#pragma once

#include <Eigen/Core>

namespace swarm::control {

/// A per-drone PID position controller that outputs the world force to apply (gravity
/// included). The engine's fallback when the formation controller cannot be trusted, and the
/// controller of the headless demo flight until the MPC flies the swarm.
class HoverPidController
{
public:
    struct Gains
    {
        Eigen::Vector3d kp = Eigen::Vector3d(6.0, 6.0, 8.0);   ///< 1/s^2
        Eigen::Vector3d kd = Eigen::Vector3d(4.0, 4.0, 5.0);   ///< 1/s
        Eigen::Vector3d ki = Eigen::Vector3d(1.0, 1.0, 3.0);   ///< 1/s^3
        /// m s, per axis: ki_z x 0.6 = 1.8 m/s^2. A 2017 (raw duty) Crazyflie on a fresh cell makes
        /// ~1 m/s^2 more than the ground's thrust map says (docs/controller.md, "Offset-free
        /// tracking"); 0.3 (0.9 m/s^2) left it 10 cm high.
        double integralLimit = 0.6;
        double integralRadius = 0.2;  ///< m: integrate only this close to the target (no windup at take-off)
    };

    HoverPidController(double mass, const Gains &gains);
    explicit HoverPidController(double mass) : HoverPidController(mass, Gains{}) {}

    /// Force [N] for the state and target over one period dt [s].
    Eigen::Vector3d update(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity,
        const Eigen::Vector3d &targetPosition, const Eigen::Vector3d &targetVelocity, double dt);
    void reset() { m_integral.setZero(); }

private:
    double m_mass;
    Gains m_gains;
    Eigen::Vector3d m_integral = Eigen::Vector3d::Zero();
};

} // namespace swarm::control

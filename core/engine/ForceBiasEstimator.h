#pragma once

#include <Eigen/Core>

namespace swarm::engine {

/// Offset-free tracking for a model-based controller: the formation OCP assumes its force model
/// is exact, so what it is not (battery-compensation lag, 8-bit PWM quantisation, drag, a heavier
/// drone) leaves a steady slot error. A slow integral of that error, near the slot only (no
/// windup while the formation reconfigures), adds the missing force.
class ForceBiasEstimator
{
public:
    /// mass [kg]; gain [1/s^3] per axis; limit [m/s^2] of the correction; radius [m] within which
    /// it integrates.
    ForceBiasEstimator(double mass, const Eigen::Vector3d &gain = Eigen::Vector3d(1.0, 1.0, 3.0),
        double limit = 1.0, double radius = 0.15);

    /// The correction [N] after one period dt with this slot error (reference - position).
    Eigen::Vector3d update(const Eigen::Vector3d &error, double dt);
    void reset() { m_integral.setZero(); }

private:
    double m_mass;
    Eigen::Vector3d m_gain;
    double m_limit;
    double m_radius;
    Eigen::Vector3d m_integral = Eigen::Vector3d::Zero();
};

} // namespace swarm::engine

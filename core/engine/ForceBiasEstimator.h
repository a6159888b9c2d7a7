#pragma once

#include <Eigen/Core>

namespace swarm::engine {

/// Offset-free tracking for a model-based controller: the formation OCP assumes its force model
/// is exact, so what it is not (battery-compensation lag, 8-bit PWM quantisation, drag, a heavier
/// drone, and above all a firmware without battery compensation, whose thrust per command grows
/// with the cell voltage) leaves a steady slot error. A slow integral of that error adds the
/// missing force. It integrates near the slot, or wherever the drone has settled, but not while
/// it is still on its way (no windup while the formation reconfigures).
class ForceBiasEstimator
{
public:
    /// mass [kg]; gain [1/s^3] per axis; limit [m/s^2] of the correction; radius [m] within which
    /// it always integrates; settledSpeed [m/s] and settledRadius [m]: beyond `radius` but within
    /// `settledRadius` it integrates while the drone moves slower than settledSpeed relative to
    /// its reference, i.e. while the error is a steady offset rather than a transient.
    ForceBiasEstimator(double mass, const Eigen::Vector3d &gain = Eigen::Vector3d(1.0, 1.0, 3.0),
        double limit = kDefaultLimit, double radius = 0.15, double settledSpeed = kDefaultSettledSpeed,
        double settledRadius = kDefaultSettledRadius);

    /// The correction [N] after one period dt with this slot error (reference - position) and
    /// velocity error (reference velocity - velocity).
    Eigen::Vector3d update(const Eigen::Vector3d &error, const Eigen::Vector3d &velocityError, double dt);
    void reset() { m_integral.setZero(); }

    /// 2 m/s^2: a 2017 (raw duty) Crazyflie on a fresh cell makes ~10 % more thrust than a map
    /// at 3.5 V says (docs/controller.md, "Offset-free tracking"); twice that leaves headroom for
    /// a heavier drone.
    static constexpr double kDefaultLimit = 2.0;
    static constexpr double kDefaultSettledSpeed = 0.05;
    static constexpr double kDefaultSettledRadius = 0.5;

private:
    double m_mass;
    Eigen::Vector3d m_gain;
    double m_limit;
    double m_radius;
    double m_settledSpeed;
    double m_settledRadius;
    Eigen::Vector3d m_integral = Eigen::Vector3d::Zero();
};

} // namespace swarm::engine

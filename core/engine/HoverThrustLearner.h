#pragma once

#include "engine/DroneStateEstimator.h"
#include "radio/CrtpMessages.h"
#include "vehicle/ThrustMap.h"

#include <optional>

namespace swarm::engine {

/// The vertical force [N] that holds one drone in hover, learned from its own flight: the mean of
/// the collective thrust it was commanded while it held its height. It is what a model cannot
/// know: the drone's true mass and rotors, the force bias the formation controller learned, and
/// the battery sag that firmware without battery compensation (before 2025.09, vehicle/ThrustMap)
/// leaves to the ground side. The blind descent after a mocap loss is flown below this force, so
/// a drone whose nominal hover thrust is too high cannot climb while nobody sees it.
class HoverThrustLearner
{
public:
    /// timeConstant [s] of the running mean; a sample counts when |vz| < steadySpeed [m/s] and the
    /// commanded tilt is below maxTilt [rad].
    explicit HoverThrustLearner(double timeConstant = 1.5, double steadySpeed = 0.1, double maxTilt = 0.25);

    /// One control tick: the setpoint sent and the drone's tracked estimate. Call only while the
    /// drone flies under closed-loop control with a fresh pose (hovering or in formation).
    void observe(const crtp::RpytSetpoint &sent, const DroneEstimate &estimate, const vehicle::ThrustMap &map, double dt);
    /// The learned hover force [N], once at least `minimumTime` seconds of steady flight were seen.
    std::optional<double> hoverForce() const;
    void reset();

    static constexpr double kMinimumTime = 0.5; ///< s of steady flight before the mean is trusted

private:
    double m_timeConstant, m_steadySpeed, m_maxTilt;
    double m_mean = 0.0;
    double m_observed = 0.0; ///< s of steady flight seen
};

} // namespace swarm::engine

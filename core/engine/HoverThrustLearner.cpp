#include "engine/HoverThrustLearner.h"

#include <cmath>
#include <numbers>

namespace swarm::engine {

HoverThrustLearner::HoverThrustLearner(double timeConstant, double steadySpeed, double maxTilt)
    : m_timeConstant(timeConstant), m_steadySpeed(steadySpeed), m_maxTilt(maxTilt)
{
}

void HoverThrustLearner::observe(const crtp::RpytSetpoint &sent, const DroneEstimate &estimate, const vehicle::ThrustMap &map,
    double dt)
{
    constexpr double kDegree = std::numbers::pi / 180.0;
    const double roll = sent.roll * kDegree, pitch = sent.pitch * kDegree;
    if (!estimate.valid || std::abs(estimate.velocity.z()) > m_steadySpeed || std::abs(roll) > m_maxTilt
        || std::abs(pitch) > m_maxTilt || sent.thrust == 0)
        return;
    // The collective thrust the command asks for (four rotors), its vertical share at that tilt.
    const double vertical = 4.0 * map.thrustForCommand(sent.thrust) * std::cos(roll) * std::cos(pitch);
    // A running mean that starts as a plain mean: the first samples are not pulled towards 0.
    m_observed += dt;
    const double weight = std::min(1.0, dt / std::min(m_timeConstant, m_observed));
    m_mean += weight * (vertical - m_mean);
}

std::optional<double> HoverThrustLearner::hoverForce() const
{
    if (m_observed < kMinimumTime)
        return std::nullopt;
    return m_mean;
}

void HoverThrustLearner::reset()
{
    m_mean = 0.0;
    m_observed = 0.0;
}

} // namespace swarm::engine

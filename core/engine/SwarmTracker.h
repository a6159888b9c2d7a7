#pragma once

#include "engine/DroneStateEstimator.h"
#include "mocap/MocapFrame.h"

#include <span>
#include <vector>

namespace swarm::engine {

/// One state estimator per drone, fed from the newest mocap frame (rigid body ids mapped to
/// drones in the order given).
class SwarmTracker
{
public:
    explicit SwarmTracker(std::vector<int> rigidBodyIds);

    /// Takes the newest frame, if any, and updates every drone it contains. True if a new frame came.
    bool refresh(mocap::MocapSource &mocap);

    std::size_t droneCount() const { return m_rigidBodyIds.size(); }
    const DroneEstimate &estimate(std::size_t drone) const { return m_estimates.at(drone); }
    /// Every drone's estimate, contiguous (drone order).
    std::span<const DroneEstimate> estimates() const { return m_estimates; }
    /// A pose younger than this is a fresh one: mocap runs at 120-240 Hz, the loop at 100 Hz, so
    /// a drone in view has one at every tick.
    static constexpr double kFreshPose = 0.05; ///< s
    /// Seconds since drone's last tracked pose was exposed, at time now (infinite before the first).
    double age(std::size_t drone, double now) const { return m_estimators.at(drone).age(now); }
    bool allValid() const;
    /// The newest frame taken (its arrival time gives the mocap-to-setpoint latency).
    const mocap::MocapFrame &lastFrame() const { return m_frame; }
    bool hasFrame() const { return m_haveFrame; }

private:
    std::vector<int> m_rigidBodyIds;
    std::vector<DroneStateEstimator> m_estimators;
    std::vector<DroneEstimate> m_estimates;
    mocap::MocapFrame m_frame;
    bool m_haveFrame = false;
};

} // namespace swarm::engine

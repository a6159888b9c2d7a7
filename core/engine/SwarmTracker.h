#pragma once

#include "engine/DroneStateEstimator.h"
#include "mocap/MocapFrame.h"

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
    const DroneEstimate &estimate(std::size_t drone) const { return m_estimators.at(drone).estimate(); }
    bool allValid() const;

private:
    std::vector<int> m_rigidBodyIds;
    std::vector<DroneStateEstimator> m_estimators;
    mocap::MocapFrame m_frame;
};

} // namespace swarm::engine

#include "engine/SwarmTracker.h"

#include <algorithm>

namespace swarm::engine {

SwarmTracker::SwarmTracker(std::vector<int> rigidBodyIds)
    : m_rigidBodyIds(std::move(rigidBodyIds)), m_estimators(m_rigidBodyIds.size()),
      m_estimates(m_rigidBodyIds.size())
{
    m_frame.bodies.reserve(m_rigidBodyIds.size());
}

bool SwarmTracker::refresh(mocap::MocapSource &mocap)
{
    if (!mocap.takeLatest(m_frame))
        return false;
    for (std::size_t i = 0; i < m_rigidBodyIds.size(); ++i) {
        if (const mocap::RigidBodyPose *body = m_frame.body(m_rigidBodyIds[i]))
            m_estimators[i].update(*body, m_frame.captureTime);
        m_estimates[i] = m_estimators[i].estimate();
    }
    m_haveFrame = true;
    return true;
}

bool SwarmTracker::allValid() const
{
    return std::all_of(m_estimators.begin(), m_estimators.end(),
        [](const DroneStateEstimator &e) { return e.estimate().valid; });
}

} // namespace swarm::engine

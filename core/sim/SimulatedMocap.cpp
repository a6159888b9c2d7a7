#include "sim/SimulatedMocap.h"

#include <cassert>
#include <cmath>

namespace swarm::sim {

namespace {
// Frames in flight at once: latency x rate, with room for long latencies.
constexpr std::size_t kInFlightCapacity = 64;
} // namespace

SimulatedMocap::SimulatedMocap(std::vector<int> rigidBodyIds, const MocapSettings &settings, std::uint64_t seed)
    : m_rigidBodyIds(std::move(rigidBodyIds)), m_lost(m_rigidBodyIds.size(), false), m_settings(settings),
      m_inFlight(kInFlightCapacity), m_random(seed)
{
    m_latest.bodies.reserve(m_rigidBodyIds.size());
    m_scratch.bodies.reserve(m_rigidBodyIds.size());
}

void SimulatedMocap::setLost(int drone, bool lost)
{
    m_lost.at(static_cast<std::size_t>(drone)) = lost;
}

void SimulatedMocap::capture(double captureTime, const std::vector<PoseSample> &poses)
{
    assert(poses.size() == m_rigidBodyIds.size());
    mocap::MocapFrame &frame = m_scratch; // reused: its body list keeps its capacity
    frame.bodies.clear();
    frame.frameNumber = m_frameNumber++;
    frame.captureTime = captureTime;
    frame.arrivalTime = captureTime + m_settings.latency;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        mocap::RigidBodyPose body;
        body.id = m_rigidBodyIds[i];
        // Draw every random number whether or not the body is seen, so a dropout or a fault does
        // not shift the noise of the other bodies (determinism across fault schedules).
        const Eigen::Vector3d positionNoise(m_unitNormal(m_random), m_unitNormal(m_random), m_unitNormal(m_random));
        const Eigen::Vector3d attitudeNoise(m_unitNormal(m_random), m_unitNormal(m_random), m_unitNormal(m_random));
        const bool dropped = m_uniform(m_random) < m_settings.dropoutProbability;
        body.tracked = !dropped && !m_lost[i];
        if (body.tracked) {
            body.position = poses[i].position + m_settings.positionNoise * positionNoise;
            const Eigen::Vector3d rotation = m_settings.attitudeNoise * attitudeNoise;
            const double angle = rotation.norm();
            const Eigen::Quaterniond noise = angle > 0.0
                ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation / angle))
                : Eigen::Quaterniond::Identity();
            body.orientation = (poses[i].orientation * noise).normalized();
            body.meanMarkerError = m_settings.positionNoise;
        }
        frame.bodies.push_back(body);
    }
    if (!m_inFlight.push(frame)) {
        // More frames in flight than the ring holds: the oldest is overtaken anyway.
        m_inFlight.pop();
        m_inFlight.push(frame);
    }
}

void SimulatedMocap::deliverUpTo(double t)
{
    while (!m_inFlight.empty() && m_inFlight.front().arrivalTime <= t + 1e-12) {
        m_latest = m_inFlight.pop();
        m_hasNew = true;
    }
}

bool SimulatedMocap::takeLatest(mocap::MocapFrame &out)
{
    if (!m_hasNew)
        return false;
    out.frameNumber = m_latest.frameNumber;
    out.captureTime = m_latest.captureTime;
    out.arrivalTime = m_latest.arrivalTime;
    out.bodies.assign(m_latest.bodies.begin(), m_latest.bodies.end());
    m_hasNew = false;
    return true;
}

} // namespace swarm::sim

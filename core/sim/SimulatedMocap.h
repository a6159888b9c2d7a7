#pragma once

#include "mocap/MocapFrame.h"
#include "util/BoundedQueue.h"
#include "sim/SimulationSettings.h"

#include <random>
#include <vector>

namespace swarm::sim {

/// The true pose of one body at an exposure instant.
struct PoseSample
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// Simulated motion capture: exposes every body at the configured rate, adds white position and
/// attitude noise and random dropouts, and delivers each frame after the configured latency,
/// through the same keep-latest MocapSource the NatNet client implements.
class SimulatedMocap final : public mocap::MocapSource
{
public:
    SimulatedMocap(std::vector<int> rigidBodyIds, const MocapSettings &settings, std::uint64_t seed);

    bool takeLatest(mocap::MocapFrame &out) override;

    /// The next exposure time [s].
    double nextCaptureTime() const { return static_cast<double>(m_frameNumber) / m_settings.rate; }
    /// Exposes one frame at captureTime from the bodies' poses at that instant.
    void capture(double captureTime, const std::vector<PoseSample> &poses);
    /// Makes every frame that has arrived by time t the latest.
    void deliverUpTo(double t);

    /// Fault injection: the system loses this drone's body (tracked = false) while on.
    void setLost(int drone, bool lost);

    const MocapSettings &settings() const { return m_settings; }
    std::uint64_t framesCaptured() const { return m_frameNumber; }

private:
    std::vector<int> m_rigidBodyIds;
    std::vector<bool> m_lost;
    MocapSettings m_settings;
    BoundedQueue<mocap::MocapFrame> m_inFlight;
    mocap::MocapFrame m_latest;
    mocap::MocapFrame m_scratch;
    bool m_hasNew = false;
    std::uint64_t m_frameNumber = 0;
    std::mt19937_64 m_random;
    std::normal_distribution<double> m_unitNormal{0.0, 1.0};
    std::uniform_real_distribution<double> m_uniform{0.0, 1.0};
};

} // namespace swarm::sim

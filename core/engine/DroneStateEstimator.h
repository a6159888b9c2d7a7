#pragma once

#include "mocap/MocapFrame.h"

#include <Eigen/Core>

namespace swarm::engine {

/// What the controller knows about one drone, from motion capture.
struct DroneEstimate
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< m, world
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); ///< m/s, world
    double yaw = 0.0;                                   ///< rad
    double tilt = 0.0;                                  ///< rad between body z and world z
    double captureTime = -1.0;                          ///< s, exposure of the last pose used
    bool valid = false;                                 ///< at least one tracked pose seen
};

/// Position, velocity and yaw of one rigid body from successive mocap poses: an alpha-beta filter
/// on position (the mocap rate is far above the control rate, so differences are averaged rather
/// than trusted one by one), yaw from the quaternion.
class DroneStateEstimator
{
public:
    /// alpha, beta: the filter's position and velocity gains per frame.
    explicit DroneStateEstimator(double alpha = 0.5, double beta = 0.1);

    /// Uses a pose exposed at captureTime; untracked and out-of-order poses are ignored.
    void update(const mocap::RigidBodyPose &pose, double captureTime);
    const DroneEstimate &estimate() const { return m_estimate; }
    /// Seconds since the last tracked pose, at time now (infinite before the first).
    double age(double now) const;

    static double yawOf(const Eigen::Quaterniond &q);
    static double tiltOf(const Eigen::Quaterniond &q);

    /// A gap longer than this between two poses (a tracking loss) restarts the filter from the
    /// new pose, with the mean velocity over the gap: the old velocity is no prediction any more.
    static constexpr double kGapRestart = 0.1; ///< s

private:
    double m_alpha, m_beta;
    DroneEstimate m_estimate;
};

} // namespace swarm::engine

#pragma once

#include "formation/MissionReference.h"
#include "formation/Trajectory.h"

#include <deque>

namespace swarm::engine {

/// Where the formation's reference point goes: holding, along waypoints, at a velocity, or along
/// a trajectory primitive (formation::trajectoryReference). Segments queue up; each starts where
/// the previous one ended, so the reference is continuous.
class FormationMotion
{
public:
    /// Holds at `point` from now on; drops the queued segments.
    void holdAt(const formation::MissionReference &point);
    /// Stops where the reference is at time t.
    void hold(double t);
    void follow(const formation::Trajectory &trajectory, double duration, double t);
    /// Straight lines through the waypoints at an average `speed` [m/s].
    void throughWaypoints(const std::vector<Eigen::Vector3d> &waypoints, double speed, double t);
    void atVelocity(const Eigen::Vector3d &velocity, double duration, double t);

    /// The reference point and its velocity at time t (t never decreases between calls).
    const formation::MissionReference &at(double t);
    /// Moves the reference point, and everything queued, by `offset` from now on (a formation
    /// whose new leader takes the reference point flies the rest where it is, not where the old
    /// leader was).
    void shift(const Eigen::Vector3d &offset);
    bool moving() const { return !m_segments.empty(); }

private:
    struct Segment
    {
        formation::Trajectory trajectory;
        double duration = 0.0;
        double start = -1.0; ///< s; -1 while queued behind another
        formation::MissionReference origin;
    };
    void enqueue(const formation::Trajectory &trajectory, double duration, double t);

    formation::MissionReference m_current;
    std::deque<Segment> m_segments;
};

} // namespace swarm::engine

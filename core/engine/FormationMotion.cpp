#include "engine/FormationMotion.h"

#include <algorithm>

namespace swarm::engine {

void FormationMotion::holdAt(const formation::MissionReference &point)
{
    m_segments.clear();
    m_current = formation::MissionReference::hover(point.position, point.yaw);
}

void FormationMotion::hold(double t)
{
    holdAt(at(t));
}

void FormationMotion::shift(const Eigen::Vector3d &offset)
{
    m_current.position += offset;
    for (Segment &s : m_segments) {
        s.origin.position += offset;
        s.trajectory.end += offset;
        s.trajectory.centre += offset.head<2>();
    }
}

void FormationMotion::enqueue(const formation::Trajectory &trajectory, double duration, double t)
{
    (void)at(t); // settle the segments that ended before t
    // Starts now when nothing else is queued, else when the last queued one ends.
    if (m_segments.empty())
        m_segments.push_back({trajectory, std::max(duration, 0.0), t, formation::MissionReference::hover(m_current.position, m_current.yaw)});
    else
        m_segments.push_back({trajectory, std::max(duration, 0.0), -1.0, {}});
}

void FormationMotion::follow(const formation::Trajectory &trajectory, double duration, double t)
{
    enqueue(trajectory, duration, t);
}

void FormationMotion::throughWaypoints(const std::vector<Eigen::Vector3d> &waypoints, double speed, double t)
{
    // Each leg's duration from its length: the minimum-jerk line's mean speed is length / duration.
    Eigen::Vector3d from = m_segments.empty() ? at(t).position : m_segments.back().trajectory.end;
    for (const Eigen::Vector3d &w : waypoints) {
        formation::Trajectory leg;
        leg.kind = formation::TrajectoryKind::Line;
        leg.end = w;
        enqueue(leg, (w - from).norm() / std::max(speed, 1e-3), t);
        from = w;
    }
}

void FormationMotion::atVelocity(const Eigen::Vector3d &velocity, double duration, double t)
{
    const Eigen::Vector3d from = m_segments.empty() ? at(t).position : m_segments.back().trajectory.end;
    throughWaypoints({from + velocity * duration}, velocity.norm(), t);
}

const formation::MissionReference &FormationMotion::at(double t)
{
    while (!m_segments.empty()) {
        Segment &s = m_segments.front();
        if (s.start < 0.0) {
            s.start = t;
            s.origin = formation::MissionReference::hover(m_current.position, m_current.yaw);
        }
        m_current = formation::trajectoryReference(s.trajectory, s.origin, s.duration, t - s.start);
        if (t - s.start < s.duration)
            break;
        // Finished: the next segment starts from its end point, at the time this one ended.
        const double ended = s.start + s.duration;
        m_segments.pop_front();
        if (!m_segments.empty()) {
            m_segments.front().start = ended;
            m_segments.front().origin = formation::MissionReference::hover(m_current.position, m_current.yaw);
        }
    }
    return m_current;
}

} // namespace swarm::engine

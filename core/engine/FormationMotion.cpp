#include "engine/FormationMotion.h"

#include <algorithm>
#include <cmath>

namespace swarm::engine {

void FormationMotion::holdAt(const formation::MissionReference &point)
{
    m_segments.clear();
    m_jog.active = m_jog.held = false;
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
    m_jog.target += offset;
}

void FormationMotion::enqueue(const formation::Trajectory &trajectory, double duration, double t)
{
    (void)at(t); // settle the segments that ended before t
    if (m_jog.active) { // a move after a jog starts where the jog has brought the reference
        m_jog.active = m_jog.held = false;
        m_current = formation::MissionReference::hover(m_current.position, m_current.yaw);
    }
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

Eigen::Vector3d FormationMotion::stepTarget(const Eigen::Vector3d &step, double t)
{
    (void)at(t);
    return (m_jog.active ? m_jog.target : m_current.position) + step;
}

Eigen::Vector3d FormationMotion::heldTarget(const Eigen::Vector3d &step, double t)
{
    return at(t).position + step;
}

void FormationMotion::jogTo(const Eigen::Vector3d &target, bool held, double t)
{
    (void)at(t);
    m_segments.clear();
    if (!m_jog.active)
        m_jog.time = t;
    m_jog.active = true;
    m_jog.held = held;
    m_jog.target = target;
    m_current.yawRate = 0.0;
}

void FormationMotion::endJog(double t)
{
    if (!m_jog.held)
        return; // a press's step is flown to its end
    (void)at(t);
    // Braking at a from speed v takes v^2 / (2a): the target goes there, along the velocity.
    const Eigen::Vector3d &v = m_current.velocity;
    m_jog.target = m_current.position + v * (v.norm() / (2.0 * kJogAcceleration));
    m_jog.held = false;
}

void FormationMotion::advanceJog(double t)
{
    // Integrated in steps of at most 1 ms, whatever the caller's period, so the reference's path
    // does not depend on the engine's tick rate.
    constexpr double kSubstep = 1e-3;
    while (m_jog.active && m_jog.time < t) {
        const double dt = std::min(kSubstep, t - m_jog.time);
        m_jog.time += dt;
        const Eigen::Vector3d toTarget = m_jog.target - m_current.position;
        const double distance = toTarget.norm();
        // The fastest speed from which the jog's deceleration still stops on the target,
        // v = sqrt(2 a d), capped at the jog speed; the velocity turns towards it at most at a.
        const double speed = std::min(kJogSpeed, std::sqrt(2.0 * kJogAcceleration * distance));
        const Eigen::Vector3d wanted = distance > 0.0 ? Eigen::Vector3d(toTarget * (speed / distance)) : Eigen::Vector3d::Zero();
        Eigen::Vector3d change = wanted - m_current.velocity;
        const double maxChange = kJogAcceleration * dt;
        if (change.norm() > maxChange)
            change *= maxChange / change.norm();
        m_current.velocity += change;
        if (distance <= m_current.velocity.norm() * dt || distance < 1e-9) {
            // Arrived: on the target exactly, at rest, holding.
            m_current.position = m_jog.target;
            m_current.velocity.setZero();
            m_jog.active = m_jog.held = false;
            break;
        }
        m_current.position += m_current.velocity * dt;
    }
}

const formation::MissionReference &FormationMotion::at(double t)
{
    if (m_jog.active) {
        advanceJog(t);
        return m_current;
    }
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

#pragma once

#include "formation/MissionReference.h"
#include "formation/Trajectory.h"

#include <deque>

namespace swarm::engine {

/// Where the formation's reference point goes: holding, along waypoints, at a velocity, along
/// a trajectory primitive (formation::trajectoryReference), or jogged by the move pad. Segments
/// queue up; each starts where the previous one ended, so the reference is continuous. A jog
/// does not queue: it has one target that each press moves, and the reference goes there at the
/// jog speed and stops on it (docs/engine.md, "Jog").
class FormationMotion
{
public:
    /// The jog's speed and acceleration: 0.5 m/s reaches a press's 0.1 m in about 0.45 s, so
    /// presses a few times a second are each flown before the next, and 2 m/s^2 keeps the
    /// reference within what the formation controller tracks closely (docs/engine.md, "Jog").
    static constexpr double kJogSpeed = 0.5;        ///< m/s
    static constexpr double kJogAcceleration = 2.0; ///< m/s^2

    /// Holds at `point` from now on; drops the queued segments.
    void holdAt(const formation::MissionReference &point);
    /// Stops where the reference is at time t.
    void hold(double t);
    void follow(const formation::Trajectory &trajectory, double duration, double t);
    /// Straight lines through the waypoints at an average `speed` [m/s].
    void throughWaypoints(const std::vector<Eigen::Vector3d> &waypoints, double speed, double t);
    void atVelocity(const Eigen::Vector3d &velocity, double duration, double t);

    /// Where one press of the move pad sends the reference: `step` beyond the jog's target while a
    /// jog moves (a press extends the current move, it never waits behind it), else `step`
    /// beyond the reference point.
    Eigen::Vector3d stepTarget(const Eigen::Vector3d &step, double t);
    /// Where a held key keeps the target: `step` ahead of the reference point itself, so the
    /// reference moves on at the jog speed while the key repeats and stops soon after.
    Eigen::Vector3d heldTarget(const Eigen::Vector3d &step, double t);
    /// The reference goes to `target` at the jog speed and stops exactly there; drops the queued
    /// segments (it starts from where the reference is, at its velocity). `held`: from a held key.
    void jogTo(const Eigen::Vector3d &target, bool held, double t);
    /// A released key: the reference brakes at the jog's acceleration and stops.
    void endJog(double t);
    bool jogging() const { return m_jog.active; }
    /// A held key drives the jog (jogTo with `held`), not single presses.
    bool jogHeld() const { return m_jog.active && m_jog.held; }

    /// The reference point and its velocity at time t (t never decreases between calls).
    const formation::MissionReference &at(double t);
    /// Moves the reference point, and everything queued, by `offset` from now on (a formation
    /// whose new leader takes the reference point flies the rest where it is, not where the old
    /// leader was).
    void shift(const Eigen::Vector3d &offset);
    bool moving() const { return !m_segments.empty() || m_jog.active; }

private:
    struct Segment
    {
        formation::Trajectory trajectory;
        double duration = 0.0;
        double start = -1.0; ///< s; -1 while queued behind another
        formation::MissionReference origin;
    };
    struct Jog
    {
        bool active = false;
        bool held = false;
        Eigen::Vector3d target = Eigen::Vector3d::Zero();
        double time = 0.0; ///< s, how far the jog is integrated
    };
    void enqueue(const formation::Trajectory &trajectory, double duration, double t);
    void advanceJog(double t);

    formation::MissionReference m_current;
    std::deque<Segment> m_segments;
    Jog m_jog;
};

} // namespace swarm::engine

#pragma once

namespace swarm::engine {

/// The staged pre-flight check of every drone before its take-off (docs/engine.md,
/// "Pre-flight and authorisation"): the thresholds, and how many drones a mission needs to fly.
struct PreflightSettings
{
    double minRestVoltage = 3.8;   ///< V of pm.vbat on the ground (a 1S LiPo rests at 3.7-4.2 V)
    double minAckRate = 0.9;       ///< share of packets acked over the link's window
    double maxPositionSpread = 0.01; ///< m: the pose at rest moves no more than this ...
    double steadyWindow = 0.5;     ///< s ... over this window (mocap noise is sub-millimetre)
    /// Share of the control period a dongle's exchanges may take (drones on it times the mean
    /// exchange time): the rest is the margin for retransmissions and USB jitter.
    double maxRadioLoad = 0.8;
    /// rad the tracked yaw may differ from the mission's: more means the drone stands turned, or
    /// its rigid body was defined turned, and the controllers would steer it the wrong way.
    double maxYawError = 20.0 * 3.14159265358979323846 / 180.0;
    /// Drones that must pass for any to take off; those that fail stay on the ground and the rest
    /// fly. A formation mission that cannot do with fewer sets its drone count.
    int minDrones = 1;
};

} // namespace swarm::engine

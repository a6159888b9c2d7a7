#pragma once

#include "engine/FlightState.h"
#include "engine/SafetySettings.h"

#include <Eigen/Core>

#include <QString>

#include <optional>

namespace swarm::engine {

/// What the failure detector sees of one drone at a tick: its measured motion (mocap) against
/// what it was told to do.
struct FlightCheckInput
{
    FlightState state = FlightState::Idle;
    double stateSince = 0.0;                          ///< s, when it entered `state`
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< m, measured
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); ///< m/s, measured
    double tilt = 0.0;                                ///< rad, measured (mocap attitude)
    double referenceHeight = 0.0;                     ///< m, where it is being flown
    double takeOffHeight = 0.0;                       ///< m, its height when the take-off began
    double commandedForce = 0.0;                      ///< N, vertical, of the last setpoint sent
    double hoverForce = 0.0;                          ///< N, learned or nominal
};

/// One detected failure: the rule and its numbers.
struct FlightFailure
{
    enum class Kind { TakeOffFailed, Falling, OnTheFloor, Tumbled, AltitudeError };
    Kind kind;
    QString reason;
};

/// "safety.take_off_failed", "safety.drone_failure": the event kind of a failure.
const char *eventKind(FlightFailure::Kind kind);

/// Watches one drone with a fresh pose for motion that contradicts its commands
/// (SafetySettings, "Drone failure"). Each condition must hold for its time before it counts, so
/// a single noisy pose never stops a drone; timers restart whenever the condition clears.
class FlightFailureDetector
{
public:
    explicit FlightFailureDetector(const SafetySettings &settings) : m_s(&settings) {}

    /// A failure, if one holds this tick (t [s]); call only with a tracked pose.
    std::optional<FlightFailure> check(double t, const FlightCheckInput &in);
    /// Untracked, landed or stopped: the timers start again.
    void reset();

private:
    /// True once `condition` has held for `duration` (since is the start time, -1 when clear).
    static bool heldFor(bool condition, double t, double duration, double &since);

    const SafetySettings *m_s;
    double m_fallingSince = -1.0, m_floorSince = -1.0, m_tiltSince = -1.0, m_altitudeSince = -1.0;
};

} // namespace swarm::engine

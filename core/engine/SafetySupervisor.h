#pragma once

#include "engine/FlightState.h"
#include "engine/SafetySettings.h"

#include <Eigen/Core>

#include <QString>

#include <functional>
#include <vector>

namespace swarm::engine {

enum class SafetyRule { MocapLost, Geofence, GeofenceHard, LowBattery, ControllerFailure, RadioLost, MinDistance };

/// "safety.mocap_lost", ...: the event kind of a rule.
const char *eventKind(SafetyRule rule);

/// What the supervisor sees of one drone at a tick.
struct DroneSafetyInput
{
    FlightState state = FlightState::Idle;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    double mocapAge = 0.0;       ///< s since the last tracked pose
    double ackAge = 0.0;         ///< s since the last ack from the drone
    double batteryVoltage = 0.0; ///< V; NaN when not known
    /// The drone reports a voltage, but not one that can be believed (NaN, out of range): the
    /// low-battery rule takes it as low rather than switching itself off.
    bool batteryUnreadable = false;
};

/// One firing of a rule: what to do, to whom, and why (the event message).
struct SafetyAction
{
    SafetyRule rule;
    SafetyResponse response;
    int drone = -1; ///< -1: the swarm
    QString reason;
};

/// The safety rules of SafetySettings, evaluated once per tick on the engine thread. A rule fires
/// once per drone per episode: it re-arms when the condition clears or the drone lands, so the
/// event log shows each incident once and the response is not repeated every tick.
class SafetySupervisor
{
public:
    SafetySupervisor(const SafetySettings &settings, std::size_t droneCount);

    const SafetySettings &settings() const { return m_settings; }

    /// Appends the actions of this tick to `out` (not cleared). consecutiveRejections: of the
    /// formation controller, 0 when it is not flying.
    void evaluate(double t, const std::vector<DroneSafetyInput> &drones, int consecutiveRejections,
        std::vector<SafetyAction> &out);

private:
    struct Latch
    {
        bool mocap = false, geofence = false, hard = false, battery = false, radio = false;
        double lowSince = -1.0;
    };
    void checkDrone(double t, int index, const DroneSafetyInput &d, std::vector<SafetyAction> &out);
    void checkDistances(const std::vector<DroneSafetyInput> &drones, std::vector<SafetyAction> &out);

    SafetySettings m_settings;
    std::vector<Latch> m_latches;
    std::vector<char> m_tooClose; ///< pair latches, row-major upper triangle
    bool m_controllerLatched = false;
};

} // namespace swarm::engine

#pragma once

#include "engine/PreflightSettings.h"
#include "engine/SafetySettings.h"
#include "radio/SupervisorInfo.h"

#include <Eigen/Geometry>

#include <QString>

#include <vector>

namespace swarm::engine {

/// One line of a drone's pre-flight checklist: what was checked, whether it passed, and the
/// measured value with the limit ("battery: 3.71 V at rest, at least 3.80 V").
struct PreflightItem
{
    QString check; ///< "radio", "supervisor", "battery", "tracking", "yaw", "geofence", "spacing", "radio budget"
    bool passed = false;
    QString detail;
};

/// A drone's checklist; it may fly when every line passed.
struct PreflightReport
{
    std::vector<PreflightItem> items;
    bool passed() const;
    /// The failed lines, "battery: ...; tracking: ...", for events and refusals.
    QString failures() const;
    /// Every line, "radio ok (98 % acked); battery FAILED (3.71 V ...)", for the run's events.
    QString summary() const;
};

/// What the checker measures of one drone on the ground.
struct PreflightInput
{
    double ackRate = 0.0;            ///< share of recent packets acked
    int lostInARow = 0;              ///< unacked exchanges since the last ack (a link that just died)
    QString firmware;                ///< its firmware release, as the mission names it
    radio::SupervisorInfo supervisor; ///< supervisor.info as last reported
    double batteryVoltage = 0.0;     ///< V; NaN when not known or unreadable
    double mocapAge = 0.0;           ///< s since its last tracked pose
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double yaw = 0.0;                ///< rad, tracked
    double expectedYaw = 0.0;        ///< rad, as the mission places it
    double positionSpread = 0.0;     ///< m, largest distance of the recent poses from their mean
    double spreadWindow = 0.0;       ///< s of poses behind positionSpread
    double nearestDrone = 0.0;       ///< m to the nearest other drone (infinite when alone)
    int dongle = 0;                  ///< the Crazyradio that serves it ...
    int dongleDrones = 1;            ///< ... and how many drones that dongle serves
    double exchangeTime = 0.0;       ///< s, mean round trip of an exchange on that dongle (0: none yet)
    double controlPeriod = 0.01;     ///< s: every drone of a dongle gets one exchange per period
};

/// The staged pre-flight check (radio link, the firmware supervisor, battery at rest, mocap
/// tracking steady and inside the geofence, distance to the other drones, the dongle's radio
/// budget). Pure: the engine gathers the input, this judges it (docs/engine.md, "Pre-flight and authorisation").
class PreflightCheck
{
public:
    PreflightCheck(const PreflightSettings &settings, const SafetySettings &safety);

    PreflightReport check(const PreflightInput &in) const;

    /// The poses of a window of w seconds span a little less than w (the first is one period
    /// in): this share of it is a full window.
    static constexpr double kCoveredShare = 0.8;
    /// Unacked exchanges in a row that fail the radio line whatever the recent ack rate: 0.1 s
    /// of silence at 100 Hz; 1 % loss with 3 retransmissions makes even 3 in a row rare.
    static constexpr int kMaxLostInARow = 10;

private:
    PreflightSettings m_settings;
    SafetySettings m_safety;
};

} // namespace swarm::engine

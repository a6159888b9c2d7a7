#pragma once

#include <Eigen/Geometry>

namespace swarm::engine {

/// What the safety supervisor does when a rule fires.
enum class SafetyResponse {
    Land,          ///< land the drone(s) concerned under the hover controller
    LandAll,       ///< land every airborne drone
    Stop,          ///< stop the motors of the drone(s) concerned
    StopAll,       ///< stop every drone's motors
};

const char *toString(SafetyResponse response);

/// The safety rules of the engine (docs/engine.md, "Safety supervisor"). Each can be switched off
/// for experiments; each firing is an event "safety.<rule>" in the run store.
struct SafetySettings
{
    /// Mocap lost: no tracked pose of an airborne drone for this long. The drone cannot be
    /// controlled without its position; it descends open loop (level, thrust below hover) and its
    /// motors stop when it must have reached the floor.
    bool mocapLossEnabled = true;
    double mocapTimeout = 0.25; ///< s (25 control periods; mocap runs at 120-240 Hz)
    double blindDescentThrustRatio = 0.93; ///< of hover thrust: about 0.7 m/s^2 down

    /// Geofence: an axis-aligned box in the world frame. A drone outside it lands; one beyond
    /// the box grown by geofenceHardMargin has its motors stopped.
    bool geofenceEnabled = true;
    Eigen::AlignedBox3d geofence{Eigen::Vector3d(-3.0, -3.0, -0.1), Eigen::Vector3d(3.0, 3.0, 2.5)};
    double geofenceHardMargin = 0.3; ///< m

    /// Low battery: pm.vbat below the threshold for holdTime lands that drone; the others keep
    /// flying the formation, which re-assigns its slots. Under load a Crazyflie's 1-cell LiPo sags
    /// by ~0.3 V, so 3.2 V in flight is near the firmware's own 3.1 V low-voltage warning.
    bool lowBatteryEnabled = true;
    double lowBatteryVoltage = 3.2; ///< V
    double lowBatteryHoldTime = 1.0; ///< s, so a single sag spike does not land a drone

    /// Controller failure: each rejected C/GMRES step already falls back to the per-drone hover
    /// controller for that tick; this many consecutive rejections land the formation.
    bool controllerFailureEnabled = true;
    int maxConsecutiveRejections = 50; ///< ticks (0.5 s at 100 Hz)

    /// Radio lost: no ack from a drone for this long. The firmware's own watchdog levels it after
    /// 0.5 s and stops the motors after 2 s; the engine marks it lost and keeps sending stop
    /// setpoints so it cannot resume an old command if the link comes back.
    bool radioLossEnabled = true;
    double radioTimeout = 0.5; ///< s

    /// Minimum distance between two airborne drones (centres, from mocap).
    bool minDistanceEnabled = true;
    double minDistance = 0.15; ///< m; a Crazyflie 2.x spans 0.092 m motor to motor plus props
    SafetyResponse minDistanceResponse = SafetyResponse::Stop;
};

} // namespace swarm::engine

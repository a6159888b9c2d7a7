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

/// What a drone does once its tracking returns after a mocap loss, when it has hovered again.
enum class MocapRecovery {
    Rejoin, ///< back into the formation, if one flies (else it keeps hovering)
    Land,   ///< a controlled landing where it is
};

/// What a leader-referenced or formation-leader formation does when its leader leaves it.
enum class LeaderLoss {
    Promote, ///< the follower whose slot is nearest the leader's becomes the leader
    Land,    ///< every drone of the formation lands
};

const char *toString(MocapRecovery recovery);
const char *toString(LeaderLoss loss);

/// The safety rules of the engine (docs/engine.md, "Safety supervisor"). Each can be switched off
/// for experiments; each firing is an event "safety.<rule>" in the run store.
struct SafetySettings
{
    /// Mocap lost: no tracked pose of an airborne drone for this long. The drone cannot be
    /// controlled without its position; it descends open loop below its own learned hover thrust
    /// (DronePilot::blindDescent) and its motors stop at the dead-reckoned floor. If its tracking
    /// returns (recoveryTime of fresh poses) it hovers where it is, then rejoins or lands
    /// (mocapRecovery); a fresh pose that shows it above its height at the loss by more than
    /// blindClimbTolerance stops its motors at once.
    bool mocapLossEnabled = true;
    double mocapTimeout = 0.25; ///< s (25 control periods; mocap runs at 120-240 Hz)
    double blindDescentThrustRatio = 0.92; ///< of the drone's learned hover thrust: 0.8 m/s^2 down
    double recoveryTime = 0.2;         ///< s of fresh poses before a lost drone is flown again
    double blindClimbTolerance = 0.10; ///< m above the height at the loss
    MocapRecovery mocapRecovery = MocapRecovery::Rejoin;

    /// A leader that leaves its formation (lands, is lost, fails).
    LeaderLoss leaderLoss = LeaderLoss::Promote;

    /// Drone failure: a drone whose measured motion contradicts its commands has its motors
    /// stopped and is marked crashed with the reason (a failed motor, a broken propeller, a
    /// locked firmware): it does not climb at take-off, falls, sits on the floor under flight
    /// thrust, tilts past a tumble, or stays far from its reference height.
    bool droneFailureEnabled = true;
    double takeOffCheckTime = 2.0; ///< s after the take-off command ...
    double takeOffMinClimb = 0.10; ///< m ... by which it must have climbed this much
    double fallSpeed = 1.5;        ///< m/s down (the landing descends at 0.4 m/s) ...
    double fallTime = 0.1;         ///< s ... for this long
    double floorHeight = 0.05;     ///< m: "on the floor" while flying ...
    double floorThrustRatio = 0.7; ///< ... under this share of its hover thrust or more ...
    double floorTime = 0.5;        ///< s ... for this long
    double tumbleTilt = 1.05;      ///< rad (60 degrees) of measured tilt ...
    double tumbleTime = 0.1;       ///< s ... for this long
    double altitudeErrorBound = 0.5; ///< m from the reference height ...
    double altitudeErrorTime = 2.0;  ///< s ... for this long

    /// Geofence: an axis-aligned box in the world frame. A drone outside it lands; one beyond
    /// the box grown by geofenceHardMargin has its motors stopped.
    bool geofenceEnabled = true;
    Eigen::AlignedBox3d geofence{Eigen::Vector3d(-3.0, -3.0, -0.1), Eigen::Vector3d(3.0, 3.0, 2.5)};
    double geofenceHardMargin = 0.3; ///< m
    /// s: a drone whose position this far ahead (at its measured velocity) is outside lands now,
    /// so its braking happens inside the box rather than beyond it.
    double geofenceLookahead = 0.3;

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

#pragma once

#include "engine/FormationLoop.h"
#include "formation/FormationSpec.h"
#include "formation/Trajectory.h"

#include <Eigen/Core>

#include <QString>

#include <variant>
#include <vector>

namespace swarm::engine {

/// Drone indices a command applies to; empty means every drone.
using DroneSelection = std::vector<int>;

/// Open the links, set up telemetry; drones go Idle -> Connecting -> Ready.
struct ConnectCommand
{
    DroneSelection drones;
};

/// Close the links of drones that are down (connecting, ready, landed, stopped, crashed): the
/// engine stops sending to them (the station's side of closing a link; cflib's close_link) and
/// they go Idle, unauthorised. Refused for a drone in the air or lost. A connect opens them again.
struct DisconnectCommand
{
    DroneSelection drones;
};

struct TakeOffCommand
{
    DroneSelection drones;
    double height = 1.0; ///< m above the take-off spot
};

/// Every hovering drone joins the formation (slots assigned by least total travel).
struct GoToFormationCommand
{
};

/// Moves the formation's reference point: along waypoints at a cruise speed, at a constant
/// velocity for a time, along a trajectory primitive, or jogged by the move pad (Step, Held,
/// Released: FormationMotion's jog, which never queues presses; docs/engine.md, "Jog").
struct MoveFormationCommand
{
    enum class Kind {
        Waypoints,
        Velocity,
        Trajectory,
        Step,    ///< one press: the jog's target `step` further (FormationMotion::stepTarget)
        Held,    ///< a held key repeating: the target `step` ahead of the reference point
        Released ///< the held key let go: the reference brakes to a stop
    };
    Kind kind = Kind::Waypoints;
    Eigen::Vector3d step = Eigen::Vector3d::Zero(); ///< m, Step and Held
    std::vector<Eigen::Vector3d> waypoints; ///< m, world
    double speed = 0.3;                     ///< m/s along the waypoints
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); ///< m/s, Velocity
    formation::Trajectory trajectory;       ///< Trajectory
    double duration = 10.0;                 ///< s, Velocity and Trajectory
};

/// A new formation in flight; the engine re-assigns slots and the MPC's collision terms keep the
/// drones apart on the way.
struct ChangeFormationCommand
{
    formation::FormationSpec formation;
};

/// New formation controller settings (MPC parameters, or per-drone PID). On the ground or while
/// hovering they take effect at the next go-to-formation; while the formation flies the engine
/// rebuilds its controller at once, from the drones' current states, exactly as it does when a
/// drone leaves the formation (the solver restarts from a zero horizon, docs/controller.md, 2.).
struct SetControllerCommand
{
    FormationLoop::Settings settings;
};

/// Runs the pre-flight check of the drones on the ground and authorises those that pass for
/// their next take-off; a drone whose firmware needs an explicit arm (supervisor.info: no
/// auto-arm) is armed now. Those that fail stay on the ground, each with its reasons
/// (docs/engine.md, "Pre-flight and authorisation"). A landing, a stop or a restart ends the
/// authorisation: every sortie is authorised anew.
struct AuthoriseCommand
{
    DroneSelection drones;
};

/// Arm or disarm (the supervisor's arming request, crtp_supervisor.c). Refused on a drone that is
/// not on the ground, and answered with the firmware's reason when its supervisor cannot arm.
struct ArmCommand
{
    DroneSelection drones;
    bool arm = true;
};

/// Restarts drones on the ground (or stopped, or crashed) over the radio, as cflib's
/// PowerSwitch.reboot_to_fw does: the nRF resets the platform into the firmware, which clears a
/// locked supervisor. The engine connects again by itself once the firmware is back.
struct RestartCommand
{
    DroneSelection drones;
};

/// Hold, the first abort level. With no drones: the formation's reference point stops where it
/// is and every drone taking off hovers where it is. With drones: those leave the formation
/// (which re-assigns its slots) and hover where they are. A landing is not held: the abort levels
/// only escalate.
struct HoldCommand
{
    DroneSelection drones;
};

struct LandCommand
{
    DroneSelection drones;
};

/// Stop, the third abort level: the motors off now with the commander's stop setpoint
/// (commander.c, setpoint type 0). Unlike the emergency stop it does not lock the supervisor, so
/// the drone may be connected and flown again without a restart.
struct StopCommand
{
    DroneSelection drones;
};

/// Stops the motors at once and locks the supervisor (only a restart clears that), from any
/// state. Also an atomic flag the engine checks before every
/// output (Engine::emergencyStop), so it never waits behind other commands.
struct EmergencyStopCommand
{
    DroneSelection drones;
};

using EngineCommand = std::variant<ConnectCommand, DisconnectCommand, TakeOffCommand, GoToFormationCommand, MoveFormationCommand,
    ChangeFormationCommand, SetControllerCommand, AuthoriseCommand, ArmCommand, RestartCommand, HoldCommand, LandCommand,
    StopCommand, EmergencyStopCommand>;

const char *commandName(const EngineCommand &command);
/// "all drones", or "drones 0, 2": for a command's event.
QString selectionText(const DroneSelection &drones);

} // namespace swarm::engine

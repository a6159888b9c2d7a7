#pragma once

#include "engine/FormationLoop.h"
#include "formation/FormationSpec.h"
#include "formation/Trajectory.h"

#include <Eigen/Core>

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
/// velocity for a time, or along a trajectory primitive.
struct MoveFormationCommand
{
    enum class Kind { Waypoints, Velocity, Trajectory };
    Kind kind = Kind::Waypoints;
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
/// drone leaves the formation (the solver restarts from a zero horizon, C/GMRES §3.4).
struct SetControllerCommand
{
    FormationLoop::Settings settings;
};

/// Hold where the formation reference point is now (stops a move).
struct HoldCommand
{
};

struct LandCommand
{
    DroneSelection drones;
};

/// Stops the motors at once, from any state. Also an atomic flag the engine checks before every
/// output (Engine::emergencyStop), so it never waits behind other commands.
struct EmergencyStopCommand
{
    DroneSelection drones;
};

using EngineCommand = std::variant<ConnectCommand, TakeOffCommand, GoToFormationCommand, MoveFormationCommand,
    ChangeFormationCommand, SetControllerCommand, HoldCommand, LandCommand, EmergencyStopCommand>;

const char *commandName(const EngineCommand &command);

} // namespace swarm::engine

#pragma once

#include "engine/EngineCommand.h"
#include "engine/EngineSnapshot.h"
#include "mission/Mission.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace swarm::ui {

/// The move commands the flight controls send: the move pad's steps and the trajectory
/// primitives, built so that the formation's reference point never jumps.
namespace formationMoves {

constexpr double kStep = 0.1; ///< m per press of the move pad (issue 5)

/// One press of the move pad: the engine's jog target kStep further along `direction` (a unit
/// axis), from the target of the jog still moving, else from the reference point; the reference
/// flies there at the jog speed and stops on it (FormationMotion::stepTarget), so quick presses
/// add up without queueing and the GUI never needs to know the reference point itself.
engine::MoveFormationCommand step(const Eigen::Vector3d &direction);
/// A held key's auto-repeat: the jog's target kStep ahead of the reference point, so the
/// formation moves on at the jog speed while the key is down.
engine::MoveFormationCommand heldStep(const Eigen::Vector3d &direction);
/// The held key released: the reference brakes to a stop.
engine::MoveFormationCommand releasedStep();

constexpr double kWaypointSpeed = 0.3; ///< m/s of "Go to point", the engine's default move speed

/// The formation's reference point to `point` [m, world frame] at kWaypointSpeed.
engine::MoveFormationCommand goTo(const Eigen::Vector3d &point);

/// The trajectory of `kind` the mission flies (its first trajectory phase of that kind), else a
/// default around the mission formation's centre: a circle of 1 m radius in 20 s, a 2 m x 1 m
/// figure-eight in 30 s.
struct TimedTrajectory
{
    formation::Trajectory trajectory;
    double duration = 0.0; ///< s
};
TimedTrajectory missionTrajectory(const mission::Mission &mission, formation::TrajectoryKind kind);

/// Where a trajectory starts at `altitude` (a circle at centre + (radius, 0), a figure-eight at
/// its centre).
Eigen::Vector3d trajectoryStart(const formation::Trajectory &trajectory, double altitude);

/// A transit to the trajectory's start at the formation's altitude, then the trajectory: the
/// primitives are fixed in the world, so flying one from elsewhere would make the reference jump.
std::vector<engine::MoveFormationCommand> flyTrajectory(const TimedTrajectory &timed, double altitude);

/// Mean reference altitude of the drones in formation (none when no formation flies): the
/// built-in shapes are centred on the reference point, so it is the reference point's z.
std::optional<double> formationAltitude(const engine::EngineSnapshot &snapshot);

} // namespace formationMoves

} // namespace swarm::ui

#include "main/FormationMoves.h"

#include <cmath>

namespace swarm::ui::formationMoves {

namespace {

engine::MoveFormationCommand jog(engine::MoveFormationCommand::Kind kind, const Eigen::Vector3d &direction)
{
    engine::MoveFormationCommand move;
    move.kind = kind;
    move.step = direction.normalized() * kStep;
    return move;
}

} // namespace

engine::MoveFormationCommand step(const Eigen::Vector3d &direction)
{
    return jog(engine::MoveFormationCommand::Kind::Step, direction);
}

engine::MoveFormationCommand heldStep(const Eigen::Vector3d &direction)
{
    return jog(engine::MoveFormationCommand::Kind::Held, direction);
}

engine::MoveFormationCommand releasedStep()
{
    engine::MoveFormationCommand move;
    move.kind = engine::MoveFormationCommand::Kind::Released;
    return move;
}

engine::MoveFormationCommand goTo(const Eigen::Vector3d &point)
{
    engine::MoveFormationCommand move;
    move.kind = engine::MoveFormationCommand::Kind::Waypoints;
    move.waypoints = {point};
    move.speed = kWaypointSpeed;
    return move;
}

TimedTrajectory missionTrajectory(const mission::Mission &mission, formation::TrajectoryKind kind)
{
    for (const mission::Phase &p : mission.phases) {
        if (p.kind == mission::Phase::Kind::Trajectory && p.trajectory.kind == kind)
            return {p.trajectory, p.duration};
    }
    TimedTrajectory timed;
    timed.trajectory.kind = kind;
    timed.trajectory.centre = mission.formation.shape.centre;
    if (kind == formation::TrajectoryKind::Circle) {
        timed.trajectory.radius = 1.0;
        timed.trajectory.turns = 1.0;
        timed.duration = 20.0;
    } else {
        timed.trajectory.width = 2.0;
        timed.trajectory.depth = 1.0;
        timed.trajectory.loops = 1.0;
        timed.duration = 30.0;
    }
    return timed;
}

Eigen::Vector3d trajectoryStart(const formation::Trajectory &trajectory, double altitude)
{
    Eigen::Vector2d xy = trajectory.centre;
    switch (trajectory.kind) {
    case formation::TrajectoryKind::Circle: xy += Eigen::Vector2d(trajectory.radius, 0.0); break;
    case formation::TrajectoryKind::FigureEight: break;
    case formation::TrajectoryKind::Line: return trajectory.end;
    }
    return {xy.x(), xy.y(), altitude};
}

std::vector<engine::MoveFormationCommand> flyTrajectory(const TimedTrajectory &timed, double altitude)
{
    engine::MoveFormationCommand transit;
    transit.kind = engine::MoveFormationCommand::Kind::Waypoints;
    transit.waypoints = {trajectoryStart(timed.trajectory, altitude)};
    transit.speed = 0.3;
    engine::MoveFormationCommand fly;
    fly.kind = engine::MoveFormationCommand::Kind::Trajectory;
    fly.trajectory = timed.trajectory;
    fly.duration = timed.duration;
    return {transit, fly};
}

std::optional<double> formationAltitude(const engine::EngineSnapshot &snapshot)
{
    double sum = 0.0;
    int count = 0;
    for (const engine::DroneSample &d : snapshot.drones) {
        if (d.state == engine::FlightState::InFormation) {
            sum += d.referencePosition.z();
            ++count;
        }
    }
    if (count == 0)
        return std::nullopt;
    return sum / count;
}

} // namespace swarm::ui::formationMoves

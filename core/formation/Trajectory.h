#pragma once

#include "formation/MissionReference.h"

#include <Eigen/Core>

namespace swarm::formation {

enum class TrajectoryKind {
    Line,        ///< straight from where the formation is to `end`
    Circle,      ///< around `centre` at the current altitude, starting at centre + (radius, 0)
    FigureEight, ///< Lissajous x = w/2 sin(wt), y = d/2 sin(2wt) about `centre`
};

/// The path of the formation reference point during a trajectory (a mission's trajectory phase,
/// or a "move formation" command). Only the fields of the chosen kind are used.
struct Trajectory
{
    TrajectoryKind kind = TrajectoryKind::FigureEight;
    Eigen::Vector3d end = Eigen::Vector3d(0.0, 0.0, 1.0); ///< [m] Line
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();     ///< [m] Circle, FigureEight
    double radius = 1.0; ///< [m] Circle
    double turns = 1.0;  ///< Circle; negative turns clockwise
    double width = 2.0;  ///< [m] FigureEight, extent along x
    double depth = 1.0;  ///< [m] FigureEight, extent along y
    double loops = 1.0;  ///< FigureEight, number of figure-eights in the phase
};

/// Where the formation reference point is `elapsed` seconds into a trajectory of `duration`
/// seconds that started at `origin`, with its velocity (the speed reference of thesis §6.9).
/// A line follows a minimum-jerk profile so it starts and stops at rest; the circle and the
/// figure-eight keep the origin's altitude and heading. Past the duration the reference rests at
/// the end point.
MissionReference trajectoryReference(const Trajectory &trajectory, const MissionReference &origin,
    double duration, double elapsed);

} // namespace swarm::formation

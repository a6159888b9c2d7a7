#pragma once

#include "formation/FormationSpec.h"

#include <Eigen/Core>

namespace swarm::mission {

enum class TrajectoryKind {
    Line,        ///< straight from where the formation is to `end`
    Circle,      ///< around `centre` at the current altitude, starting at centre + (radius, 0)
    FigureEight, ///< Lissajous x = w/2 sin(wt), y = d/2 sin(2wt) about `centre`
};

/// The path of the formation reference point during a trajectory phase. Only the fields of the
/// chosen kind are used (and accepted in a file).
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

/// One step of a mission script ("phases[i]" in docs/missions.md).
struct Phase
{
    enum class Kind { TakeOff, GoToFormation, Trajectory, ChangeFormation, Hold, Land };

    Kind kind = Kind::Hold;
    double duration = 1.0; ///< [s]; for GoToFormation the time allowed to reach the slots
    double height = 1.0;   ///< [m] TakeOff
    Trajectory trajectory; ///< Trajectory
    formation::FormationSpec formation; ///< ChangeFormation: the formation to change to
};

} // namespace swarm::mission

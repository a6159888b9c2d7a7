#pragma once

#include "formation/FormationSpec.h"
#include "formation/Trajectory.h"

#include <Eigen/Core>

namespace swarm::mission {

// The trajectory primitives are the formation module's; a mission names them in its phases.
using TrajectoryKind = formation::TrajectoryKind;

/// One step of a mission script ("phases[i]" in docs/missions.md).
struct Phase
{
    enum class Kind { TakeOff, GoToFormation, Trajectory, ChangeFormation, Hold, Land };

    Kind kind = Kind::Hold;
    double duration = 1.0; ///< [s]; for GoToFormation the time allowed to reach the slots
    double height = 1.0;   ///< [m] TakeOff
    formation::Trajectory trajectory; ///< Trajectory
    formation::FormationSpec formation; ///< ChangeFormation: the formation to change to
};

} // namespace swarm::mission

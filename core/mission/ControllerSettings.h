#pragma once

#include "control/CgmresSettings.h"
#include "control/CollisionSafetySettings.h"
#include "control/ConsensusSettings.h"
#include "control/ControllerKind.h"
#include "control/DecentralizedMpcSettings.h"
#include "control/FormationProblemSettings.h"
#include "control/PotentialFieldSettings.h"

#include <Eigen/Core>

namespace swarm::mission {

/// The controllers a mission can name (controller.kind); one enumeration for the engine and the
/// mission layer.
using ControllerKind = control::ControllerKind;

/// The formation controller of a mission and its parameters ("controller" in docs/missions.md).
/// The fields mirror engine::FormationLoop::Settings; the mission layer does not depend on the
/// engine, so the engine copies them over.
struct ControllerSettings
{
    static control::FormationProblemSettings withSpeedReference()
    {
        control::FormationProblemSettings p;
        p.speedReference = true;
        return p;
    }

    ControllerKind kind = ControllerKind::CentralizedMpc;
    control::CgmresSettings cgmres;
    control::DecentralizedMpcSettings decentralized;
    control::PotentialFieldSettings potentialField; ///< kind potential_field (thesis §4.3)
    control::ConsensusSettings consensus;           ///< kind consensus (thesis §4.3)
    /// Missions fly with the speed reference on (thesis §6.9: the trajectory's velocity is part
    /// of the reference); the problem's own default stays off, the §6.8 variant.
    control::FormationProblemSettings problem = withSpeedReference();
    Eigen::Vector3d biasGain = Eigen::Vector3d(0.0, 0.0, 6.0); ///< [1/s^3] ForceBiasEstimator per axis
    double biasRadius = 0.05;                                   ///< [m]
    /// The collision safety filter every controller's output passes through ("safetyFilter").
    control::CollisionSafetySettings safetyFilter;
};

} // namespace swarm::mission

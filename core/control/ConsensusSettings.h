#pragma once

#include "util/Result.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace swarm::control {

/// Which form of the Laplacian feedback of thesis §4.3 the consensus controller runs.
enum class ConsensusForm {
    /// x' = -L x made a force: each drone's acceleration from its own and its neighbours'
    /// measured offsets from their slots (position and velocity).
    Continuous,
    /// x(k+1) = L_k x(k) with a row-stochastic L_k, iterated once per tick on virtual slot
    /// offsets that each drone then tracks.
    Discrete,
};

/// "continuous" or "discrete" (controller.consensus.form in docs/missions.md).
QString consensusFormName(ConsensusForm form);
std::optional<ConsensusForm> consensusFormFromName(const QString &name);
QStringList consensusFormNames();

/**
 * Parameters of the Laplacian consensus controller (controller.consensus in docs/missions.md;
 * thesis §4.3; docs/controller.md, "Laplacian consensus"). The graph and which drones see the
 * mission come from the formation (engine::makeFormationController).
 */
struct ConsensusSettings
{
    ConsensusForm form = ConsensusForm::Continuous;
    /// k_p [1/s^2], > 0: continuous, on the normalised Laplacian of the offsets; discrete, the
    /// tracking of the virtual slot.
    double positionGain = 6.0;
    double velocityGain = 4.5; ///< k_v [1/s], > 0: the same for the velocity offsets
    /// b [-], > 0: the weight of the reference input of the drones that see the mission (the
    /// leader, the anchors, or every drone of a virtual structure), against edge weights of 1.
    double referenceWeight = 2.0;
    /// [1/s], > 0: the discrete form's step eps_k = 1 - exp(-discreteRate dt) per tick.
    double discreteRate = 3.0;
    double yawGain = 2.0; ///< [1/s], >= 0: yaw rate per radian of heading error

    /// Checks every field; the Error names it ("ConsensusSettings.<field>").
    Status validate() const;
};

} // namespace swarm::control

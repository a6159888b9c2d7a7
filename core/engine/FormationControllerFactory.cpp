#include "engine/FormationControllerFactory.h"

#include "control/CentralizedMpc.h"
#include "control/ConsensusController.h"
#include "control/DecentralizedMpcController.h"
#include "control/HoverPidFormation.h"
#include "control/PotentialFieldController.h"
#include "engine/ConsensusGraph.h"

namespace swarm::engine {

Result<std::unique_ptr<control::FormationController>> makeFormationController(const FormationLoop::Settings &settings,
                                                                              const formation::FormationSpec &flown,
                                                                              int drones,
                                                                              const vehicle::VehicleParameters &vehicle)
{
    using Kind = control::ControllerKind;
    switch (settings.kind) {
    case Kind::CentralizedMpc: {
        Result<std::unique_ptr<control::CentralizedMpc>> mpc =
            control::CentralizedMpc::create(drones, settings.problem, settings.solver);
        if (!mpc)
            return mpc.error();
        return std::unique_ptr<control::FormationController>(std::move(mpc).value());
    }
    case Kind::HoverPid:
        return std::unique_ptr<control::FormationController>(
            std::make_unique<control::HoverPidFormation>(drones, vehicle.mass));
    case Kind::DecentralizedMpc: {
        // The references come from the flown formation's taxonomy (FormationLoop), as for every
        // controller; the decentralized MPC needs nothing more of `flown`.
        Result<std::unique_ptr<control::DecentralizedMpcController>> mpc = control::DecentralizedMpcController::create(
            drones, settings.problem, settings.solver, settings.decentralized);
        if (!mpc)
            return mpc.error();
        return std::unique_ptr<control::FormationController>(std::move(mpc).value());
    }
    case Kind::PotentialField: {
        // The mission's one alpha_max and R_r (FormationProblemSettings), the vehicle's mass.
        const control::AccelerationCommand limits{vehicle.mass, settings.problem.gravity, settings.problem.maxTilt};
        Result<std::unique_ptr<control::PotentialFieldController>> field = control::PotentialFieldController::create(
            drones, settings.potentialField, limits, settings.problem.collisionRadius);
        if (!field)
            return field.error();
        return std::unique_ptr<control::FormationController>(std::move(field).value());
    }
    case Kind::Consensus: {
        Result<ConsensusGraph> graph = consensusGraphFor(flown, drones, settings.consensus.referenceWeight);
        if (!graph)
            return graph.error();
        const control::AccelerationCommand limits{vehicle.mass, settings.problem.gravity, settings.problem.maxTilt};
        Result<std::unique_ptr<control::ConsensusController>> consensus =
            control::ConsensusController::create(graph->adjacency, graph->referenceWeights, settings.consensus, limits);
        if (!consensus)
            return consensus.error();
        return std::unique_ptr<control::FormationController>(std::move(consensus).value());
    }
    }
    return makeError(
        QStringLiteral("controller.kind"),
        QStringLiteral("controller kind '%1' is not built").arg(control::controllerKindName(settings.kind)));
}

} // namespace swarm::engine

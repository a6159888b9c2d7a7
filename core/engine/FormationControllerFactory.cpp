#include "engine/FormationControllerFactory.h"

#include "control/CentralizedMpc.h"
#include "control/HoverPidFormation.h"

namespace swarm::engine {

Result<std::unique_ptr<control::FormationController>> makeFormationController(const FormationLoop::Settings &settings,
                                                                              const formation::FormationSpec &,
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
    case Kind::DecentralizedMpc:
    case Kind::PotentialField:
    case Kind::Consensus: break;
    }
    return makeError(
        QStringLiteral("controller.kind"),
        QStringLiteral("controller kind '%1' is not built").arg(control::controllerKindName(settings.kind)));
}

} // namespace swarm::engine

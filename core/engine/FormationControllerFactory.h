#pragma once

#include "control/FormationController.h"
#include "engine/FormationLoop.h"
#include "formation/FormationSpec.h"
#include "util/Result.h"
#include "vehicle/VehicleParameters.h"

#include <memory>

namespace swarm::engine {

/// The formation controller of settings.kind for `drones` drones (docs/controller.md, "In the
/// loop"). `flown` is the formation as the members fly it (engine::FormationManager): the
/// controllers that need the taxonomy's interaction graph, leader or anchors read them there,
/// numbered by member. The Error names the settings field that is out of range, or the kind when
/// this build has no such controller.
Result<std::unique_ptr<control::FormationController>> makeFormationController(
    const FormationLoop::Settings &settings, const formation::FormationSpec &flown, int drones,
    const vehicle::VehicleParameters &vehicle);

} // namespace swarm::engine

#pragma once

#include "engine/EngineSettings.h"
#include "mission/Mission.h"

namespace swarm::session {

/// The engine settings a mission asks for: its drones in order, its formation and controller,
/// and the engine defaults for everything a mission does not set.
engine::EngineSettings engineSettingsFor(const mission::Mission &mission);

/// The formation controller a mission's "controller" section asks for (also sent in flight, as
/// engine::SetControllerCommand, when the operator changes the settings).
engine::FormationLoop::Settings formationLoopSettingsFor(const mission::ControllerSettings &controller);

} // namespace swarm::session

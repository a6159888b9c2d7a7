#include "session/EngineConfiguration.h"

namespace swarm::session {

engine::EngineSettings engineSettingsFor(const mission::Mission &mission)
{
    engine::EngineSettings s;
    for (const mission::DroneEntry &d : mission.drones)
        s.drones.push_back({d.name, d.rigidBodyId, d.vehicleParameters, d.firmware, d.initialYaw});
    s.formation = mission.formation;
    s.safety = mission.safety;
    s.preflight = mission.preflight;
    s.controller = formationLoopSettingsFor(mission.controller);
    return s;
}

engine::FormationLoop::Settings formationLoopSettingsFor(const mission::ControllerSettings &controller)
{
    engine::FormationLoop::Settings s;
    s.problem = controller.problem;
    s.solver = controller.cgmres;
    s.biasGain = controller.biasGain;
    s.biasRadius = controller.biasRadius;
    s.safetyFilter = controller.safetyFilter;
    s.kind = controller.kind;
    s.decentralized = controller.decentralized;
    s.potentialField = controller.potentialField;
    s.consensus = controller.consensus;
    return s;
}

} // namespace swarm::session

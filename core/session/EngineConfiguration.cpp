#include "session/EngineConfiguration.h"

namespace swarm::session {

engine::EngineSettings engineSettingsFor(const mission::Mission &mission)
{
    engine::EngineSettings s;
    for (const mission::DroneEntry &d : mission.drones)
        s.drones.push_back({d.name, d.rigidBodyId, d.vehicleParameters, d.firmware});
    s.formation = mission.formation;
    s.safety = mission.safety;
    const mission::ControllerSettings &c = mission.controller;
    s.controller.problem = c.problem;
    s.controller.solver = c.cgmres;
    s.controller.biasGain = c.biasGain;
    s.controller.biasRadius = c.biasRadius;
    s.controller.useMpc = c.kind == mission::ControllerKind::CentralizedMpc;
    return s;
}

} // namespace swarm::session

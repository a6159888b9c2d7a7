#include "control/HoverPidFormation.h"

#include <QtGlobal>

namespace swarm::control {

HoverPidFormation::HoverPidFormation(int drones, double mass)
    : m_pids(static_cast<std::size_t>(drones), HoverPidController(mass))
{}

ControllerTick HoverPidFormation::step(double, double dt, std::span<const ControlledDrone> drones,
                                       std::span<ControlCommand> out)
{
    Q_ASSERT(drones.size() == out.size() && drones.size() == m_pids.size());
    for (std::size_t i = 0; i < drones.size(); ++i) {
        const ControlledDrone &d = drones[i];
        out[i].force = m_pids[i].update(d.position, d.velocity, d.referencePosition, d.referenceVelocity, dt);
        out[i].yawRate = 0.0;
        out[i].valid = true;
    }
    return {};
}

void HoverPidFormation::reset()
{
    for (HoverPidController &pid : m_pids)
        pid.reset();
}

} // namespace swarm::control

#pragma once

#include "control/FormationController.h"
#include "control/HoverPidController.h"

#include <vector>

namespace swarm::control {

/// The mission's "hover_pid" controller: every drone flies its slot reference with its own
/// HoverPidController, no coupling, no solver, yaw rate 0. A baseline for comparisons and the
/// controller of tests that need no MPC. Every command is valid.
class HoverPidFormation final : public FormationController
{
public:
    HoverPidFormation(int drones, double mass);

    int droneCount() const override { return static_cast<int>(m_pids.size()); }
    ControllerTick step(double t, double dt, std::span<const ControlledDrone> drones,
                        std::span<ControlCommand> out) override;
    void reset() override;

private:
    std::vector<HoverPidController> m_pids;
};

} // namespace swarm::control

#pragma once

#include "control/CgmresSettings.h"
#include "control/CgmresSolver.h"
#include "control/FormationController.h"
#include "control/FormationProblem.h"
#include "util/Result.h"

#include <memory>

namespace swarm::control {

/// The centralized formation MPC (thesis §4.4, docs/controller.md): one FormationProblem for the
/// whole swarm, one C/GMRES update per tick on the measured states. The solver starts from a
/// zero horizon at the hover input; when it rejects a step, every command of that tick is
/// invalid (the engine flies its fallback) and the next step starts again from a zero horizon at
/// the measured state.
class CentralizedMpc final : public FormationController
{
public:
    /// Validates both settings (the Error names the field). The solver keeps a reference into
    /// the problem, hence a unique_ptr.
    static Result<std::unique_ptr<CentralizedMpc>> create(int drones, const FormationProblemSettings &problem,
                                                          const CgmresSettings &solver);

    int droneCount() const override { return m_problem.droneCount(); }
    ControllerTick step(double t, double dt, std::span<const ControlledDrone> drones,
                        std::span<ControlCommand> out) override;
    void reset() override { m_initialised = false; }

private:
    explicit CentralizedMpc(FormationProblem problem);

    FormationProblem m_problem;
    std::unique_ptr<CgmresSolver> m_solver;
    Eigen::VectorXd m_state;
    Eigen::VectorXd m_hover;
    bool m_initialised = false;
};

} // namespace swarm::control

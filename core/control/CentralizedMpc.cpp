#include "control/CentralizedMpc.h"

#include <QtGlobal>

namespace swarm::control {

Result<std::unique_ptr<CentralizedMpc>> CentralizedMpc::create(int drones, const FormationProblemSettings &problem,
                                                               const CgmresSettings &solver)
{
    Result<FormationProblem> created = FormationProblem::create(drones, problem);
    if (!created)
        return created.error();
    std::unique_ptr<CentralizedMpc> mpc(new CentralizedMpc(std::move(created).value()));
    // trustedResidual is per drone (docs/controller.md, 3. Parameters that work).
    Result<CgmresSolver> cgmres = CgmresSolver::create(mpc->m_problem, formationSolverSettings(solver, drones));
    if (!cgmres)
        return cgmres.error();
    mpc->m_solver = std::make_unique<CgmresSolver>(std::move(cgmres).value());
    return mpc;
}

CentralizedMpc::CentralizedMpc(FormationProblem problem)
    : m_problem(std::move(problem)), m_state(m_problem.nx()), m_hover(m_problem.hoverInput())
{}

ControllerTick CentralizedMpc::step(double t, double, std::span<const ControlledDrone> drones,
                                    std::span<ControlCommand> out)
{
    Q_ASSERT(drones.size() == out.size() && static_cast<int>(drones.size()) == droneCount());
    for (std::size_t i = 0; i < drones.size(); ++i) {
        const ControlledDrone &d = drones[i];
        const int drone = static_cast<int>(i);
        FormationProblem::packState(drone, d.position, d.velocity, d.yaw, m_state);
        m_problem.setReference(drone, d.referencePosition, d.referenceVelocity, d.referenceYaw, t);
    }
    m_problem.updateNeighbours(m_state);

    ControllerTick tick;
    if (!m_initialised) {
        tick.report = m_solver->initializeZeroHorizon(t, m_state, m_hover);
        m_initialised = tick.report.accepted();
    }
    if (m_initialised)
        tick.report = m_solver->update(t, m_state);
    const bool accepted = tick.report.accepted();
    m_initialised = accepted; // a rejected step: start again from the measured state next tick

    const ConstVectorRef u = m_solver->input();
    for (std::size_t i = 0; i < out.size(); ++i) {
        const int drone = static_cast<int>(i);
        out[i].valid = accepted;
        out[i].force = accepted ? m_problem.force(u, drone) : Eigen::Vector3d::Zero();
        out[i].yawRate = accepted ? m_problem.yawRate(u, drone) : 0.0;
    }
    tick.invalidDrones = accepted ? 0 : static_cast<int>(out.size());
    return tick;
}

} // namespace swarm::control

#include "engine/FormationLoop.h"

#include "engine/RpytOutput.h"

#include <chrono>

namespace swarm::engine {

Result<std::unique_ptr<FormationLoop>> FormationLoop::create(std::size_t droneCount,
                                                             const vehicle::VehicleParameters &vehicle,
                                                             vehicle::FirmwareVersion firmware,
                                                             const Settings &settings,
                                                             std::unique_ptr<formation::ReferenceGenerator> formation)
{
    const int drones = static_cast<int>(droneCount);
    if (!formation || formation->droneCount() != drones)
        return makeError(QStringLiteral("formation"),
            QStringLiteral("expected a formation for %1 drones").arg(drones));
    Result<control::FormationProblem> problem = control::FormationProblem::create(drones, settings.problem);
    if (!problem)
        return problem.error();
    std::unique_ptr<FormationLoop> loop(
        new FormationLoop(droneCount, vehicle, firmware, settings, std::move(problem).value(), std::move(formation)));
    Result<control::CgmresSolver> solver =
        control::CgmresSolver::create(loop->m_problem, control::formationSolverSettings(settings.solver, drones));
    if (!solver)
        return solver.error();
    loop->m_solver = std::make_unique<control::CgmresSolver>(std::move(solver).value());
    Result<control::CollisionSafetyFilter> safety = control::CollisionSafetyFilter::create(
        drones, settings.safetyFilter, settings.problem.collisionRadius, settings.problem.mass,
        settings.problem.gravity, settings.problem.maxTilt);
    if (!safety)
        return safety.error();
    loop->m_safety = std::make_unique<control::CollisionSafetyFilter>(std::move(safety).value());
    return loop;
}

FormationLoop::FormationLoop(std::size_t droneCount, const vehicle::VehicleParameters &vehicle,
                             vehicle::FirmwareVersion firmware, const Settings &settings,
                             control::FormationProblem problem,
                             std::unique_ptr<formation::ReferenceGenerator> formation)
    : m_thrustMap(vehicle, firmware), m_problem(std::move(problem)), m_formation(std::move(formation)),
      m_swarm(droneCount), m_references(droneCount), m_fallback(droneCount, control::HoverPidController(vehicle.mass)),
      m_bias(
          droneCount,
          ForceBiasEstimator(vehicle.mass, settings.biasGain, ForceBiasEstimator::kDefaultLimit, settings.biasRadius)),
      m_last(droneCount), m_measured(droneCount), m_commands(droneCount), m_state(m_problem.nx()),
      m_useMpc(settings.useMpc)
{
}

void FormationLoop::measure()
{
    for (std::size_t i = 0; i < m_swarm.size(); ++i) {
        const DroneEstimate &e = m_estimates[i];
        m_swarm[i] = {e.position, e.velocity, e.yaw};
        control::FormationProblem::packState(static_cast<int>(i), e.position, e.velocity, e.yaw, m_state);
    }
    m_formation->references(m_swarm, m_mission, m_references);
}

const FormationTick &FormationLoop::step(double t, double dt, std::span<const DroneEstimate> estimates)
{
    Q_ASSERT(estimates.size() == m_last.size());
    m_estimates = estimates;
    compute(t, dt);
    return m_tick;
}

void FormationLoop::compute(double t, double dt)
{
    measure();
    for (std::size_t i = 0; i < m_references.size(); ++i)
        m_problem.setReference(static_cast<int>(i), m_references[i].position, m_references[i].velocity, m_mission.yaw, t);
    m_problem.updateNeighbours(m_state);

    const auto start = std::chrono::steady_clock::now();
    if (!m_useMpc) {
        for (std::size_t i = 0; i < m_references.size(); ++i) {
            const DroneEstimate &e = m_estimates[i];
            m_commands[i] = {
                m_fallback[i].update(e.position, e.velocity, m_references[i].position, m_references[i].velocity, dt),
                0.0, true};
        }
        m_tick.fallback = false;
        m_tick.solveMicroseconds = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
        output();
        return;
    }
    if (!m_initialised) {
        m_tick.report = m_solver->initializeZeroHorizon(t, m_state, m_problem.hoverInput());
        m_initialised = m_tick.report.accepted();
    }
    if (m_initialised)
        m_tick.report = m_solver->update(t, m_state);
    m_tick.solveMicroseconds = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();

    m_tick.fallback = !m_tick.report.accepted() || m_injectedRejections > 0;
    if (m_injectedRejections > 0)
        --m_injectedRejections;
    if (m_tick.fallback) {
        ++m_consecutiveRejections;
        m_initialised = false; // start again from the measured state on the next tick
    } else {
        m_consecutiveRejections = 0;
    }

    const control::ConstVectorRef u = m_solver->input();
    for (std::size_t i = 0; i < m_references.size(); ++i) {
        const DroneEstimate &e = m_estimates[i];
        const int drone = static_cast<int>(i);
        Eigen::Vector3d force;
        double yawRate = 0.0;
        if (m_tick.fallback) {
            force = m_fallback[i].update(e.position, e.velocity, m_references[i].position, m_references[i].velocity, dt);
        } else {
            m_fallback[i].reset();
            force = m_problem.force(u, drone) + m_bias[i].update(m_references[i].position - e.position, m_references[i].velocity - e.velocity, dt);
            yawRate = m_problem.yawRate(u, drone);
        }
        m_commands[i] = {force, yawRate, true};
    }
    output();
}

void FormationLoop::output()
{
    for (std::size_t i = 0; i < m_commands.size(); ++i) {
        const DroneEstimate &e = m_estimates[i];
        m_measured[i].position = e.position;
        m_measured[i].velocity = e.velocity;
        m_measured[i].yaw = e.yaw;
    }
    m_safety->apply(m_measured, m_commands);
    for (std::size_t i = 0; i < m_commands.size(); ++i)
        m_last[i] = rpytForForce(m_commands[i].force, m_estimates[i].yaw, m_commands[i].yawRate,
                                 m_problem.settings().maxTilt, m_thrustMap);
}

} // namespace swarm::engine

#include "engine/FormationLoop.h"

#include "engine/RpytOutput.h"

#include <chrono>

namespace swarm::engine {

Result<std::unique_ptr<FormationLoop>> FormationLoop::create(std::size_t droneCount, std::size_t maxObstacles,
                                                             const vehicle::VehicleParameters &vehicle,
                                                             vehicle::FirmwareVersion firmware,
                                                             const Settings &settings,
                                                             std::unique_ptr<formation::ReferenceGenerator> formation,
                                                             std::unique_ptr<control::FormationController> controller)
{
    const int drones = static_cast<int>(droneCount);
    if (!formation || formation->droneCount() != drones)
        return makeError(QStringLiteral("formation"), QStringLiteral("expected a formation for %1 drones").arg(drones));
    if (!controller || controller->droneCount() != drones)
        return makeError(QStringLiteral("controller"),
                         QStringLiteral("expected a formation controller for %1 drones").arg(drones));
    Result<control::CollisionSafetyFilter> safety = control::CollisionSafetyFilter::create(
        drones, static_cast<int>(maxObstacles), settings.safetyFilter, settings.problem.collisionRadius,
        settings.problem.mass, settings.problem.gravity, settings.problem.maxTilt);
    if (!safety)
        return safety.error();
    return std::unique_ptr<FormationLoop>(new FormationLoop(droneCount, vehicle, firmware, settings,
                                                            std::move(formation), std::move(controller),
                                                            std::move(safety).value()));
}

FormationLoop::FormationLoop(std::size_t droneCount, const vehicle::VehicleParameters &vehicle,
                             vehicle::FirmwareVersion firmware, const Settings &settings,
                             std::unique_ptr<formation::ReferenceGenerator> formation,
                             std::unique_ptr<control::FormationController> controller,
                             control::CollisionSafetyFilter safety)
    : m_thrustMap(vehicle, firmware), m_maxTilt(settings.problem.maxTilt),
      // The hover PID has an integral of its own; the bias would integrate the same error twice.
      m_biasOn(settings.kind != control::ControllerKind::HoverPid), m_formation(std::move(formation)),
      m_controller(std::move(controller)), m_safety(std::move(safety)), m_swarm(droneCount), m_references(droneCount),
      m_inputs(droneCount), m_commands(droneCount), m_fallback(droneCount, control::HoverPidController(vehicle.mass)),
      m_bias(
          droneCount,
          ForceBiasEstimator(vehicle.mass, settings.biasGain, ForceBiasEstimator::kDefaultLimit, settings.biasRadius)),
      m_last(droneCount)
{}

const FormationTick &FormationLoop::step(double t, double dt, std::span<const DroneEstimate> estimates,
                                         std::span<const control::SafetyObstacle> obstacles)
{
    Q_ASSERT(estimates.size() == m_last.size());
    m_estimates = estimates;
    measure();
    runController(t, dt);
    fallBack(dt);
    writeSetpoints(obstacles);
    return m_tick;
}

void FormationLoop::measure()
{
    for (std::size_t i = 0; i < m_swarm.size(); ++i) {
        const DroneEstimate &e = m_estimates[i];
        m_swarm[i] = {e.position, e.velocity, e.yaw};
    }
    m_formation->references(m_swarm, m_mission, m_references);
    for (std::size_t i = 0; i < m_inputs.size(); ++i) {
        const DroneEstimate &e = m_estimates[i];
        m_inputs[i] = {e.position,   e.velocity, e.yaw, m_references[i].position, m_references[i].velocity,
                       m_mission.yaw};
    }
}

void FormationLoop::runController(double t, double dt)
{
    const auto start = std::chrono::steady_clock::now();
    const control::ControllerTick tick = m_controller->step(t, dt, m_inputs, m_commands);
    m_tick.solveMicroseconds =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    m_tick.report = tick.report;
    m_tick.shareMessages = tick.shareMessages;
    m_tick.sharesLost = tick.sharesLost;

    bool rejected = tick.invalidDrones > 0;
    if (m_injectedRejections > 0) {
        --m_injectedRejections;
        rejected = true;
        for (control::ControlCommand &c : m_commands)
            c.valid = false;
        m_controller->reset(); // as after a rejection of its own: start again from the measured state
    }
    m_tick.fallback = rejected;
    m_consecutiveRejections = rejected ? m_consecutiveRejections + 1 : 0;
}

void FormationLoop::fallBack(double dt)
{
    for (std::size_t i = 0; i < m_commands.size(); ++i) {
        control::ControlCommand &c = m_commands[i];
        const control::ControlledDrone &d = m_inputs[i];
        if (!c.valid) {
            c.force = m_fallback[i].update(d.position, d.velocity, d.referencePosition, d.referenceVelocity, dt);
            c.yawRate = 0.0;
            continue;
        }
        m_fallback[i].reset();
        if (m_biasOn)
            c.force += m_bias[i].update(d.referencePosition - d.position, d.referenceVelocity - d.velocity, dt);
    }
}

void FormationLoop::writeSetpoints(std::span<const control::SafetyObstacle> obstacles)
{
    m_safety.apply(m_inputs, m_commands, obstacles);
    for (std::size_t i = 0; i < m_commands.size(); ++i)
        m_last[i] = rpytForForce(m_commands[i].force, m_inputs[i].yaw, m_commands[i].yawRate, m_maxTilt, m_thrustMap);
}

} // namespace swarm::engine

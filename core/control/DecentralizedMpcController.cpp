#include "control/DecentralizedMpcController.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>

namespace swarm::control {

namespace {

/// The worse of two reports: by status (Ok < Untrusted < every rejection), then by residual.
bool worse(const CgmresReport &a, const CgmresReport &b)
{
    if (a.status != b.status)
        return static_cast<int>(a.status) > static_cast<int>(b.status);
    return a.optimalityResidual > b.optimalityResidual;
}

} // namespace

Result<std::unique_ptr<DecentralizedMpcController>> DecentralizedMpcController::create(int drones,
    const FormationProblemSettings &problem, const CgmresSettings &solver, const DecentralizedMpcSettings &settings)
{
    if (drones < 1 || drones > 1024)
        return makeError(QStringLiteral("DecentralizedMpcController.drones"),
                         QStringLiteral("expected 1-1024 drones, got %1").arg(drones));
    if (Status valid = settings.validate(); !valid)
        return valid.error();
    if (Status valid = validate(solver); !valid)
        return valid.error();
    Result<TrajectoryShareStore> shares = TrajectoryShareStore::create(drones, solver.horizonSteps + 1, settings);
    if (!shares)
        return shares.error();
    Result<DroneFormationProblem> prototype = DroneFormationProblem::create(drones - 1, problem);
    if (!prototype)
        return prototype.error();
    std::unique_ptr<DecentralizedMpcController> controller(
        new DecentralizedMpcController(drones, problem, settings, std::move(shares).value()));
    controller->m_horizonSteps = solver.horizonSteps;
    for (int i = 0; i < drones; ++i) {
        auto drone = std::make_unique<Drone>(prototype.value());
        drone->sensed.reserve(static_cast<std::size_t>(drones - 1));
        drone->hover = drone->problem.hoverInput();
        Result<CgmresSolver> created = CgmresSolver::create(drone->problem, solver);
        if (!created)
            return created.error();
        drone->solver = std::make_unique<CgmresSolver>(std::move(created).value());
        controller->m_drones.push_back(std::move(drone));
    }
    return controller;
}

DecentralizedMpcController::DecentralizedMpcController(int drones, const FormationProblemSettings &problem,
                                                       const DecentralizedMpcSettings &settings,
                                                       TrajectoryShareStore shares)
    : m_settings(settings),
      m_sensing2(settings.sensingRadius * settings.sensingRadius),
      m_culling2(problem.neighbourCulling ? problem.neighbourRadius() * problem.neighbourRadius()
                                          : std::numeric_limits<double>::infinity()),
      m_perceived(static_cast<std::size_t>(drones), PredictedTrajectory(1)),
      m_shares(std::move(shares)),
      // More threads than drones would only wait at the barriers.
      m_pool(std::min(drones, settings.workers > 0
                                  ? settings.workers
                                  : std::max(1, static_cast<int>(std::thread::hardware_concurrency()))))
{
    m_drones.reserve(static_cast<std::size_t>(drones));
}

DecentralizedMpcController::~DecentralizedMpcController() = default;

void DecentralizedMpcController::reset()
{
    for (const std::unique_ptr<Drone> &d : m_drones)
        d->initialised = false;
    m_shares.reset(m_nextTick);
}

ControllerTick DecentralizedMpcController::step(double t, double, std::span<const ControlledDrone> drones,
                                                std::span<ControlCommand> out)
{
    assert(drones.size() == m_drones.size() && out.size() == m_drones.size());
    m_tick = m_nextTick++;
    m_time = t;
    m_inputs = drones;
    for (std::size_t j = 0; j < drones.size(); ++j)
        m_perceived[j].setConstantVelocity(t, drones[j].position, drones[j].velocity);

    m_pool.run(*this, droneCount());

    ControllerTick tick;
    bool first = true;
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        const Drone &d = *m_drones[i];
        out[i] = d.command;
        tick.invalidDrones += d.command.valid ? 0 : 1;
        tick.shareMessages += d.delivered;
        tick.sharesLost += d.lost;
        if (first || worse(d.report, tick.report))
            tick.report = d.report;
        first = false;
    }
    return tick;
}

void DecentralizedMpcController::run(int drone)
{
    const auto start = std::chrono::steady_clock::now();
    solve(drone);
    m_drones[static_cast<std::size_t>(drone)]->micros =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
}

void DecentralizedMpcController::solve(int i)
{
    Drone &d = *m_drones[static_cast<std::size_t>(i)];
    const ControlledDrone &me = m_inputs[static_cast<std::size_t>(i)];
    const double t = m_time;
    DroneFormationProblem::packState(me.position, me.velocity, me.yaw, d.state);
    d.problem.setReference(me.referencePosition, me.referenceVelocity, me.referenceYaw, t, me.yaw);

    // Local perception (thesis §4.2): only the drones measured within the sensing radius (the
    // nearest maxNeighbours of them, if set) are neighbours; of those, pair culling keeps the ones
    // that can come within R_r over the horizon for the collision terms.
    d.sensed.clear(); // keeps the capacity reserved in create()
    for (int j = 0; j < droneCount(); ++j) {
        const double distance2 = (m_inputs[static_cast<std::size_t>(j)].position - me.position).squaredNorm();
        if (j != i && distance2 < m_sensing2)
            d.sensed.emplace_back(distance2, j);
    }
    const std::size_t limit = static_cast<std::size_t>(m_settings.maxNeighbours);
    if (limit > 0 && d.sensed.size() > limit) {
        // Pairs compare by distance, then index: the same set whatever the order found.
        std::nth_element(d.sensed.begin(), d.sensed.begin() + static_cast<std::ptrdiff_t>(limit), d.sensed.end());
        d.sensed.resize(limit);
    }
    d.problem.clearNeighbours();
    d.delivered = 0;
    d.lost = 0;
    for (const auto &[distance2, j] : d.sensed) {
        const TrajectoryShareStore::Delivery delivery = m_shares.receive(i, j, m_tick);
        d.delivered += delivery.delivered ? 1 : 0;
        d.lost += delivery.lost ? 1 : 0;
        if (distance2 < m_culling2)
            d.problem.addNeighbour(delivery.share ? *delivery.share : m_perceived[static_cast<std::size_t>(j)]);
    }

    if (!d.initialised) {
        d.report = d.solver->initializeZeroHorizon(t, d.state, d.hover);
        d.initialised = d.report.accepted();
    }
    if (d.initialised)
        d.report = d.solver->update(t, d.state);
    const bool valid = d.initialised && d.report.accepted();
    if (!valid)
        d.initialised = false; // start again from the measured state next tick

    ControlCommand &c = d.command;
    c.valid = valid;
    if (valid) {
        const ConstVectorRef u = d.solver->input();
        c.force = d.problem.force(u);
        c.yawRate = u(3);
    } else {
        c.force = Eigen::Vector3d(0.0, 0.0, d.problem.settings().mass * d.problem.settings().gravity);
        c.yawRate = 0.0;
    }

    PredictedTrajectory &share = m_shares.outbox(i, m_tick);
    if (valid)
        publish(d, t, share);
    else
        share.setConstantVelocity(t, me.position, me.velocity);
}

// The plan from the measured state under the new input sequence, on the solver's own grid
// (forward Euler, dtau = T(t) / N, as SingleShootingResidual predicts it): what the drone will fly
// from now, since input() is applied right away.
void DecentralizedMpcController::publish(const Drone &d, double t, PredictedTrajectory &share) const
{
    const double g = d.problem.settings().gravity;
    const int n = m_horizonSteps;
    const double dtau = d.solver->horizonLength(t) / n;
    share.beginGrid(t, dtau, n + 1);
    double x[6];
    for (int k = 0; k < 6; ++k)
        x[k] = d.state(k);
    const double *U = d.solver->solution().data();
    for (int k = 0; k <= n; ++k) {
        share.setPoint(k, x);
        if (k == n)
            break;
        const double *u = U + DroneFormationProblem::kInputs * k;
        for (int a = 0; a < 3; ++a)
            x[a] += dtau * x[3 + a];
        x[3] += dtau * u[0];
        x[4] += dtau * u[1];
        x[5] += dtau * (u[2] - g);
    }
    share.setEndVelocity(x + 3);
}

} // namespace swarm::control

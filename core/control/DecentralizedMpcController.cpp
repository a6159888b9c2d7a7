#include "control/DecentralizedMpcController.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>

namespace swarm::control {

namespace {

/// [m] How far this tick's residual evaluations can move the plan: they all use the current U
/// perturbed by h = 1e-6 along unit or U-dot directions, i.e. micrometres to millimetres. A
/// neighbour farther than R_r + this from the plan at every grid point has a collision term of
/// exactly zero in every evaluation of the update, so leaving it out changes no bit.
constexpr double kPlanMargin = 0.05;

/// The worse of two reports: by status (Ok < Untrusted < every rejection), then by residual.
bool worse(const CgmresReport &a, const CgmresReport &b)
{
    if (a.status != b.status)
        return static_cast<int>(a.status) > static_cast<int>(b.status);
    return a.optimalityResidual > b.optimalityResidual;
}

} // namespace

Result<std::unique_ptr<DecentralizedMpcController>> DecentralizedMpcController::create(
    int drones, const FormationProblemSettings &problem, const CgmresSettings &solver,
    const DecentralizedMpcSettings &settings)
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
        drone->plan = Eigen::Matrix3Xd::Zero(3, solver.horizonSteps + 1);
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
    : m_settings(settings), m_sensing2(settings.sensingRadius * settings.sensingRadius),
      m_culling2(problem.neighbourCulling ? problem.neighbourRadius() * problem.neighbourRadius()
                                          : std::numeric_limits<double>::infinity()),
      m_reach2((problem.collisionRadius + kPlanMargin) * (problem.collisionRadius + kPlanMargin)),
      m_perceived(static_cast<std::size_t>(drones), PredictedTrajectory(1)), m_shares(std::move(shares)),
      // More threads than drones would only wait at the barriers.
      m_pool(std::min(drones,
                      settings.workers > 0 ? settings.workers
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
    if (!d.initialised) {
        d.report = d.solver->initializeZeroHorizon(t, d.state, d.hover);
        d.initialised = d.report.accepted();
    }
    // The plan this update's evaluations start from: the current U from the measured state.
    const double dtau = d.solver->horizonLength(t) / m_horizonSteps;
    rollout(d, dtau);

    d.problem.clearNeighbours();
    d.delivered = 0;
    d.lost = 0;
    for (const auto &[distance2, j] : d.sensed) {
        const TrajectoryShareStore::Delivery delivery = m_shares.receive(i, j, m_tick);
        d.delivered += delivery.delivered ? 1 : 0;
        d.lost += delivery.lost ? 1 : 0;
        const PredictedTrajectory &neighbour =
            delivery.share ? *delivery.share : m_perceived[static_cast<std::size_t>(j)];
        if (distance2 < m_culling2 && reaches(d, neighbour, t, dtau))
            d.problem.addNeighbour(neighbour);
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

// The plan from the measured state under the solver's U, on the solver's own grid (forward Euler,
// dtau = T(t) / N, as SingleShootingResidual predicts it).
void DecentralizedMpcController::rollout(Drone &d, double dtau) const
{
    const double g = d.problem.settings().gravity;
    double x[6];
    for (int k = 0; k < 6; ++k)
        x[k] = d.state(k);
    const double *U = d.solver->solution().data();
    double *plan = d.plan.data();
    for (int k = 0; k <= m_horizonSteps; ++k) {
        plan[3 * k] = x[0];
        plan[3 * k + 1] = x[1];
        plan[3 * k + 2] = x[2];
        if (k == m_horizonSteps)
            break;
        const double *u = U + DroneFormationProblem::kInputs * k;
        for (int a = 0; a < 3; ++a)
            x[a] += dtau * x[3 + a];
        x[3] += dtau * u[0];
        x[4] += dtau * u[1];
        x[5] += dtau * (u[2] - g);
    }
    d.planEndVelocity = Eigen::Vector3d(x[3], x[4], x[5]);
}

bool DecentralizedMpcController::reaches(const Drone &d, const PredictedTrajectory &neighbour, double t,
                                         double dtau) const
{
    const double *plan = d.plan.data();
    for (int k = 0; k <= m_horizonSteps; ++k) {
        double p[3];
        neighbour.position(t + dtau * k, p);
        const double dx = plan[3 * k] - p[0], dy = plan[3 * k + 1] - p[1], dz = plan[3 * k + 2] - p[2];
        if (dx * dx + dy * dy + dz * dz < m_reach2)
            return true;
    }
    return false;
}

// What the drone will fly from now (input() is applied right away): the new U's plan.
void DecentralizedMpcController::publish(Drone &d, double t, PredictedTrajectory &share) const
{
    const double dtau = d.solver->horizonLength(t) / m_horizonSteps;
    rollout(d, dtau);
    share.beginGrid(t, dtau, m_horizonSteps + 1);
    for (int k = 0; k <= m_horizonSteps; ++k)
        share.setPoint(k, d.plan.data() + 3 * k);
    share.setEndVelocity(d.planEndVelocity.data());
}

} // namespace swarm::control

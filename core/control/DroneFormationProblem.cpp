#include "control/DroneFormationProblem.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace swarm::control {

namespace {

inline double excessOver(double v)
{
    return v > 0.0 ? v : 0.0;
}

/// Q_p |p - p_ref|^2 + Q_v |v - v_ref|^2 + Q_psi (psi - psi_ref)^2 of one drone's state x = [p, v, psi]:
/// the tracking part of the stage cost (Q weights) and the terminal cost (S weights).
double trackingCost(const double *x, const double *ref, double positionWeight, double velocityWeight, double yawWeight)
{
    double cost = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double ep = x[k] - ref[k], ev = x[3 + k] - ref[3 + k];
        cost += positionWeight * ep * ep + velocityWeight * ev * ev;
    }
    const double epsi = x[6] - ref[6];
    return cost + yawWeight * epsi * epsi;
}

} // namespace

Result<DroneFormationProblem> DroneFormationProblem::create(int maxNeighbours, const FormationProblemSettings &settings)
{
    if (maxNeighbours < 0 || maxNeighbours > 4095)
        return makeError(QStringLiteral("DroneFormationProblem.maxNeighbours"),
                         QStringLiteral("expected 0-4095 neighbours, got %1").arg(maxNeighbours));
    if (Status valid = settings.validate(); !valid)
        return valid.error();
    return DroneFormationProblem(maxNeighbours, settings);
}

DroneFormationProblem::DroneFormationProblem(int maxNeighbours, const FormationProblemSettings &settings)
    : m_settings(settings), m_tiltBound2(std::pow(settings.gravity * settings.maxTilt, 2)),
      m_radius2(settings.collisionRadius * settings.collisionRadius),
      m_neighbours(static_cast<std::size_t>(maxNeighbours), nullptr)
{}

void DroneFormationProblem::setReference(const Eigen::Vector3d &position, const Eigen::Vector3d &velocity, double yaw,
                                         double t0, double measuredYaw)
{
    for (int k = 0; k < 3; ++k) {
        m_reference[k] = position(k);
        // §6.8: without a speed reference the velocity is driven to 0 whatever was given.
        m_reference[3 + k] = m_settings.speedReference ? velocity(k) : 0.0;
    }
    constexpr double turn = 2.0 * std::numbers::pi;
    m_reference[6] = yaw + turn * std::round((measuredYaw - yaw) / turn);
    m_reference[7] = t0;
}

void DroneFormationProblem::addNeighbour(const PredictedTrajectory &neighbour)
{
    assert(m_count < maxNeighbours());
    m_neighbours[static_cast<std::size_t>(m_count++)] = &neighbour;
}

void DroneFormationProblem::packState(const Eigen::Vector3d &p, const Eigen::Vector3d &v, double yaw, VectorRef x)
{
    assert(x.size() == kStates);
    x.head<3>() = p;
    x.segment<3>(3) = v;
    x(6) = yaw;
}

void DroneFormationProblem::referenceState(double t, double *out) const
{
    const double elapsed = t - m_reference[7];
    for (int k = 0; k < 3; ++k) {
        out[k] = m_reference[k] + m_reference[3 + k] * elapsed; // v_ref is 0 without speed reference
        out[3 + k] = m_reference[3 + k];
    }
    out[6] = m_reference[6];
}

void DroneFormationProblem::dynamics(double, const ConstVectorRef &x, const ConstVectorRef &u, VectorRef dx) const
{
    const double *xi = x.data(), *ui = u.data();
    double *d = dx.data();
    d[0] = xi[3];
    d[1] = xi[4];
    d[2] = xi[5];
    d[3] = ui[0];
    d[4] = ui[1];
    d[5] = ui[2] - m_settings.gravity;
    d[6] = ui[3];
}

double DroneFormationProblem::stageCost(double t, const ConstVectorRef &x, const ConstVectorRef &u) const
{
    const FormationProblemSettings &s = m_settings;
    const double *xi = x.data(), *ui = u.data();
    double ref[kStates];
    referenceState(t, ref);
    const double az = ui[2] - s.gravity;
    double cost = trackingCost(xi, ref, s.positionWeight, s.velocityWeight, s.yawWeight)
        + s.accelerationWeight * (ui[0] * ui[0] + ui[1] * ui[1] + az * az) + s.yawRateWeight * ui[3] * ui[3];
    const double tilt = excessOver(ui[0] * ui[0] + ui[1] * ui[1] - m_tiltBound2);
    cost += s.tiltWeight * tilt * tilt;
    for (int j = 0; j < m_count; ++j) {
        double pj[3];
        m_neighbours[static_cast<std::size_t>(j)]->position(t, pj);
        const double dx = xi[0] - pj[0], dy = xi[1] - pj[1], dz = xi[2] - pj[2];
        const double excess = excessOver(m_radius2 - (dx * dx + dy * dy + dz * dz));
        cost += s.collisionWeight * excess * excess;
    }
    return cost;
}

double DroneFormationProblem::terminalCost(double t, const ConstVectorRef &x) const
{
    const FormationProblemSettings &s = m_settings;
    const double *xi = x.data();
    double ref[kStates];
    referenceState(t, ref);
    return trackingCost(xi, ref, s.terminalPositionWeight, s.terminalVelocityWeight, s.terminalYawWeight);
}

void DroneFormationProblem::terminalGradient(double t, const ConstVectorRef &x, VectorRef phix) const
{
    const FormationProblemSettings &s = m_settings;
    const double *xi = x.data();
    double *g = phix.data();
    double ref[kStates];
    referenceState(t, ref);
    for (int k = 0; k < 3; ++k) {
        g[k] = 2.0 * s.terminalPositionWeight * (xi[k] - ref[k]);
        g[3 + k] = 2.0 * s.terminalVelocityWeight * (xi[3 + k] - ref[3 + k]);
    }
    g[6] = 2.0 * s.terminalYawWeight * (xi[6] - ref[6]);
}

// H_x = L_x + f_x^T lambda (f_x couples only p' = v: the v rows get lambda_p), plus the collision
// terms: d/dp gamma_r e^2 with e = R_r^2 - |p - p_j|^2 > 0 is -4 gamma_r e (p - p_j).
void DroneFormationProblem::stateGradient(double t, const double *x, const double *lambda, double *hx) const
{
    const FormationProblemSettings &s = m_settings;
    const double qp = 2.0 * s.positionWeight, qv = 2.0 * s.velocityWeight;
    const double elapsed = t - m_reference[7];
    for (int k = 0; k < 3; ++k) {
        hx[k] = qp * (x[k] - m_reference[k] - m_reference[3 + k] * elapsed);
        hx[3 + k] = qv * (x[3 + k] - m_reference[3 + k]) + lambda[k];
    }
    hx[6] = 2.0 * s.yawWeight * (x[6] - m_reference[6]);
    const double w = -4.0 * s.collisionWeight;
    for (int j = 0; j < m_count; ++j) {
        double pj[3];
        m_neighbours[static_cast<std::size_t>(j)]->position(t, pj);
        const double dx = x[0] - pj[0], dy = x[1] - pj[1], dz = x[2] - pj[2];
        const double excess = m_radius2 - (dx * dx + dy * dy + dz * dz);
        if (excess <= 0.0)
            continue;
        const double c = w * excess;
        hx[0] += c * dx;
        hx[1] += c * dy;
        hx[2] += c * dz;
    }
}

// H_u = 2 R (u - u_hover) + [lambda_v; lambda_psi] + the tilt term 4 gamma_u e a_xy (e > 0), as
// FormationProblem::inputGradientU for one drone.
void DroneFormationProblem::inputGradient(const double *u, const double *lambda, double *hu) const
{
    const FormationProblemSettings &s = m_settings;
    const double ra = 2.0 * s.accelerationWeight;
    const double tilt = 4.0 * s.tiltWeight * excessOver(u[0] * u[0] + u[1] * u[1] - m_tiltBound2);
    hu[0] = (ra + tilt) * u[0] + lambda[3];
    hu[1] = (ra + tilt) * u[1] + lambda[4];
    hu[2] = ra * (u[2] - s.gravity) + lambda[5];
    hu[3] = 2.0 * s.yawRateWeight * u[3] + lambda[6];
}

void DroneFormationProblem::hamiltonianGradientX(double t, const ConstVectorRef &x, const ConstVectorRef &,
                                                 const ConstVectorRef &lambda, VectorRef hx) const
{
    stateGradient(t, x.data(), lambda.data(), hx.data());
}

void DroneFormationProblem::hamiltonianGradientU(double, const ConstVectorRef &, const ConstVectorRef &u,
                                                 const ConstVectorRef &lambda, VectorRef hu) const
{
    inputGradient(u.data(), lambda.data(), hu.data());
}

void DroneFormationProblem::hamiltonianGradients(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                                                 const ConstVectorRef &lambda, VectorRef hx, VectorRef hu) const
{
    stateGradient(t, x.data(), lambda.data(), hx.data());
    inputGradient(u.data(), lambda.data(), hu.data());
}

} // namespace swarm::control

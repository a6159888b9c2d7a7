#include "control/FormationProblem.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace swarm::control {

namespace {

constexpr Eigen::Index kNx = FormationProblem::kStatesPerDrone;
constexpr Eigen::Index kNu = FormationProblem::kInputsPerDrone;

inline double positivePart(double v) { return v > 0.0 ? v : 0.0; }

} // namespace

Result<FormationProblem> FormationProblem::create(int drones, const FormationProblemSettings &settings)
{
    if (drones < 1 || drones > 4096)
        return makeError(QStringLiteral("FormationProblem.drones"),
                         QStringLiteral("expected 1-4096 drones, got %1").arg(drones));
    if (Status valid = settings.validate(); !valid)
        return valid.error();
    return FormationProblem(drones, settings);
}

FormationProblem::FormationProblem(int drones, const FormationProblemSettings &settings)
    : m_drones(drones),
      m_settings(settings),
      m_tiltBound2(std::pow(settings.gravity * settings.maxTilt, 2)),
      m_radius2(settings.collisionRadius * settings.collisionRadius),
      m_reference(Eigen::VectorXd::Zero(Eigen::Index(kReferenceStride) * drones)),
      m_yawReference(Eigen::VectorXd::Zero(drones))
{
    m_pairs.reserve(static_cast<std::size_t>(totalPairCount()));
    for (int i = 0; i < m_drones; ++i)
        for (int j = i + 1; j < m_drones; ++j)
            m_pairs.push_back({kNx * i, kNx * j});
}

void FormationProblem::setReference(int drone, const Eigen::Vector3d &position,
                                    const Eigen::Vector3d &velocity, double yaw, double t0)
{
    assert(drone >= 0 && drone < m_drones);
    double *ref = m_reference.data() + Eigen::Index(kReferenceStride) * drone;
    for (int k = 0; k < 3; ++k) {
        ref[k] = position(k);
        // §6.8: without a speed reference the velocity is driven to 0 whatever was given.
        ref[3 + k] = m_settings.speedReference ? velocity(k) : 0.0;
    }
    ref[6] = yaw;
    ref[7] = t0;
    m_yawReference(drone) = yaw;
}

void FormationProblem::referenceState(int drone, double t, double *out) const
{
    const double *ref = m_reference.data() + Eigen::Index(kReferenceStride) * drone;
    const double elapsed = t - ref[7];
    for (int k = 0; k < 3; ++k) {
        out[k] = ref[k] + ref[3 + k] * elapsed; // v_ref is 0 without speed reference
        out[3 + k] = ref[3 + k];
    }
    out[6] = ref[6];
}

Eigen::Vector3d FormationProblem::referencePosition(int drone, double t) const
{
    double ref[kNx];
    referenceState(drone, t, ref);
    return Eigen::Vector3d(ref[0], ref[1], ref[2]);
}

Eigen::Vector3d FormationProblem::referenceVelocity(int drone) const
{
    const double *ref = m_reference.data() + Eigen::Index(kReferenceStride) * drone;
    return Eigen::Vector3d(ref[3], ref[4], ref[5]);
}

void FormationProblem::updateNeighbours(const ConstVectorRef &x)
{
    assert(x.size() == nx());
    const double *px = x.data();
    // Yaw: move the reference by whole turns next to the measured yaw, so psi - psi_ref needs no
    // wrap inside the sweeps (a wrap there would cost a remainder() per drone and grid point).
    constexpr double turn = 2.0 * std::numbers::pi;
    for (int i = 0; i < m_drones; ++i) {
        const double given = m_yawReference(i);
        const double psi = px[kNx * i + 6];
        m_reference(Eigen::Index(kReferenceStride) * i + 6) = given + turn * std::round((psi - given) / turn);
    }

    m_pairs.clear(); // keeps the capacity reserved in the constructor
    const double radius = m_settings.neighbourRadius();
    const double radius2 = radius * radius;
    for (int i = 0; i < m_drones; ++i) {
        const double *pi = px + kNx * i;
        for (int j = i + 1; j < m_drones; ++j) {
            const double *pj = px + kNx * j;
            const double dx = pi[0] - pj[0], dy = pi[1] - pj[1], dz = pi[2] - pj[2];
            if (!m_settings.neighbourCulling || dx * dx + dy * dy + dz * dz < radius2)
                m_pairs.push_back({kNx * i, kNx * j});
        }
    }
}

void FormationProblem::packState(int drone, const Eigen::Vector3d &p, const Eigen::Vector3d &v,
                                 double yaw, VectorRef x)
{
    const Eigen::Index s = kNx * drone;
    assert(drone >= 0 && s + kNx <= x.size());
    x.segment<3>(s) = p;
    x.segment<3>(s + 3) = v;
    x(s + 6) = yaw;
}

Eigen::Vector3d FormationProblem::force(const ConstVectorRef &u, int drone) const
{
    // u holds the specific force a = f / m with gravity compensation included (hover a_z = g).
    return m_settings.mass * u.segment<3>(kNu * drone);
}

double FormationProblem::yawRate(const ConstVectorRef &u, int drone) const
{
    return u(kNu * drone + 3);
}

Eigen::VectorXd FormationProblem::hoverInput() const
{
    Eigen::VectorXd u = Eigen::VectorXd::Zero(nu());
    for (int i = 0; i < m_drones; ++i)
        u(kNu * i + 2) = m_settings.gravity;
    return u;
}

void FormationProblem::dynamics(double, const ConstVectorRef &x, const ConstVectorRef &u,
                                VectorRef dx) const
{
    const double *px = x.data(), *pu = u.data();
    double *out = dx.data();
    const double g = m_settings.gravity;
    for (int i = 0; i < m_drones; ++i) {
        const double *xi = px + kNx * i, *ui = pu + kNu * i;
        double *di = out + kNx * i;
        di[0] = xi[3];
        di[1] = xi[4];
        di[2] = xi[5];
        di[3] = ui[0];
        di[4] = ui[1];
        di[5] = ui[2] - g;
        di[6] = ui[3];
    }
}

double FormationProblem::stageCost(double t, const ConstVectorRef &x, const ConstVectorRef &u) const
{
    const FormationProblemSettings &s = m_settings;
    const double *px = x.data(), *pu = u.data();
    double cost = 0.0;
    for (int i = 0; i < m_drones; ++i) {
        const double *xi = px + kNx * i, *ui = pu + kNu * i;
        double ref[kNx];
        referenceState(i, t, ref);
        for (int k = 0; k < 3; ++k) {
            const double ep = xi[k] - ref[k], ev = xi[3 + k] - ref[3 + k];
            cost += s.positionWeight * ep * ep + s.velocityWeight * ev * ev;
        }
        const double epsi = xi[6] - ref[6];
        const double az = ui[2] - s.gravity;
        cost += s.yawWeight * epsi * epsi
                + s.accelerationWeight * (ui[0] * ui[0] + ui[1] * ui[1] + az * az)
                + s.yawRateWeight * ui[3] * ui[3];
        const double tilt = positivePart(ui[0] * ui[0] + ui[1] * ui[1] - m_tiltBound2);
        cost += s.tiltWeight * tilt * tilt;
    }
    for (const Pair &pair : m_pairs) {
        const double *a = px + pair.a, *b = px + pair.b;
        const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
        const double excess = positivePart(m_radius2 - (dx * dx + dy * dy + dz * dz));
        cost += s.collisionWeight * excess * excess;
    }
    return cost;
}

double FormationProblem::terminalCost(double t, const ConstVectorRef &x) const
{
    const FormationProblemSettings &s = m_settings;
    const double *px = x.data();
    double cost = 0.0;
    for (int i = 0; i < m_drones; ++i) {
        const double *xi = px + kNx * i;
        double ref[kNx];
        referenceState(i, t, ref);
        for (int k = 0; k < 3; ++k) {
            const double ep = xi[k] - ref[k], ev = xi[3 + k] - ref[3 + k];
            cost += s.terminalPositionWeight * ep * ep + s.terminalVelocityWeight * ev * ev;
        }
        const double epsi = xi[6] - ref[6];
        cost += s.terminalYawWeight * epsi * epsi;
    }
    return cost;
}

void FormationProblem::terminalGradient(double t, const ConstVectorRef &x, VectorRef phix) const
{
    const FormationProblemSettings &s = m_settings;
    const double *px = x.data();
    double *out = phix.data();
    for (int i = 0; i < m_drones; ++i) {
        const double *xi = px + kNx * i;
        double *gi = out + kNx * i;
        double ref[kNx];
        referenceState(i, t, ref);
        for (int k = 0; k < 3; ++k) {
            gi[k] = 2.0 * s.terminalPositionWeight * (xi[k] - ref[k]);
            gi[3 + k] = 2.0 * s.terminalVelocityWeight * (xi[3 + k] - ref[3 + k]);
        }
        gi[6] = 2.0 * s.terminalYawWeight * (xi[6] - ref[6]);
    }
}

// H_x = L_x + f_x^T lambda; f_x couples only p' = v, so the v rows get lambda_p.
void FormationProblem::trackingGradientX(double t, const double *x, const double *lambda,
                                         double *hx) const
{
    const FormationProblemSettings &s = m_settings;
    const double qp = 2.0 * s.positionWeight, qv = 2.0 * s.velocityWeight, qpsi = 2.0 * s.yawWeight;
    // referenceState() inlined by hand: this loop runs (kmax + 3) N times per update.
    const double *refs = m_reference.data();
    for (int i = 0; i < m_drones; ++i) {
        const double *xi = x + kNx * i, *li = lambda + kNx * i, *ref = refs + kReferenceStride * i;
        double *hi = hx + kNx * i;
        const double elapsed = t - ref[7];
        for (int k = 0; k < 3; ++k) {
            hi[k] = qp * (xi[k] - ref[k] - ref[3 + k] * elapsed);
            hi[3 + k] = qv * (xi[3 + k] - ref[3 + k]) + li[k];
        }
        hi[6] = qpsi * (xi[6] - ref[6]);
    }
}

// d/dp_a gamma_r e^2 with e = R_r^2 - |p_a - p_b|^2 > 0:  -4 gamma_r e (p_a - p_b); opposite for b.
void FormationProblem::addCollisionGradient(const double *x, double *hx) const
{
    const double w = -4.0 * m_settings.collisionWeight;
    for (const Pair &pair : m_pairs) {
        const double *a = x + pair.a, *b = x + pair.b;
        const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
        const double excess = m_radius2 - (dx * dx + dy * dy + dz * dz);
        if (excess <= 0.0)
            continue;
        const double c = w * excess;
        double *ga = hx + pair.a, *gb = hx + pair.b;
        ga[0] += c * dx;
        ga[1] += c * dy;
        ga[2] += c * dz;
        gb[0] -= c * dx;
        gb[1] -= c * dy;
        gb[2] -= c * dz;
    }
}

// H_u = L_u + f_u^T lambda = 2 R (u - u_hover) + [lambda_v; lambda_psi] + tilt term, where
// d/da_x gamma_u e^2 with e = a_x^2 + a_y^2 - (g alpha_max)^2 > 0 is 4 gamma_u e a_x.
void FormationProblem::inputGradientU(const double *u, const double *lambda, double *hu) const
{
    const FormationProblemSettings &s = m_settings;
    const double ra = 2.0 * s.accelerationWeight, rr = 2.0 * s.yawRateWeight;
    const double wt = 4.0 * s.tiltWeight;
    for (int i = 0; i < m_drones; ++i) {
        const double *ui = u + kNu * i, *li = lambda + kNx * i;
        double *hi = hu + kNu * i;
        const double tilt = wt * positivePart(ui[0] * ui[0] + ui[1] * ui[1] - m_tiltBound2);
        hi[0] = (ra + tilt) * ui[0] + li[3];
        hi[1] = (ra + tilt) * ui[1] + li[4];
        hi[2] = ra * (ui[2] - s.gravity) + li[5];
        hi[3] = rr * ui[3] + li[6];
    }
}

void FormationProblem::hamiltonianGradientX(double t, const ConstVectorRef &x, const ConstVectorRef &,
                                            const ConstVectorRef &lambda, VectorRef hx) const
{
    trackingGradientX(t, x.data(), lambda.data(), hx.data());
    addCollisionGradient(x.data(), hx.data());
}

void FormationProblem::hamiltonianGradientU(double, const ConstVectorRef &, const ConstVectorRef &u,
                                            const ConstVectorRef &lambda, VectorRef hu) const
{
    inputGradientU(u.data(), lambda.data(), hu.data());
}

// Fused: one virtual call per grid point instead of two. H_x does not depend on u and H_u not on
// x (the model is linear and the penalties separate), so there is no shared intermediate; the
// gain is the call and a second pass over lambda.
void FormationProblem::hamiltonianGradients(double t, const ConstVectorRef &x, const ConstVectorRef &u,
                                            const ConstVectorRef &lambda, VectorRef hx,
                                            VectorRef hu) const
{
    trackingGradientX(t, x.data(), lambda.data(), hx.data());
    addCollisionGradient(x.data(), hx.data());
    inputGradientU(u.data(), lambda.data(), hu.data());
}

} // namespace swarm::control

#pragma once

// A test stand-in for the formation problem, shaped like it (docs/controller.md, 1.):
// per drone the state [p(3), v(3), psi] and the input [a(3), r], with
//   p' = v,  v' = a - g e_z,  psi' = r   (a is specific force, so inputs stay well scaled,
//                                         docs/controller.md; z up as in docs/architecture.md)
//   L  = 1/2 q_p |p - p_ref|^2 + 1/2 q_v |v|^2 + 1/2 q_psi (psi - psi_ref)^2
//      + 1/2 r_a |a - g e_z|^2 + 1/2 r_r r^2
//      + 1/2 w_c sum_pairs max(0, d_s^2 - |p_i - p_j|^2)^2                 (collision, thesis §4.4)
//      + 1/2 w_t sum_i max(0, a_x^2 + a_y^2 - tan^2(theta_max) a_z^2)^2    (tilt)
//   phi = 1/2 s_p |p - p_ref|^2 + 1/2 s_v |v|^2 + 1/2 s_psi (psi - psi_ref)^2.
// It is test code; the lead's formation problem replaces it.

#include "control/OptimalControlProblem.h"

#include <Eigen/Core>

#include <cmath>

namespace swarm::control::test {

class ToySwarmProblem final : public OptimalControlProblem
{
public:
    static constexpr Eigen::Index stateSize = 7;
    static constexpr Eigen::Index inputSize = 4;
    static constexpr double gravity = 9.81;

    double qp = 1.0, qv = 1.0, qpsi = 1.0, ra = 0.1, rr = 0.1;
    double sp = 1.0, sv = 1.0, spsi = 1.0;
    double collisionWeight = 1e3, safeDistance = 0.3;
    // The tilt excess is in (m/s^2)^2, about 100 at full tilt, so its weight must be small: 10
    // made the 8-drone run diverge (rejected by maxResidual), 0.01 holds tilt near 20 deg.
    double tiltWeight = 0.01, tanMaxTilt = 0.36397023426620234; // tan(20 deg)

    explicit ToySwarmProblem(int drones)
        : m_drones(drones), m_reference(Eigen::VectorXd::Zero(stateSize * drones))
    {
    }

    int drones() const { return m_drones; }
    /// Slot references, [p_ref(3), v_ref(3) (unused, 0), psi_ref] per drone.
    Eigen::VectorXd &reference() { return m_reference; }
    const Eigen::VectorXd &reference() const { return m_reference; }

    /// Drones on a line 0.6 m apart at z = 0.5, references on a 1 m grid at z = 1 (docs/controller.md).
    void setLineToGrid()
    {
        const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(m_drones))));
        for (int i = 0; i < m_drones; ++i) {
            auto ref = m_reference.segment(stateSize * i, stateSize);
            ref.setZero();
            ref(0) = static_cast<double>(i % side);
            ref(1) = static_cast<double>(i / side);
            ref(2) = 1.0;
        }
    }
    Eigen::VectorXd lineStart() const
    {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(stateSize * m_drones);
        for (int i = 0; i < m_drones; ++i) {
            x(stateSize * i + 0) = 0.6 * i;
            x(stateSize * i + 1) = -0.5;
            x(stateSize * i + 2) = 0.5;
        }
        return x;
    }
    Eigen::VectorXd hoverInput() const
    {
        Eigen::VectorXd u = Eigen::VectorXd::Zero(inputSize * m_drones);
        for (int i = 0; i < m_drones; ++i)
            u(inputSize * i + 2) = gravity;
        return u;
    }

    Eigen::Index nx() const override { return stateSize * m_drones; }
    Eigen::Index nu() const override { return inputSize * m_drones; }

    void dynamics(double, const ConstVectorRef &x, const ConstVectorRef &u, VectorRef dx) const override
    {
        for (int i = 0; i < m_drones; ++i) {
            const Eigen::Index s = stateSize * i, c = inputSize * i;
            dx(s + 0) = x(s + 3);
            dx(s + 1) = x(s + 4);
            dx(s + 2) = x(s + 5);
            dx(s + 3) = u(c + 0);
            dx(s + 4) = u(c + 1);
            dx(s + 5) = u(c + 2) - gravity;
            dx(s + 6) = u(c + 3);
        }
    }

    double stageCost(double, const ConstVectorRef &x, const ConstVectorRef &u) const override
    {
        double cost = 0.0;
        for (int i = 0; i < m_drones; ++i) {
            const Eigen::Index s = stateSize * i, c = inputSize * i;
            for (int k = 0; k < 3; ++k) {
                const double e = x(s + k) - m_reference(s + k);
                cost += 0.5 * qp * e * e + 0.5 * qv * x(s + 3 + k) * x(s + 3 + k);
            }
            const double epsi = x(s + 6) - m_reference(s + 6);
            const double az = u(c + 2) - gravity;
            cost += 0.5 * qpsi * epsi * epsi
                    + 0.5 * ra * (u(c) * u(c) + u(c + 1) * u(c + 1) + az * az)
                    + 0.5 * rr * u(c + 3) * u(c + 3);
            const double tilt = tiltExcess(u, c);
            cost += 0.5 * tiltWeight * tilt * tilt;
            for (int j = i + 1; j < m_drones; ++j) {
                const double g = collisionExcess(x, s, stateSize * j);
                cost += 0.5 * collisionWeight * g * g;
            }
        }
        return cost;
    }

    double terminalCost(double, const ConstVectorRef &x) const override
    {
        double cost = 0.0;
        for (int i = 0; i < m_drones; ++i) {
            const Eigen::Index s = stateSize * i;
            for (int k = 0; k < 3; ++k) {
                const double e = x(s + k) - m_reference(s + k);
                cost += 0.5 * sp * e * e + 0.5 * sv * x(s + 3 + k) * x(s + 3 + k);
            }
            const double epsi = x(s + 6) - m_reference(s + 6);
            cost += 0.5 * spsi * epsi * epsi;
        }
        return cost;
    }

    void terminalGradient(double, const ConstVectorRef &x, VectorRef phix) const override
    {
        for (int i = 0; i < m_drones; ++i) {
            const Eigen::Index s = stateSize * i;
            for (int k = 0; k < 3; ++k) {
                phix(s + k) = sp * (x(s + k) - m_reference(s + k));
                phix(s + 3 + k) = sv * x(s + 3 + k);
            }
            phix(s + 6) = spsi * (x(s + 6) - m_reference(s + 6));
        }
    }

    void hamiltonianGradientX(double, const ConstVectorRef &x, const ConstVectorRef &,
                              const ConstVectorRef &lambda, VectorRef hx) const override
    {
        for (int i = 0; i < m_drones; ++i) {
            const Eigen::Index s = stateSize * i;
            for (int k = 0; k < 3; ++k) {
                hx(s + k) = qp * (x(s + k) - m_reference(s + k));
                hx(s + 3 + k) = qv * x(s + 3 + k) + lambda(s + k);
            }
            hx(s + 6) = qpsi * (x(s + 6) - m_reference(s + 6));
        }
        for (int i = 0; i < m_drones; ++i) {
            const Eigen::Index s = stateSize * i;
            for (int j = i + 1; j < m_drones; ++j) {
                const Eigen::Index o = stateSize * j;
                const double g = collisionExcess(x, s, o);
                if (g <= 0.0)
                    continue;
                // d/dp_i 1/2 w g^2 = w g dg/dp_i, dg/dp_i = -2 (p_i - p_j).
                const double w = -2.0 * collisionWeight * g;
                for (int k = 0; k < 3; ++k) {
                    const double d = x(s + k) - x(o + k);
                    hx(s + k) += w * d;
                    hx(o + k) -= w * d;
                }
            }
        }
    }

    void hamiltonianGradientU(double, const ConstVectorRef &, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hu) const override
    {
        for (int i = 0; i < m_drones; ++i) {
            const Eigen::Index s = stateSize * i, c = inputSize * i;
            const double tilt = tiltExcess(u, c);
            const double w = tiltWeight * tilt;
            hu(c + 0) = ra * u(c + 0) + lambda(s + 3) + w * 2.0 * u(c + 0);
            hu(c + 1) = ra * u(c + 1) + lambda(s + 4) + w * 2.0 * u(c + 1);
            hu(c + 2) = ra * (u(c + 2) - gravity) + lambda(s + 5)
                        - w * 2.0 * tanMaxTilt * tanMaxTilt * u(c + 2);
            hu(c + 3) = rr * u(c + 3) + lambda(s + 6);
        }
    }

private:
    double tiltExcess(const ConstVectorRef &u, Eigen::Index c) const
    {
        const double g = u(c) * u(c) + u(c + 1) * u(c + 1)
                         - tanMaxTilt * tanMaxTilt * u(c + 2) * u(c + 2);
        return g > 0.0 ? g : 0.0;
    }
    double collisionExcess(const ConstVectorRef &x, Eigen::Index s, Eigen::Index o) const
    {
        double d2 = 0.0;
        for (int k = 0; k < 3; ++k) {
            const double d = x(s + k) - x(o + k);
            d2 += d * d;
        }
        const double g = safeDistance * safeDistance - d2;
        return g > 0.0 ? g : 0.0;
    }

    int m_drones;
    Eigen::VectorXd m_reference;
};

} // namespace swarm::control::test

#pragma once

// x' = A x + B u, L = 1/2 x^T Q x + 1/2 u^T R u, phi = 1/2 x^T S x, and the finite-horizon LQ
// optimum of the discrete problem C/GMRES actually solves (see SingleShootingResidual.h):
//   x_{i+1} = Ad x_i + Bd u_i, Ad = I + dtau A, Bd = dtau B,
//   J = 1/2 x_N^T S x_N + sum_i dtau (1/2 x_i^T Q x_i + 1/2 u_i^T R u_i),
// whose stationarity conditions are R u_i + B^T lambda_{i+1} = 0 (= F_i),
// lambda_i = lambda_{i+1} + dtau (Q x_i + A^T lambda_{i+1}) = dtau Q x_i + Ad^T lambda_{i+1},
// lambda_N = S x_N. With lambda_i = P_i x_i this is the backward Riccati recursion
//   P_N = S, K_i = (dtau R + Bd^T P_{i+1} Bd)^{-1} Bd^T P_{i+1} Ad,
//   P_i = dtau Q + Ad^T P_{i+1} (Ad - Bd K_i),  u_i = -K_i x_i.

#include "control/OptimalControlProblem.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <random>
#include <utility>
#include <vector>

namespace swarm::control::test {

class LinearQuadraticProblem final : public OptimalControlProblem
{
public:
    LinearQuadraticProblem(Eigen::MatrixXd a, Eigen::MatrixXd b, Eigen::MatrixXd q,
                           Eigen::MatrixXd r, Eigen::MatrixXd s)
        : A(std::move(a)), B(std::move(b)), Q(std::move(q)), R(std::move(r)), S(std::move(s))
    {
    }

    /// Two decoupled double integrators (x, vx, y, vy), inputs = accelerations.
    static LinearQuadraticProblem doubleIntegrator()
    {
        Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);
        a(0, 1) = 1.0;
        a(2, 3) = 1.0;
        Eigen::MatrixXd b = Eigen::MatrixXd::Zero(4, 2);
        b(1, 0) = 1.0;
        b(3, 1) = 1.0;
        Eigen::VectorXd qd(4);
        qd << 10.0, 1.0, 5.0, 0.5;
        return LinearQuadraticProblem(a, b, qd.asDiagonal().toDenseMatrix(),
                                      Eigen::MatrixXd::Identity(2, 2) * 0.5,
                                      Eigen::MatrixXd::Identity(4, 4) * 2.0);
    }

    /// A random stable 4-state 2-input system (fixed seed), random SPD weights.
    static LinearQuadraticProblem randomStable(unsigned seed)
    {
        std::mt19937 rng(seed);
        std::normal_distribution<double> normal(0.0, 1.0);
        auto randomMatrix = [&](Eigen::Index rows, Eigen::Index cols) {
            Eigen::MatrixXd m(rows, cols);
            for (Eigen::Index i = 0; i < rows; ++i)
                for (Eigen::Index j = 0; j < cols; ++j)
                    m(i, j) = normal(rng);
            return m;
        };
        Eigen::MatrixXd a = randomMatrix(4, 4);
        // Shift the spectrum into the left half plane: A - (max Re lambda + 0.5) I.
        const Eigen::MatrixXd sym = 0.5 * (a + a.transpose());
        const double bound = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym).eigenvalues().maxCoeff();
        a -= (bound + 0.5) * Eigen::MatrixXd::Identity(4, 4);
        const Eigen::MatrixXd b = randomMatrix(4, 2);
        const Eigen::MatrixXd mq = randomMatrix(4, 4);
        const Eigen::MatrixXd mr = randomMatrix(2, 2);
        const Eigen::MatrixXd ms = randomMatrix(4, 4);
        return LinearQuadraticProblem(a, b,
                                      mq * mq.transpose() + Eigen::MatrixXd::Identity(4, 4),
                                      mr * mr.transpose() + 0.5 * Eigen::MatrixXd::Identity(2, 2),
                                      ms * ms.transpose() + Eigen::MatrixXd::Identity(4, 4));
    }

    /// The optimal input sequence u_0..u_{N-1} of the Euler-discretised problem from x0.
    Eigen::VectorXd riccatiSequence(const Eigen::VectorXd &x0, double horizon, int steps) const
    {
        const Eigen::Index n = A.rows(), m = B.cols();
        const double dtau = horizon / steps;
        const Eigen::MatrixXd ad = Eigen::MatrixXd::Identity(n, n) + dtau * A;
        const Eigen::MatrixXd bd = dtau * B;
        std::vector<Eigen::MatrixXd> gains(static_cast<std::size_t>(steps));
        Eigen::MatrixXd p = S;
        for (int i = steps - 1; i >= 0; --i) {
            const Eigen::MatrixXd g = dtau * R + bd.transpose() * p * bd;
            const Eigen::MatrixXd k = g.ldlt().solve(bd.transpose() * p * ad);
            p = dtau * Q + ad.transpose() * p * (ad - bd * k);
            p = 0.5 * (p + p.transpose());
            gains[static_cast<std::size_t>(i)] = k;
        }
        Eigen::VectorXd u(m * steps);
        Eigen::VectorXd x = x0;
        for (int i = 0; i < steps; ++i) {
            u.segment(i * m, m) = -gains[static_cast<std::size_t>(i)] * x;
            x = ad * x + bd * u.segment(i * m, m);
        }
        return u;
    }

    Eigen::Index nx() const override { return A.rows(); }
    Eigen::Index nu() const override { return B.cols(); }
    void dynamics(double, const ConstVectorRef &x, const ConstVectorRef &u, VectorRef dx) const override
    {
        dx.noalias() = A * x;
        dx.noalias() += B * u;
    }
    double stageCost(double, const ConstVectorRef &x, const ConstVectorRef &u) const override
    {
        return 0.5 * x.dot(Q * x) + 0.5 * u.dot(R * u);
    }
    double terminalCost(double, const ConstVectorRef &x) const override { return 0.5 * x.dot(S * x); }
    void terminalGradient(double, const ConstVectorRef &x, VectorRef phix) const override
    {
        phix.noalias() = S * x;
    }
    void hamiltonianGradientX(double, const ConstVectorRef &x, const ConstVectorRef &,
                              const ConstVectorRef &lambda, VectorRef hx) const override
    {
        hx.noalias() = Q * x;
        hx.noalias() += A.transpose() * lambda;
    }
    void hamiltonianGradientU(double, const ConstVectorRef &, const ConstVectorRef &u,
                              const ConstVectorRef &lambda, VectorRef hu) const override
    {
        hu.noalias() = R * u;
        hu.noalias() += B.transpose() * lambda;
    }

    Eigen::MatrixXd A, B, Q, R, S;
};

} // namespace swarm::control::test

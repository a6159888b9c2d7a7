#pragma once

#include "control/OptimalControlProblem.h"

#include <Eigen/Core>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace swarm::control {

/// How one GMRES solve ended.
enum class GmresOutcome {
    Completed,     ///< ran the requested number of iterations
    ZeroResidual,  ///< the initial residual was exactly zero: the guess solves the system
    HappyBreakdown,///< the Krylov space became invariant: the solution is exact in it
    RankDeficient, ///< the least-squares problem became singular after >= 1 iteration; the
                   ///< iterations before it are used
    Breakdown,     ///< A v = 0 (or singular) in the first iteration: no correction possible
    NonFinite,     ///< the operator returned NaN/Inf, or the initial residual is not finite
};

struct GmresResult
{
    GmresOutcome outcome = GmresOutcome::Completed;
    int iterations = 0;
    double initialResidual = 0.0; ///< ||r0||
    double finalResidual = 0.0;   ///< ||r0 - A dx|| as the Givens rotations estimate it

    bool usable() const
    {
        return outcome != GmresOutcome::Breakdown && outcome != GmresOutcome::NonFinite;
    }
};

/**
 * Restart-free GMRES with a fixed iteration budget for a matrix-free operator (Kelley 1995; the
 * variant C/GMRES uses, autogenu-jupyter include/cgmres/detail/matrixfree_gmres.hpp): modified
 * Gram-Schmidt Arnoldi, Givens rotations for the small least-squares problem, no tolerance test.
 *
 * All storage is sized at construction; solve() never allocates. The operator is any callable
 * `void(const ConstVectorRef &v, VectorRef out)` writing A v into out (which never aliases v).
 *
 * Guards that the reference implementation lacks (its 0/0 on an exactly optimal guess: it
 * divides b by |b| unguarded): a zero initial residual returns immediately, a zero subdiagonal
 * entry ends the iteration without dividing by it, and non-finite operator output is reported,
 * never used.
 */
class MatrixFreeGmres
{
public:
    MatrixFreeGmres(Eigen::Index maxDimension, int maxIterations);

    Eigen::Index maxDimension() const { return m_basis.rows(); }
    int maxIterations() const { return m_maxIterations; }

    /// Solves A dx = r0 approximately in the Krylov space K_k(A, r0), k = min(kmax, n), and adds
    /// the solution to `correction` (which therefore holds the initial guess on entry when r0 is
    /// the residual of that guess). On NonFinite and Breakdown `correction` is left untouched.
    template <typename Operator>
    GmresResult solve(Eigen::Index n, int kmax, Operator &&applyOperator,
                      const ConstVectorRef &r0, VectorRef correction);

private:
    int m_maxIterations;
    Eigen::MatrixXd m_basis;      ///< maxDimension x (maxIterations + 1), Krylov vectors
    Eigen::MatrixXd m_hessenberg; ///< (maxIterations + 1) x maxIterations, rotated in place
    Eigen::VectorXd m_cos;
    Eigen::VectorXd m_sin;
    Eigen::VectorXd m_rhs;        ///< beta e1, rotated
    Eigen::VectorXd m_y;
};

template <typename Operator>
GmresResult MatrixFreeGmres::solve(Eigen::Index n, int kmax, Operator &&applyOperator,
                                   const ConstVectorRef &r0, VectorRef correction)
{
    assert(n > 0 && n <= m_basis.rows());
    assert(r0.size() == n && correction.size() == n);
    constexpr double eps = std::numeric_limits<double>::epsilon();

    GmresResult result;
    const double beta = r0.norm();
    result.initialResidual = beta;
    result.finalResidual = beta;
    if (!std::isfinite(beta)) {
        result.outcome = GmresOutcome::NonFinite;
        return result;
    }
    if (beta == 0.0) {
        result.outcome = GmresOutcome::ZeroResidual;
        return result;
    }

    const int k = static_cast<int>(std::min<Eigen::Index>(std::min(kmax, m_maxIterations), n));
    m_basis.col(0).head(n) = r0 / beta;
    m_rhs.setZero();
    m_rhs(0) = beta;

    int used = 0;
    for (int j = 0; j < k; ++j) {
        auto w = m_basis.col(j + 1).head(n);
        applyOperator(m_basis.col(j).head(n), w);
        const double wNorm = w.norm();
        if (!std::isfinite(wNorm)) {
            result.outcome = GmresOutcome::NonFinite;
            result.iterations = j;
            return result;
        }
        // Modified Gram-Schmidt: orthogonalise against each basis vector in turn.
        for (int i = 0; i <= j; ++i) {
            const double hij = m_basis.col(i).head(n).dot(w);
            m_hessenberg(i, j) = hij;
            w -= hij * m_basis.col(i).head(n);
        }
        const double subdiagonal = w.norm();
        m_hessenberg(j + 1, j) = subdiagonal;

        // Bring column j to upper-triangular form with the earlier rotations, then a new one.
        for (int i = 0; i < j; ++i) {
            const double a = m_hessenberg(i, j);
            const double b = m_hessenberg(i + 1, j);
            m_hessenberg(i, j) = m_cos(i) * a + m_sin(i) * b;
            m_hessenberg(i + 1, j) = -m_sin(i) * a + m_cos(i) * b;
        }
        const double a = m_hessenberg(j, j);
        const double b = m_hessenberg(j + 1, j);
        const double r = std::hypot(a, b);
        if (!(r > eps * wNorm)) {
            // A v_j lies in the span of the earlier vectors with no new pivot: the
            // least-squares matrix is singular. Keep the j columns solved so far.
            result.outcome = j == 0 ? GmresOutcome::Breakdown : GmresOutcome::RankDeficient;
            break;
        }
        m_cos(j) = a / r;
        m_sin(j) = b / r;
        m_hessenberg(j, j) = r;
        m_hessenberg(j + 1, j) = 0.0;
        m_rhs(j + 1) = -m_sin(j) * m_rhs(j);
        m_rhs(j) = m_cos(j) * m_rhs(j);
        used = j + 1;

        if (!(subdiagonal > eps * wNorm)) {
            result.outcome = GmresOutcome::HappyBreakdown;
            break;
        }
        if (j + 1 < k)
            w /= subdiagonal;
    }
    result.iterations = used;
    if (used == 0) {
        result.outcome = GmresOutcome::Breakdown;
        return result;
    }
    result.finalResidual = std::abs(m_rhs(used));

    // Back substitution R y = g on the rotated (upper-triangular) Hessenberg matrix.
    for (int i = used - 1; i >= 0; --i) {
        double sum = m_rhs(i);
        for (int l = i + 1; l < used; ++l)
            sum -= m_hessenberg(i, l) * m_y(l);
        m_y(i) = sum / m_hessenberg(i, i);
    }
    for (int i = 0; i < used; ++i)
        correction += m_y(i) * m_basis.col(i).head(n);
    return result;
}

} // namespace swarm::control

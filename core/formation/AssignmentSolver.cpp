#include "formation/AssignmentSolver.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>
#include <limits>
#include <utility>

namespace swarm::formation {

namespace {

using Index = Eigen::Index;

/// The Hungarian method on a square matrix. Rows are added one at a time; each is matched by a
/// shortest augmenting path over reduced costs (Dijkstra with the slack array `minSlack`), then
/// the potentials are shifted so that u_i + v_j <= c_ij everywhere, with equality on the matching.
/// Arrays are 1-based, index 0 being the virtual column the new row starts from.
struct Hungarian
{
    std::vector<double> u;        ///< row potentials, u[1..n]
    std::vector<double> v;        ///< column potentials, v[1..n]
    std::vector<int> rowOfColumn; ///< 1-based row matched to column j (1..n)

    explicit Hungarian(const Eigen::MatrixXd &c)
    {
        const int n = static_cast<int>(c.rows());
        const auto size = static_cast<std::size_t>(n + 1);
        constexpr double inf = std::numeric_limits<double>::infinity();
        u.assign(size, 0.0);
        v.assign(size, 0.0);
        rowOfColumn.assign(size, 0);
        std::vector<int> previousColumn(size, 0);
        std::vector<double> minSlack(size, inf);
        std::vector<bool> visited(size, false);
        for (int row = 1; row <= n; ++row) {
            rowOfColumn[0] = row;
            int column = 0;
            std::fill(minSlack.begin(), minSlack.end(), inf);
            std::fill(visited.begin(), visited.end(), false);
            do {
                visited[static_cast<std::size_t>(column)] = true;
                const int current = rowOfColumn[static_cast<std::size_t>(column)];
                double delta = inf;
                int next = 0;
                for (int j = 1; j <= n; ++j) {
                    const auto sj = static_cast<std::size_t>(j);
                    if (visited[sj])
                        continue;
                    const double slack =
                        c(current - 1, j - 1) - u[static_cast<std::size_t>(current)] - v[sj];
                    if (slack < minSlack[sj]) {
                        minSlack[sj] = slack;
                        previousColumn[sj] = column;
                    }
                    if (minSlack[sj] < delta) {
                        delta = minSlack[sj];
                        next = j;
                    }
                }
                assert(next != 0);
                for (int j = 0; j <= n; ++j) {
                    const auto sj = static_cast<std::size_t>(j);
                    if (visited[sj]) {
                        u[static_cast<std::size_t>(rowOfColumn[sj])] += delta;
                        v[sj] -= delta;
                    } else {
                        minSlack[sj] -= delta;
                    }
                }
                column = next;
            } while (rowOfColumn[static_cast<std::size_t>(column)] != 0);
            // Flip the augmenting path back to the virtual column.
            do {
                const int previous = previousColumn[static_cast<std::size_t>(column)];
                rowOfColumn[static_cast<std::size_t>(column)] =
                    rowOfColumn[static_cast<std::size_t>(previous)];
                column = previous;
            } while (column != 0);
        }
    }
};

/// Lexicographically smallest perfect matching among the tight edges (reduced cost <= tolerance),
/// starting from the optimal matching. Rows below `lockedRows` keep their columns.
class TieBreaker
{
public:
    TieBreaker(const Eigen::MatrixXd &c, const Hungarian &h, double tolerance)
        : m_n(static_cast<int>(c.rows())), m_tight(c.rows(), c.cols())
    {
        const auto n = static_cast<std::size_t>(m_n);
        for (Index i = 0; i < c.rows(); ++i) {
            for (Index j = 0; j < c.cols(); ++j) {
                const double reduced = c(i, j) - h.u[static_cast<std::size_t>(i + 1)]
                                       - h.v[static_cast<std::size_t>(j + 1)];
                m_tight(i, j) = reduced <= tolerance;
            }
        }
        m_columnOfRow.assign(n, 0);
        m_rowOfColumn.assign(n, 0);
        for (std::size_t j = 1; j <= n; ++j) {
            const int row = h.rowOfColumn[j] - 1;
            m_columnOfRow[static_cast<std::size_t>(row)] = static_cast<int>(j - 1);
            m_rowOfColumn[j - 1] = row;
        }
        m_lockedColumn.assign(n, false);
        m_seenColumn.assign(n, false);
        m_cameFrom.assign(n, -1);
    }

    /// Gives rows 0..realRows-1, in order, the smallest column they can take.
    std::vector<int> run(int realRows)
    {
        for (int row = 0; row < realRows; ++row) {
            for (int column = 0; column < m_n; ++column) {
                if (m_lockedColumn[static_cast<std::size_t>(column)] || !m_tight(row, column))
                    continue;
                if (column == m_columnOfRow[static_cast<std::size_t>(row)] || moveTo(row, column)) {
                    m_lockedColumn[static_cast<std::size_t>(column)] = true;
                    break;
                }
            }
        }
        return m_columnOfRow;
    }

private:
    /// Lets `row` take `column` if the row now holding `column` can be re-matched along an
    /// alternating path of tight edges ending at the column `row` gives up.
    bool moveTo(int row, int column)
    {
        const int freed = m_columnOfRow[static_cast<std::size_t>(row)];
        const int start = m_rowOfColumn[static_cast<std::size_t>(column)];
        std::fill(m_seenColumn.begin(), m_seenColumn.end(), false);
        m_seenColumn[static_cast<std::size_t>(column)] = true;
        std::deque<int> rows{start};
        bool found = false;
        while (!rows.empty() && !found) {
            const int r = rows.front();
            rows.pop_front();
            for (int c = 0; c < m_n; ++c) {
                const auto sc = static_cast<std::size_t>(c);
                if (m_seenColumn[sc] || m_lockedColumn[sc] || !m_tight(r, c))
                    continue;
                m_seenColumn[sc] = true;
                m_cameFrom[sc] = r;
                if (c == freed) {
                    found = true;
                    break;
                }
                rows.push_back(m_rowOfColumn[sc]);
            }
        }
        if (!found)
            return false;
        // Walk back from the freed column: each row on the path takes the column it reached.
        int c = freed;
        while (true) {
            const int r = m_cameFrom[static_cast<std::size_t>(c)];
            const int previous = m_columnOfRow[static_cast<std::size_t>(r)];
            m_columnOfRow[static_cast<std::size_t>(r)] = c;
            m_rowOfColumn[static_cast<std::size_t>(c)] = r;
            if (r == start)
                break;
            c = previous;
        }
        m_columnOfRow[static_cast<std::size_t>(row)] = column;
        m_rowOfColumn[static_cast<std::size_t>(column)] = row;
        return true;
    }

    int m_n;
    Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> m_tight;
    std::vector<int> m_columnOfRow;
    std::vector<int> m_rowOfColumn;
    std::vector<bool> m_lockedColumn;
    std::vector<bool> m_seenColumn;
    std::vector<int> m_cameFrom;
};

} // namespace

Result<Assignment> AssignmentSolver::solve(const Eigen::MatrixXd &cost, double tieTolerance)
{
    if (cost.rows() > cost.cols()) {
        return makeError(QStringLiteral("assignment.cost"),
                         QStringLiteral("%1 drones but only %2 slots: every drone needs a slot")
                             .arg(cost.rows())
                             .arg(cost.cols()));
    }
    if (!(std::isfinite(tieTolerance) && tieTolerance >= 0.0)) {
        return makeError(QStringLiteral("assignment.tieTolerance"),
                         QStringLiteral("must be finite and >= 0, got %1").arg(tieTolerance));
    }
    for (Index i = 0; i < cost.rows(); ++i) {
        for (Index j = 0; j < cost.cols(); ++j) {
            if (!std::isfinite(cost(i, j))) {
                return makeError(QStringLiteral("assignment.cost(%1, %2)").arg(i).arg(j),
                                 QStringLiteral("must be finite, got %1").arg(cost(i, j)));
            }
        }
    }
    const int rows = static_cast<int>(cost.rows());
    if (rows == 0)
        return Assignment{};

    // Spare slots: pad with zero-cost dummy rows after the real ones, so the real rows keep their
    // priority in the tie rule and a dummy row marks a slot that stays empty.
    Eigen::MatrixXd square = Eigen::MatrixXd::Zero(cost.cols(), cost.cols());
    square.topRows(cost.rows()) = cost;

    const Hungarian hungarian(square);
    // The potentials carry round-off of a few ulps of the largest cost per augmentation.
    const double scale = std::max(1.0, square.cwiseAbs().maxCoeff());
    const double tolerance = tieTolerance
                             + 64.0 * std::numeric_limits<double>::epsilon() * scale
                                   * static_cast<double>(square.rows());
    TieBreaker tieBreaker(square, hungarian, tolerance);
    std::vector<int> columns = tieBreaker.run(rows);
    columns.resize(static_cast<std::size_t>(rows));

    Assignment assignment;
    assignment.totalCost = totalCost(cost, columns);
    assignment.columnOfRow = std::move(columns);
    return assignment;
}

double AssignmentSolver::totalCost(const Eigen::MatrixXd &cost, const std::vector<int> &columnOfRow)
{
    double total = 0.0;
    for (std::size_t i = 0; i < columnOfRow.size(); ++i)
        total += cost(static_cast<Index>(i), columnOfRow[i]);
    return total;
}

} // namespace swarm::formation

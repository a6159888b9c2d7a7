#pragma once

#include "util/Result.h"

#include <Eigen/Core>

#include <vector>

namespace swarm::formation {

/// An assignment of rows (drones) to distinct columns (slots).
struct Assignment
{
    std::vector<int> columnOfRow;
    double totalCost = 0.0;
};

/// Minimum-cost assignment: the Hungarian method in its O(n^3) shortest-augmenting-path form
/// (Kuhn-Munkres with row and column potentials), written here because Debian 12 ships no solver
/// that takes an Eigen matrix (dlib's is integer-only, LEMON's is a general flow library).
///
/// Ties are broken by a deterministic rule: among all assignments whose cost is within the
/// tolerance of the optimum, the lexicographically smallest columnOfRow wins (drone 0 gets the
/// lowest-numbered slot it can have, then drone 1, ...). Geometric symmetry cannot decide between
/// mirror-image optima, because the mirror maps the problem onto itself; the drone and slot
/// indices are not symmetric, so a rule on indices always picks one, and the same one every
/// tick: measurement noise smaller than the tolerance cannot flip it. See
/// SlotAssigner for why that matters (symmetric crossings deadlock, docs/controller.md, 5.).
///
/// The tie search uses the dual potentials: every optimal assignment uses only edges of zero
/// reduced cost c_ij - u_i - v_j (complementary slackness), so the lexicographic choice is a
/// matching problem on those edges, solved by alternating paths: O(n^4) in the worst case, O(n^2)
/// when there are no ties.
class AssignmentSolver
{
public:
    static constexpr double kDefaultTieTolerance = 1e-9;

    /// cost: rows <= columns, all finite. Extra columns (spare slots) stay unused. tieTolerance
    /// (>= 0) is per pair, in the cost's unit; assignments within rows * tieTolerance of the
    /// optimum count as ties. Errors name "assignment.cost(i, j)" or "assignment.cost".
    static Result<Assignment> solve(const Eigen::MatrixXd &cost,
                                    double tieTolerance = kDefaultTieTolerance);

    /// Sum of cost(i, columnOfRow[i]).
    static double totalCost(const Eigen::MatrixXd &cost, const std::vector<int> &columnOfRow);
};

} // namespace swarm::formation

#pragma once

#include "util/Result.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace swarm::formation {

/// One edge e = (R_from, R_to) of thesis §4.3. In a directed graph it reads "from follows to":
/// drone `from` uses drone `to` as a reference, so information flows to -> from.
struct GraphEdge
{
    int from = 0;
    int to = 0;
    double weight = 1.0; ///< w_ee of the weight matrix W, > 0
};

/// The interaction graph G = <N, E> of thesis §4.3 over the drones 0..n-1, with its matrices.
///
/// Conventions (thesis §4.3, translated where it is silent on directed graphs):
/// - adjacency A: a_ij = 1 when (R_i, R_j) is an edge; undirected graphs fill both a_ij and a_ji,
///   so A is the symmetric matrix of the thesis. For directed graphs A is not symmetric (row i
///   lists whom drone i follows); symmetricAdjacency() is the thesis' "(R_i,R_j) or (R_j,R_i)".
/// - degree D = diag(row sums of A): the thesis' cardinality, the out-degree for directed graphs.
/// - incidence B (n x m): b_ie = +1 if e = (R_i, .), -1 if e = (., R_i); an undirected edge keeps
///   the direction it was listed in (the thesis' "random direction", made deterministic).
/// - W: diagonal m x m edge weights. L = D - A and L_w = D_w - A_w, so every row sums to zero and
///   x' = -L x is the consensus law of §4.3 (each drone moves towards the ones it follows). For
///   undirected graphs L = B B^T and L_w = B W B^T exactly as in the thesis; for directed graphs
///   B B^T is the Laplacian of the underlying undirected graph instead.
class InteractionGraph
{
public:
    InteractionGraph() = default;
    /// Precondition (asserted): edges valid, as create() checks.
    InteractionGraph(int nodeCount, bool directed, std::vector<GraphEdge> edges);

    /// Validates graph data from a file: indices in range, no self-loops, no repeated edge (for an
    /// undirected graph (i,j) repeats (j,i)), finite positive weights. Error.where is
    /// "<context>.edges[k]".
    static Result<InteractionGraph> create(
        int nodeCount, bool directed, std::vector<GraphEdge> edges,
        const QString &context = QStringLiteral("formation.graph"));

    static InteractionGraph path(int nodeCount);     ///< undirected 0-1-2-...-(n-1)
    static InteractionGraph cycle(int nodeCount);    ///< undirected ring, n >= 3
    static InteractionGraph complete(int nodeCount); ///< undirected, every pair
    /// Directed chain: drone i follows drone i-1 (drone 0 follows nobody).
    static InteractionGraph chain(int nodeCount);
    /// Directed star: every other drone follows `centre`.
    static InteractionGraph star(int nodeCount, int centre);

    int nodeCount() const { return m_nodeCount; }
    int edgeCount() const { return static_cast<int>(m_edges.size()); }
    bool isDirected() const { return m_directed; }
    const std::vector<GraphEdge> &edges() const { return m_edges; }

    Eigen::MatrixXd adjacency() const;
    Eigen::MatrixXd weightedAdjacency() const;
    Eigen::MatrixXd symmetricAdjacency() const;
    Eigen::MatrixXd degree() const;
    Eigen::MatrixXd incidence() const;
    Eigen::MatrixXd weights() const;
    Eigen::MatrixXd laplacian() const;
    Eigen::MatrixXd weightedLaplacian() const;

    /// lambda_2 of the Laplacian of the underlying undirected graph (Fiedler value): > 0 exactly
    /// when the graph is (weakly) connected. 0 for fewer than two nodes.
    double algebraicConnectivity() const;
    /// Breadth-first search over the underlying undirected graph (weak connectivity if directed).
    bool isConnected() const;
    /// Every node reaches every other along edge directions (same as isConnected() if undirected).
    bool isStronglyConnected() const;
    /// The nodes from which no path of follow edges (from -> to) leads to any of `roots`, sorted.
    /// Empty means every drone's reference chain ends at a root.
    std::vector<int> nodesNotReaching(const std::vector<int> &roots) const;

private:
    /// Breadth-first search from `roots` along edges (reversed: to -> from, when `reverse`) and
    /// both ways when `undirected`; returns the visited flags.
    std::vector<bool> reachable(const std::vector<int> &roots, bool reverse, bool undirected) const;

    int m_nodeCount = 0;
    bool m_directed = false;
    std::vector<GraphEdge> m_edges;
};

} // namespace swarm::formation

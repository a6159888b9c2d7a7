#include "formation/InteractionGraph.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>
#include <utility>

namespace swarm::formation {

namespace {

Status checkEdges(int nodeCount, bool directed, const std::vector<GraphEdge> &edges,
                  const QString &context)
{
    std::vector<std::vector<bool>> seen(
        static_cast<std::size_t>(std::max(nodeCount, 0)),
        std::vector<bool>(static_cast<std::size_t>(std::max(nodeCount, 0)), false));
    for (std::size_t k = 0; k < edges.size(); ++k) {
        const GraphEdge &edge = edges[k];
        const QString where = context + QStringLiteral(".edges[%1]").arg(k);
        for (const int node : {edge.from, edge.to}) {
            if (node < 0 || node >= nodeCount) {
                return makeError(where,
                                 QStringLiteral("drone %1 is not in the swarm (drones 0..%2)")
                                     .arg(node)
                                     .arg(nodeCount - 1));
            }
        }
        if (edge.from == edge.to) {
            return makeError(where, QStringLiteral("drone %1 cannot follow itself").arg(edge.from));
        }
        if (!(std::isfinite(edge.weight) && edge.weight > 0.0)) {
            return makeError(
                where, QStringLiteral("weight must be finite and > 0, got %1").arg(edge.weight));
        }
        const auto from = static_cast<std::size_t>(edge.from);
        const auto to = static_cast<std::size_t>(edge.to);
        if (seen[from][to] || (!directed && seen[to][from])) {
            return makeError(where, QStringLiteral("repeats the edge between drones %1 and %2")
                                        .arg(edge.from)
                                        .arg(edge.to));
        }
        seen[from][to] = true;
    }
    return Done{};
}

} // namespace

InteractionGraph::InteractionGraph(int nodeCount, bool directed, std::vector<GraphEdge> edges)
    : m_nodeCount(nodeCount), m_directed(directed), m_edges(std::move(edges))
{
    assert(nodeCount >= 0);
    assert(checkEdges(nodeCount, directed, m_edges, QString()).ok());
}

Result<InteractionGraph> InteractionGraph::create(int nodeCount, bool directed,
                                                  std::vector<GraphEdge> edges,
                                                  const QString &context)
{
    if (nodeCount < 0) {
        return makeError(context,
                         QStringLiteral("a graph needs a drone count >= 0, got %1").arg(nodeCount));
    }
    if (Status status = checkEdges(nodeCount, directed, edges, context); !status)
        return status.error();
    return InteractionGraph(nodeCount, directed, std::move(edges));
}

InteractionGraph InteractionGraph::path(int nodeCount)
{
    std::vector<GraphEdge> edges;
    for (int i = 1; i < nodeCount; ++i)
        edges.push_back({i - 1, i, 1.0});
    return InteractionGraph(nodeCount, false, std::move(edges));
}

InteractionGraph InteractionGraph::cycle(int nodeCount)
{
    assert(nodeCount >= 3);
    std::vector<GraphEdge> edges;
    for (int i = 0; i < nodeCount; ++i)
        edges.push_back({i, (i + 1) % nodeCount, 1.0});
    return InteractionGraph(nodeCount, false, std::move(edges));
}

InteractionGraph InteractionGraph::complete(int nodeCount)
{
    std::vector<GraphEdge> edges;
    for (int i = 0; i < nodeCount; ++i) {
        for (int j = i + 1; j < nodeCount; ++j)
            edges.push_back({i, j, 1.0});
    }
    return InteractionGraph(nodeCount, false, std::move(edges));
}

InteractionGraph InteractionGraph::chain(int nodeCount)
{
    std::vector<GraphEdge> edges;
    for (int i = 1; i < nodeCount; ++i)
        edges.push_back({i, i - 1, 1.0});
    return InteractionGraph(nodeCount, true, std::move(edges));
}

InteractionGraph InteractionGraph::star(int nodeCount, int centre)
{
    assert(centre >= 0 && centre < nodeCount);
    std::vector<GraphEdge> edges;
    for (int i = 0; i < nodeCount; ++i) {
        if (i != centre)
            edges.push_back({i, centre, 1.0});
    }
    return InteractionGraph(nodeCount, true, std::move(edges));
}

Eigen::MatrixXd InteractionGraph::adjacency() const
{
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m_nodeCount, m_nodeCount);
    for (const GraphEdge &edge : m_edges) {
        a(edge.from, edge.to) = 1.0;
        if (!m_directed)
            a(edge.to, edge.from) = 1.0;
    }
    return a;
}

Eigen::MatrixXd InteractionGraph::weightedAdjacency() const
{
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m_nodeCount, m_nodeCount);
    for (const GraphEdge &edge : m_edges) {
        a(edge.from, edge.to) = edge.weight;
        if (!m_directed)
            a(edge.to, edge.from) = edge.weight;
    }
    return a;
}

Eigen::MatrixXd InteractionGraph::symmetricAdjacency() const
{
    const Eigen::MatrixXd a = adjacency();
    return a.cwiseMax(a.transpose());
}

Eigen::MatrixXd InteractionGraph::degree() const
{
    return adjacency().rowwise().sum().asDiagonal();
}

Eigen::MatrixXd InteractionGraph::incidence() const
{
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(m_nodeCount, edgeCount());
    for (int e = 0; e < edgeCount(); ++e) {
        const GraphEdge &edge = m_edges[static_cast<std::size_t>(e)];
        b(edge.from, e) = 1.0;
        b(edge.to, e) = -1.0;
    }
    return b;
}

Eigen::MatrixXd InteractionGraph::weights() const
{
    Eigen::VectorXd w(edgeCount());
    for (int e = 0; e < edgeCount(); ++e)
        w(e) = m_edges[static_cast<std::size_t>(e)].weight;
    return w.asDiagonal();
}

Eigen::MatrixXd InteractionGraph::laplacian() const
{
    return degree() - adjacency();
}

Eigen::MatrixXd InteractionGraph::weightedLaplacian() const
{
    const Eigen::MatrixXd a = weightedAdjacency();
    return Eigen::MatrixXd(a.rowwise().sum().asDiagonal()) - a;
}

double InteractionGraph::algebraicConnectivity() const
{
    if (m_nodeCount < 2)
        return 0.0;
    const Eigen::MatrixXd a = symmetricAdjacency();
    const Eigen::MatrixXd l = Eigen::MatrixXd(a.rowwise().sum().asDiagonal()) - a;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(l, Eigen::EigenvaluesOnly);
    return std::max(0.0, solver.eigenvalues()(1)); // ascending; clamp round-off below zero
}

bool InteractionGraph::isConnected() const
{
    if (m_nodeCount == 0)
        return true;
    const std::vector<bool> seen = reachable({0}, false, true);
    return std::all_of(seen.begin(), seen.end(), [](bool s) { return s; });
}

bool InteractionGraph::isStronglyConnected() const
{
    if (m_nodeCount == 0)
        return true;
    const std::vector<bool> forward = reachable({0}, false, false);
    const std::vector<bool> backward = reachable({0}, true, false);
    return std::all_of(forward.begin(), forward.end(), [](bool s) { return s; })
           && std::all_of(backward.begin(), backward.end(), [](bool s) { return s; });
}

std::vector<int> InteractionGraph::nodesNotReaching(const std::vector<int> &roots) const
{
    // i reaches a root along from -> to edges exactly when the search back from the roots finds i.
    const std::vector<bool> seen = reachable(roots, true, false);
    std::vector<int> missing;
    for (int i = 0; i < m_nodeCount; ++i) {
        if (!seen[static_cast<std::size_t>(i)])
            missing.push_back(i);
    }
    return missing;
}

std::vector<bool> InteractionGraph::reachable(const std::vector<int> &roots, bool reverse,
                                              bool undirected) const
{
    const auto n = static_cast<std::size_t>(m_nodeCount);
    std::vector<std::vector<int>> next(n);
    for (const GraphEdge &edge : m_edges) {
        const bool bothWays = undirected || !m_directed;
        if (bothWays || !reverse)
            next[static_cast<std::size_t>(edge.from)].push_back(edge.to);
        if (bothWays || reverse)
            next[static_cast<std::size_t>(edge.to)].push_back(edge.from);
    }
    std::vector<bool> seen(n, false);
    std::deque<int> queue;
    for (const int root : roots) {
        assert(root >= 0 && root < m_nodeCount);
        if (!seen[static_cast<std::size_t>(root)]) {
            seen[static_cast<std::size_t>(root)] = true;
            queue.push_back(root);
        }
    }
    while (!queue.empty()) {
        const int node = queue.front();
        queue.pop_front();
        for (const int other : next[static_cast<std::size_t>(node)]) {
            if (!seen[static_cast<std::size_t>(other)]) {
                seen[static_cast<std::size_t>(other)] = true;
                queue.push_back(other);
            }
        }
    }
    return seen;
}

} // namespace swarm::formation

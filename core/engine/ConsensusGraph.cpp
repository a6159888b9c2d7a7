#include "engine/ConsensusGraph.h"

namespace swarm::engine {

namespace {

/// Undirected ring over n drones, weight 1 (a path for two, nothing for one).
Eigen::MatrixXd ring(int n)
{
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i + 1 < n; ++i)
        a(i, i + 1) = a(i + 1, i) = 1.0;
    if (n >= 3)
        a(0, n - 1) = a(n - 1, 0) = 1.0;
    return a;
}

} // namespace

Result<ConsensusGraph> consensusGraphFor(const formation::FormationSpec &flown, int drones, double referenceWeight)
{
    using formation::Taxonomy;
    ConsensusGraph g;
    g.referenceWeights = Eigen::VectorXd::Constant(drones, referenceWeight);
    switch (flown.taxonomy) {
    case Taxonomy::VirtualStructure:
    case Taxonomy::UnitCentred:
        if (flown.graph.nodeCount() == 0) {
            g.adjacency = ring(drones);
            return g;
        }
        if (flown.graph.nodeCount() != drones)
            return makeError(QStringLiteral("formation.graph"),
                             QStringLiteral("expected a graph over the %1 drones flown, got %2 nodes")
                                 .arg(drones)
                                 .arg(flown.graph.nodeCount()));
        g.adjacency = flown.graph.weightedAdjacency();
        return g;
    case Taxonomy::NeighbourReferenced:
    case Taxonomy::FormationLeader: g.adjacency = Eigen::MatrixXd::Zero(drones, drones); return g;
    case Taxonomy::LeaderReferenced: break;
    }
    return makeError(QStringLiteral("formation.graph"),
                     QStringLiteral("the consensus controller needs an interaction graph, and a leader-referenced "
                                    "formation has none; expected a virtual-structure, unit-centred, "
                                    "neighbour-referenced or formation-leader formation, or another controller"));
}

} // namespace swarm::engine

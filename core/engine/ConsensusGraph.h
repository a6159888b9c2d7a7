#pragma once

#include "formation/FormationSpec.h"
#include "util/Result.h"

#include <Eigen/Core>

namespace swarm::engine {

/// The coupling and the reference inputs the consensus controller flies a formation with
/// (control::ConsensusController; docs/controller.md, "Laplacian consensus").
struct ConsensusGraph
{
    Eigen::MatrixXd adjacency;        ///< n x n, row i: whom drone i follows, with the edge weights
    Eigen::VectorXd referenceWeights; ///< b_i of each drone's own reference
};

/**
 * What the consensus needs of `flown` (numbered by member, engine::FormationManager). Where the
 * Laplacian of the formation's graph is depends on where the references come from
 * (docs/controller.md §5):
 * - virtual structure, unit-centred: every reference is an absolute slot, known to every drone
 *   (all get the reference input, referenceWeight). The coupling is the formation's graph if it
 *   has one, else a ring over the members (0-1-...-(n-1)-0; a path for two drones, no edge for
 *   one): each drone is coupled to two others, O(n) per tick, and the reference input alone
 *   already makes every offset converge.
 * - neighbour-referenced, formation leader: the taxonomy's reference of drone i is already the
 *   weighted mean of its graph neighbours' measured positions plus the slot offsets (and the
 *   mission slot for the anchors or the leader), so p_i - p_ref,i is row i of the normalised
 *   Laplacian D~^-1 (L_w + B) applied to the slot offsets of thesis §4.3. The controller adds no
 *   coupling of its own (it would apply the Laplacian twice) and every drone tracks its
 *   reference: adjacency 0, all reference weights referenceWeight.
 * - leader-referenced: refused at "formation.graph" (mission files refuse it at load, at
 *   controller.kind): every follower references the leader alone and the formation has no
 *   interaction graph for the consensus.
 */
Result<ConsensusGraph> consensusGraphFor(const formation::FormationSpec &flown, int drones, double referenceWeight);

} // namespace swarm::engine

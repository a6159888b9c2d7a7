#pragma once

#include "control/AccelerationCommand.h"
#include "control/ConsensusSettings.h"
#include "control/FormationController.h"
#include "util/Result.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace swarm::control {

/**
 * The graph-based formation controller of thesis §4.3: Laplacian feedback on the interaction
 * graph, run on the drones' offsets from their slots, e_i = p_i - p_ref,i (the virtual structure:
 * the formation is reached when every offset is 0; docs/controller.md, "Laplacian consensus").
 *
 * The graph: a_ij >= 0 is the weight with which drone i follows drone j, b_i >= 0 the weight of
 * drone i's reference input (the drones that see the mission: the slot itself, offset 0). With
 * D~ = diag(sum_j a_ij + b_i), L_w = D_w - A and B = diag(b), the feedback matrix is the thesis'
 * weighted Laplacian with each row divided by its drone's total weight,
 *     M = D~^-1 (L_w + B),   [M x]_i = (sum_j a_ij (x_i - x_j) + b_i x_i) / D~_ii,
 * so the gains mean the same whatever a drone's degree (the eigenvalues of M lie in (0, 2) when
 * every drone reaches a referenced one).
 * - Continuous: the thesis' x' = -L x for double-integrator drones, with a position and a
 *   velocity term: a_i = -k_p [M e]_i - k_v [M e']_i, e' = v - v_ref.
 * - Discrete: the thesis' stochastic matrix L_k = I - eps_k M (rows sum to 1, l_ii = 1 - eps_k > 0,
 *   eps_k = 1 - exp(-discreteRate dt)), iterated once per tick on virtual slot offsets xi that
 *   start at the measured offsets: xi(k+1) = L_k xi(k) (the reference node holds 0), and each
 *   drone tracks its virtual slot p_ref + xi with a_i = k_p (p_ref + xi - p) + k_v (v_ref + xi' - v).
 * The reference input is what moves the formation: the referenced drones are pulled to their
 * moving slots, and the others follow through the graph.
 *
 * O(n + edges) per step, allocation-free after create().
 */
class ConsensusController final : public FormationController
{
public:
    /// `adjacency` n x n (row i: whom drone i follows, formation::InteractionGraph::
    /// weightedAdjacency()), finite, >= 0, zero diagonal; `referenceWeights` n values b_i, finite
    /// and >= 0; every drone must reach a drone with b > 0 along its follow edges, or its offset
    /// never converges. The Error names "ConsensusController.<argument>" or the settings' field.
    /// Precondition (asserted): the vehicle's mass, gravity and alpha_max are positive.
    static Result<std::unique_ptr<ConsensusController>> create(const Eigen::MatrixXd &adjacency,
                                                               const Eigen::VectorXd &referenceWeights,
                                                               const ConsensusSettings &settings,
                                                               const AccelerationCommand &vehicle);

    int droneCount() const override { return m_drones; }
    ControllerTick step(double t, double dt, std::span<const ControlledDrone> drones,
                        std::span<ControlCommand> out) override;
    /// The discrete form starts its virtual slots again from the measured offsets.
    void reset() override { m_started = false; }

    /// The discrete form's L_k for a tick of dt [s]: n x (n + 1), column n the reference node.
    /// For tests and docs (allocates).
    Eigen::MatrixXd stochasticMatrix(double dt) const;

private:
    ConsensusController(const Eigen::MatrixXd &adjacency, const Eigen::VectorXd &referenceWeights,
                        const ConsensusSettings &settings, const AccelerationCommand &vehicle);

    /// eps_k of the discrete form for a tick of dt.
    double discreteStep(double dt) const;
    void stepContinuous(std::span<const ControlledDrone> drones, std::span<ControlCommand> out);
    void stepDiscrete(double dt, std::span<const ControlledDrone> drones, std::span<ControlCommand> out);

    int m_drones;
    ConsensusSettings m_settings;
    AccelerationCommand m_vehicle;
    // The follow edges in compressed rows: drone i follows m_neighbour[k] with weight m_weight[k]
    // for k in [m_rowStart[i], m_rowStart[i + 1]).
    std::vector<int> m_rowStart;
    std::vector<int> m_neighbour;
    std::vector<double> m_weight;
    std::vector<double> m_referenceWeight; ///< b_i
    std::vector<double> m_inverseTotal;    ///< 1 / D~_ii
    // Per-step buffers: the measured offsets (continuous) or the virtual ones (discrete).
    std::vector<Eigen::Vector3d> m_offset, m_offsetRate, m_next;
    bool m_started = false;
};

} // namespace swarm::control

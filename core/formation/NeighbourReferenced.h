#pragma once

#include "formation/InteractionGraph.h"
#include "formation/ReferenceGenerator.h"
#include "util/Result.h"

#include <Eigen/Core>

#include <vector>

namespace swarm::formation {

/// Neighbour-referenced formation (thesis §4.1, fig. 6b): every drone follows one or more
/// neighbours through the interaction graph (§4.3), each with the desired relative offset.
///
/// With N_i the drones i follows (the edges i -> j of a directed graph, both ends of an undirected
/// edge) and w_ij the edge weights, drone i tracks the weighted mean over its neighbours of the
/// neighbour's *measured* state plus the relative slot, turned by the mission heading psi:
///   p_i = sum_j w_ij (x_j + R(psi)(o_i - o_j)) / sum_j w_ij,  v_i likewise with v_j + turn rate.
/// Anchored drones (the "several leaders") count the mission as one more neighbour of weight 1,
/// whose state is the formation reference point: p_m + R(psi) o_i, v_m + turn rate. Without an
/// anchor the formation would keep its shape but never go anywhere, so at least one is required,
/// and every drone's chain of neighbours must end at an anchor (FormationValidator).
/// The last drone of a long chain inherits the errors of all its predecessors (§4.1).
class NeighbourReferenced final : public ReferenceGenerator
{
public:
    /// offsets: one per drone, relative to the formation reference point.
    static Result<NeighbourReferenced> create(std::vector<Eigen::Vector3d> offsets,
                                              const InteractionGraph &graph,
                                              std::vector<int> anchors,
                                              const QString &context = QStringLiteral("formation"));

    Taxonomy taxonomy() const override { return Taxonomy::NeighbourReferenced; }
    int droneCount() const override { return static_cast<int>(m_offsets.size()); }
    const std::vector<Eigen::Vector3d> &offsets() const { return m_offsets; }

    void references(SwarmState swarm, const MissionReference &mission,
                    std::span<SlotReference> out) const override;

private:
    struct Neighbour
    {
        int drone = 0;
        double weight = 1.0;
    };

    NeighbourReferenced(std::vector<Eigen::Vector3d> offsets, const InteractionGraph &graph,
                        const std::vector<int> &anchors);

    std::vector<Eigen::Vector3d> m_offsets;
    // The neighbours of drone i are m_neighbours[m_first[i] .. m_first[i + 1]) (compressed rows,
    // built once so a tick walks flat arrays).
    std::vector<std::size_t> m_first;
    std::vector<Neighbour> m_neighbours;
    std::vector<double> m_missionWeight; ///< 1 for anchored drones, else 0
    std::vector<double> m_totalWeight;
};

} // namespace swarm::formation

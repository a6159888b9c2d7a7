#pragma once

#include "util/Result.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace swarm::formation {

/// How far a drone is from a slot, as the assignment sees it.
enum class AssignmentMetric {
    /// |p - s|: minimises the total travel. The property relied on: in an assignment that
    /// minimises the sum of plain distances no two straight paths cross. If the paths a -> y and
    /// b -> x met at a point X, then by the triangle inequality (strict unless the four points are
    /// collinear) |a x| + |b y| <= |a X| + |X x| + |b X| + |X y| = |a y| + |b x|, so swapping the
    /// two goals would be shorter. Drones flying straight to their slots therefore never head
    /// through a common point from different sides, the symmetric crossing in which the MPC's
    /// collision terms cancel and the swarm stalls (docs/controller.md, 5. Formation taxonomy).
    Distance,
    /// |p - s|^2: minimises the sum of squares (CAPT, Turpin et al.). Its guarantee is different:
    /// synchronised straight-line motions (all start and arrive together) keep the drones apart,
    /// but the segments themselves may cross, at different times. The MPC does not synchronise
    /// arrivals, so this is not the default.
    SquaredDistance,
};

/// Assigns drones to formation slots at minimum total cost (AssignmentSolver: Hungarian method plus
/// the lexicographic tie rule). Run it when a formation is entered or changed, not every tick: it
/// allocates.
///
/// Ties matter here: four drones on a square going to a diamond have two optimal assignments,
/// everyone a quarter turn clockwise or everyone counter-clockwise. Picking by noise would let the
/// choice flip between ticks, sending the drones back and forth around the symmetric point; the
/// index rule picks one and keeps it.
class SlotAssigner
{
public:
    static constexpr double kDefaultTieTolerance = 1e-6; ///< [m] or [m^2], per drone

    static Eigen::MatrixXd costMatrix(std::span<const Eigen::Vector3d> drones,
                                      std::span<const Eigen::Vector3d> slotPositions,
                                      AssignmentMetric metric = AssignmentMetric::Distance);

    /// slotOfDrone[i] is the slot drone i flies; drones.size() <= slotPositions.size() (spare
    /// slots stay empty). Errors name "assignment.drones[i]" / "assignment.slots[j]" for
    /// non-finite positions.
    static Result<std::vector<int>> assign(std::span<const Eigen::Vector3d> drones,
                                           std::span<const Eigen::Vector3d> slotPositions,
                                           AssignmentMetric metric = AssignmentMetric::Distance,
                                           double tieTolerance = kDefaultTieTolerance);

    /// Keeps `current` (a valid slotOfDrone) unless the optimum is cheaper by more than
    /// `hysteresis` (in the metric's unit), so re-solving every so often cannot chatter.
    static Result<std::vector<int>> reassign(std::span<const int> current,
                                             std::span<const Eigen::Vector3d> drones,
                                             std::span<const Eigen::Vector3d> slotPositions,
                                             double hysteresis,
                                             AssignmentMetric metric = AssignmentMetric::Distance);

    /// The per-drone offsets a ReferenceGenerator takes: out[i] = slotPositions[slotOfDrone[i]].
    static std::vector<Eigen::Vector3d> slotsForDrones(
        std::span<const Eigen::Vector3d> slotPositions, std::span<const int> slotOfDrone);
};

} // namespace swarm::formation

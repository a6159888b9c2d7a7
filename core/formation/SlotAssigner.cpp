#include "formation/SlotAssigner.h"

#include "formation/AssignmentSolver.h"

#include <cassert>
#include <cmath>
#include <utility>

namespace swarm::formation {

namespace {

Status checkPositions(std::span<const Eigen::Vector3d> points, const QString &field)
{
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!points[i].allFinite()) {
            return makeError(QStringLiteral("assignment.%1[%2]").arg(field).arg(i),
                             QStringLiteral("position must be finite, got (%1, %2, %3)")
                                 .arg(points[i].x())
                                 .arg(points[i].y())
                                 .arg(points[i].z()));
        }
    }
    return Done{};
}

bool isValidAssignment(std::span<const int> slotOfDrone, std::size_t drones,
                       std::size_t slotPositions)
{
    if (slotOfDrone.size() != drones)
        return false;
    std::vector<bool> taken(slotPositions, false);
    for (const int slot : slotOfDrone) {
        if (slot < 0 || static_cast<std::size_t>(slot) >= slotPositions
            || taken[static_cast<std::size_t>(slot)])
            return false;
        taken[static_cast<std::size_t>(slot)] = true;
    }
    return true;
}

} // namespace

Eigen::MatrixXd SlotAssigner::costMatrix(std::span<const Eigen::Vector3d> drones,
                                         std::span<const Eigen::Vector3d> slotPositions,
                                         AssignmentMetric metric)
{
    Eigen::MatrixXd cost(static_cast<Eigen::Index>(drones.size()),
                         static_cast<Eigen::Index>(slotPositions.size()));
    for (std::size_t i = 0; i < drones.size(); ++i) {
        for (std::size_t j = 0; j < slotPositions.size(); ++j) {
            const double squared = (drones[i] - slotPositions[j]).squaredNorm();
            cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
                metric == AssignmentMetric::Distance ? std::sqrt(squared) : squared;
        }
    }
    return cost;
}

Result<std::vector<int>> SlotAssigner::assign(std::span<const Eigen::Vector3d> drones,
                                              std::span<const Eigen::Vector3d> slotPositions,
                                              AssignmentMetric metric, double tieTolerance)
{
    if (Status status = checkPositions(drones, QStringLiteral("drones")); !status)
        return status.error();
    if (Status status = checkPositions(slotPositions, QStringLiteral("slots")); !status)
        return status.error();
    Result<Assignment> solved =
        AssignmentSolver::solve(costMatrix(drones, slotPositions, metric), tieTolerance);
    if (!solved)
        return solved.error();
    return std::move(solved).value().columnOfRow;
}

Result<std::vector<int>> SlotAssigner::reassign(std::span<const int> current,
                                                std::span<const Eigen::Vector3d> drones,
                                                std::span<const Eigen::Vector3d> slotPositions,
                                                double hysteresis, AssignmentMetric metric)
{
    Result<std::vector<int>> best = assign(drones, slotPositions, metric);
    if (!best || !isValidAssignment(current, drones.size(), slotPositions.size()))
        return best;
    const Eigen::MatrixXd cost = costMatrix(drones, slotPositions, metric);
    const std::vector<int> kept(current.begin(), current.end());
    if (AssignmentSolver::totalCost(cost, kept)
        <= AssignmentSolver::totalCost(cost, best.value()) + hysteresis)
        return kept;
    return best;
}

std::vector<Eigen::Vector3d> SlotAssigner::slotsForDrones(
    std::span<const Eigen::Vector3d> slotPositions, std::span<const int> slotOfDrone)
{
    assert(isValidAssignment(slotOfDrone, slotOfDrone.size(), slotPositions.size()));
    std::vector<Eigen::Vector3d> perDrone;
    perDrone.reserve(slotOfDrone.size());
    for (const int slot : slotOfDrone)
        perDrone.push_back(slotPositions[static_cast<std::size_t>(slot)]);
    return perDrone;
}

} // namespace swarm::formation

#include "formation/ShapeLayout.h"

#include "formation/Yaw.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace swarm::formation {

namespace {

int exactSquareRoot(int count)
{
    const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(count))));
    return k * k == count ? k : -1;
}

void centreOnCentroid(std::vector<Eigen::Vector3d> &layout)
{
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d &slot : layout)
        centroid += slot;
    centroid /= static_cast<double>(layout.size());
    for (Eigen::Vector3d &slot : layout)
        slot -= centroid;
}

/// Rows across the heading (along y), row 0 in front; `columns` per row except a shorter last row,
/// which is centred laterally so the layout stays symmetric about the heading.
std::vector<Eigen::Vector3d> rows(int count, int columns, double spacing)
{
    std::vector<Eigen::Vector3d> layout;
    layout.reserve(static_cast<std::size_t>(count));
    for (int index = 0; index < count; ++index) {
        const int row = index / columns;
        const int column = index % columns;
        const int inThisRow = std::min(columns, count - row * columns);
        const double lateral = (0.5 * (inThisRow - 1) - column) * spacing; // slot 0 leftmost (+y)
        layout.emplace_back(-row * spacing, lateral, 0.0);
    }
    centreOnCentroid(layout);
    return layout;
}

/// Wedge (forward = +1) and V (forward = -1): apex, then alternately left and right arm.
std::vector<Eigen::Vector3d> arms(int count, double spacing, double forward)
{
    const double back = std::cos(ShapeLayout::kArmHalfAngle) * spacing;
    const double side = std::sin(ShapeLayout::kArmHalfAngle) * spacing;
    std::vector<Eigen::Vector3d> layout;
    layout.reserve(static_cast<std::size_t>(count));
    layout.emplace_back(0.0, 0.0, 0.0);
    for (int index = 1; index < count; ++index) {
        const int rank = (index + 1) / 2;
        const double leftOrRight = index % 2 == 1 ? 1.0 : -1.0;
        layout.emplace_back(-forward * rank * back, leftOrRight * rank * side, 0.0);
    }
    centreOnCentroid(layout);
    return layout;
}

std::vector<Eigen::Vector3d> circle(int count, double spacing)
{
    // Chord between neighbours: 2 R sin(pi/n) = spacing.
    const double radius = spacing / (2.0 * std::sin(std::numbers::pi / count));
    std::vector<Eigen::Vector3d> layout;
    layout.reserve(static_cast<std::size_t>(count));
    for (int index = 0; index < count; ++index) {
        const double angle = 2.0 * std::numbers::pi * index / count;
        layout.emplace_back(radius * std::cos(angle), radius * std::sin(angle), 0.0);
    }
    return layout;
}

} // namespace

bool ShapeLayout::admits(ShapeKind kind, int count)
{
    switch (kind) {
    case ShapeKind::Line:
    case ShapeKind::Column:
    case ShapeKind::Grid:
    case ShapeKind::Custom:
        return count >= 1;
    case ShapeKind::Square:
    case ShapeKind::Diamond:
        return count >= 4 && exactSquareRoot(count) >= 2;
    case ShapeKind::Wedge:
    case ShapeKind::V:
        return count >= 3;
    case ShapeKind::Circle:
        return count >= 2;
    }
    return false;
}

QString ShapeLayout::admittedCounts(ShapeKind kind)
{
    switch (kind) {
    case ShapeKind::Line:
    case ShapeKind::Column:
    case ShapeKind::Grid:
        return QStringLiteral("n >= 1");
    case ShapeKind::Square:
    case ShapeKind::Diamond:
        return QStringLiteral("n = k*k with k >= 2 (4, 9, 16, ...)");
    case ShapeKind::Wedge:
    case ShapeKind::V:
        return QStringLiteral("n >= 3");
    case ShapeKind::Circle:
        return QStringLiteral("n >= 2");
    case ShapeKind::Custom:
        return QStringLiteral("exactly as many drones as listed slots");
    }
    return {};
}

std::vector<Eigen::Vector3d> ShapeLayout::offsets(ShapeKind kind, int count, double spacing)
{
    assert(kind != ShapeKind::Custom && admits(kind, count) && spacing > 0.0);
    switch (kind) {
    case ShapeKind::Line:
        return rows(count, count, spacing);
    case ShapeKind::Column:
        return rows(count, 1, spacing);
    case ShapeKind::Square:
        return rows(count, exactSquareRoot(count), spacing);
    case ShapeKind::Diamond: {
        std::vector<Eigen::Vector3d> layout = rows(count, exactSquareRoot(count), spacing);
        // Turn the square by -45 deg so its front-left corner becomes the front vertex.
        const YawRotation turn(-std::numbers::pi / 4.0);
        for (Eigen::Vector3d &slot : layout)
            slot = turn.apply(slot);
        return layout;
    }
    case ShapeKind::Wedge:
        return arms(count, spacing, 1.0);
    case ShapeKind::V:
        return arms(count, spacing, -1.0);
    case ShapeKind::Circle:
        return circle(count, spacing);
    case ShapeKind::Grid:
        return rows(count, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count)))),
                    spacing);
    case ShapeKind::Custom:
        break;
    }
    return {};
}

} // namespace swarm::formation

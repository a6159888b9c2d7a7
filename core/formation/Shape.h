#pragma once

#include "formation/ShapeKind.h"
#include "util/Result.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace swarm::formation {

/// A formation shape and where it sits. World frame z up, SI units.
///
/// The formation reference point is (centre.x, centre.y, altitude). Slot offsets are relative to
/// it: the layout of ShapeLayout (centroid-centred) for the built-in kinds, the listed slots as
/// given for Custom; either is turned by `rotation` about z. The taxonomies (ReferenceGenerator)
/// move the reference point along the mission trajectory and may turn the offsets further by the
/// mission heading; centre and altitude place the formation when there is no trajectory (hover,
/// the editor, the initial slot assignment).
struct Shape
{
    ShapeKind kind = ShapeKind::Diamond;
    double spacing = 0.5;  ///< [m] distance between the two closest slots (built-in kinds)
    double rotation = 0.0; ///< [rad] about world z, positive counter-clockwise from above
    double altitude = 1.0; ///< [m] z of the reference point
    Eigen::Vector2d centre = Eigen::Vector2d::Zero(); ///< [m] x, y of the reference point
    std::vector<Eigen::Vector3d> customSlots;         ///< [m] Custom only, formation frame

    static Shape builtIn(ShapeKind kind, double spacing);
    static Shape custom(std::vector<Eigen::Vector3d> listed);

    Eigen::Vector3d referencePoint() const { return {centre.x(), centre.y(), altitude}; }

    /// Checks the parameters (finite; spacing > 0 for built-in kinds) and that `count` drones fit
    /// the shape. Error.where names the field under `context`, e.g. "formation.spacing".
    Status check(int count, const QString &context = QStringLiteral("formation")) const;

    /// The `count` slot offsets relative to the reference point, turned by `rotation`.
    Result<std::vector<Eigen::Vector3d>> slotOffsets(
        int count, const QString &context = QStringLiteral("formation")) const;

    /// referencePoint() + slotOffsets(count): where the drones hover in formation.
    Result<std::vector<Eigen::Vector3d>> slotPositions(
        int count, const QString &context = QStringLiteral("formation")) const;
};

} // namespace swarm::formation

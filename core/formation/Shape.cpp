#include "formation/Shape.h"

#include "formation/FormationValidator.h"
#include "formation/ShapeLayout.h"
#include "formation/Yaw.h"

#include <cmath>
#include <utility>

namespace swarm::formation {

Shape Shape::builtIn(ShapeKind kind, double spacing)
{
    Shape shape;
    shape.kind = kind;
    shape.spacing = spacing;
    return shape;
}

Shape Shape::custom(std::vector<Eigen::Vector3d> listed)
{
    Shape shape;
    shape.kind = ShapeKind::Custom;
    shape.customSlots = std::move(listed);
    return shape;
}

Status Shape::check(int count, const QString &context) const
{
    const QString prefix = context + QLatin1Char('.');
    if (kind != ShapeKind::Custom && !(std::isfinite(spacing) && spacing > 0.0)) {
        return makeError(prefix + QStringLiteral("spacing"),
                         QStringLiteral("must be a finite distance > 0 m, got %1").arg(spacing));
    }
    if (!std::isfinite(rotation)) {
        return makeError(prefix + QStringLiteral("rotation"),
                         QStringLiteral("must be a finite angle in radians, got %1").arg(rotation));
    }
    if (!std::isfinite(altitude)) {
        return makeError(prefix + QStringLiteral("altitude"),
                         QStringLiteral("must be a finite height in metres, got %1").arg(altitude));
    }
    if (!centre.allFinite()) {
        return makeError(prefix + QStringLiteral("centre"),
                         QStringLiteral("must be finite x, y in metres, got (%1, %2)")
                             .arg(centre.x())
                             .arg(centre.y()));
    }
    if (count < 1) {
        return makeError(prefix + QStringLiteral("shape"),
                         QStringLiteral("the swarm has no drones to place"));
    }
    if (kind == ShapeKind::Custom) {
        if (static_cast<int>(customSlots.size()) != count) {
            return makeError(prefix + QStringLiteral("slots"),
                             QStringLiteral("lists %1 slots but the swarm has %2 drones")
                                 .arg(customSlots.size())
                                 .arg(count));
        }
        return FormationValidator::checkFinite(customSlots, context);
    }
    if (!ShapeLayout::admits(kind, count)) {
        return makeError(prefix + QStringLiteral("shape"),
                         QStringLiteral("a %1 admits %2 drones, the swarm has %3")
                             .arg(shapeKindName(kind), ShapeLayout::admittedCounts(kind))
                             .arg(count));
    }
    return Done{};
}

Result<std::vector<Eigen::Vector3d>> Shape::slotOffsets(int count, const QString &context) const
{
    if (Status status = check(count, context); !status)
        return status.error();
    std::vector<Eigen::Vector3d> offsets =
        kind == ShapeKind::Custom ? customSlots : ShapeLayout::offsets(kind, count, spacing);
    const YawRotation turn(rotation);
    for (Eigen::Vector3d &slot : offsets)
        slot = turn.apply(slot);
    return offsets;
}

Result<std::vector<Eigen::Vector3d>> Shape::slotPositions(int count, const QString &context) const
{
    Result<std::vector<Eigen::Vector3d>> offsets = slotOffsets(count, context);
    if (!offsets)
        return offsets;
    std::vector<Eigen::Vector3d> positions = std::move(offsets).value();
    const Eigen::Vector3d reference = referencePoint();
    for (Eigen::Vector3d &position : positions)
        position += reference;
    return positions;
}

} // namespace swarm::formation

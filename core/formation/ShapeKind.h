#pragma once

#include <QString>

#include <optional>

namespace swarm::formation {

/// The formation shapes of thesis §4.1 (after Balch & Arkin [11]) plus the ones operators ask for.
/// The admitted drone counts and the layouts are documented in ShapeLayout.h.
enum class ShapeKind {
    Line,    ///< abreast: side by side, across the heading
    Column,  ///< one behind the other, along the heading
    Diamond, ///< a square lattice turned 45 degrees, one vertex forward (the thesis shape)
    Square,  ///< a square lattice, one side forward
    Wedge,   ///< apex forward, two arms trailing back (Λ when the heading points up the page)
    V,       ///< apex at the rear, two arms reaching forward (V when the heading points up)
    Circle,  ///< a regular polygon
    Grid,    ///< rows across the heading, as close to square as the count allows
    Custom,  ///< slots listed by the user
};

/// The name used in formation files ("line", "column", "diamond", "square", "wedge", "v",
/// "circle", "grid", "custom").
QString shapeKindName(ShapeKind kind);

/// Parses a name from a formation file (case-insensitive); nullopt when unknown.
std::optional<ShapeKind> shapeKindFromName(const QString &name);

} // namespace swarm::formation

#include "formation/ShapeKind.h"

#include <array>
#include <utility>

namespace swarm::formation {

namespace {

constexpr std::array<std::pair<ShapeKind, const char *>, 9> kShapeNames{{
    {ShapeKind::Line, "line"},
    {ShapeKind::Column, "column"},
    {ShapeKind::Diamond, "diamond"},
    {ShapeKind::Square, "square"},
    {ShapeKind::Wedge, "wedge"},
    {ShapeKind::V, "v"},
    {ShapeKind::Circle, "circle"},
    {ShapeKind::Grid, "grid"},
    {ShapeKind::Custom, "custom"},
}};

} // namespace

QString shapeKindName(ShapeKind kind)
{
    for (const auto &[k, name] : kShapeNames) {
        if (k == kind)
            return QString::fromLatin1(name);
    }
    return QStringLiteral("unknown");
}

std::optional<ShapeKind> shapeKindFromName(const QString &name)
{
    const QString key = name.trimmed().toLower();
    for (const auto &[k, n] : kShapeNames) {
        if (key == QLatin1String(n))
            return k;
    }
    return std::nullopt;
}

} // namespace swarm::formation

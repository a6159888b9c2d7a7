#include "formation/Taxonomy.h"

#include <array>
#include <utility>

namespace swarm::formation {

namespace {

constexpr std::array<std::pair<Taxonomy, const char *>, 5> kTaxonomyNames{{
    {Taxonomy::LeaderReferenced, "leader-referenced"},
    {Taxonomy::NeighbourReferenced, "neighbour-referenced"},
    {Taxonomy::FormationLeader, "formation-leader"},
    {Taxonomy::UnitCentred, "unit-centred"},
    {Taxonomy::VirtualStructure, "virtual-structure"},
}};

} // namespace

QString taxonomyName(Taxonomy taxonomy)
{
    for (const auto &[t, name] : kTaxonomyNames) {
        if (t == taxonomy)
            return QString::fromLatin1(name);
    }
    return QStringLiteral("unknown");
}

std::optional<Taxonomy> taxonomyFromName(const QString &name)
{
    QString key = name.trimmed().toLower();
    key.replace(QLatin1Char('_'), QLatin1Char('-'));
    key.replace(QLatin1String("neighbor"), QLatin1String("neighbour"));
    key.replace(QLatin1String("centered"), QLatin1String("centred"));
    for (const auto &[t, n] : kTaxonomyNames) {
        if (key == QLatin1String(n))
            return t;
    }
    return std::nullopt;
}

} // namespace swarm::formation

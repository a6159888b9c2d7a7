#pragma once

#include <QString>

#include <optional>

namespace swarm::formation {

/// The formation taxonomy of thesis §4.1 (figure 6).
enum class Taxonomy {
    LeaderReferenced,    ///< leader-follower, one leader for the whole group (fig. 6a)
    NeighbourReferenced, ///< leader-follower, each drone follows its neighbours (fig. 6b)
    FormationLeader,     ///< neighbour-referenced with a leader that has no leader (fig. 6c)
    UnitCentred,         ///< virtual structure around the swarm's centre of mass (fig. 6d)
    VirtualStructure,    ///< purely virtual structure on a known trajectory (fig. 6e)
};

/// The name used in formation files: "leader-referenced", "neighbour-referenced",
/// "formation-leader", "unit-centred", "virtual-structure".
QString taxonomyName(Taxonomy taxonomy);

/// Parses a name from a formation file (case-insensitive; "neighbor"/"centered" spellings too).
std::optional<Taxonomy> taxonomyFromName(const QString &name);

} // namespace swarm::formation

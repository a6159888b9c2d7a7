#pragma once

#include "mission/Mission.h"

namespace swarm::mission {

/// Turns mission JSON into a Mission: syntax, types, required and unknown fields, names (shape,
/// taxonomy, phase and fault kinds, drone references), URIs and vehicle files. Ranges and
/// cross-checks are MissionValidator's; Mission::fromJson runs both.
class MissionReader
{
public:
    static Result<Mission> read(const QByteArray &json, const QString &sourceName);
};

} // namespace swarm::mission

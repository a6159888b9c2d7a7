#pragma once

#include "mission/Mission.h"

#include <QJsonObject>

namespace swarm::mission {

/// The canonical JSON of a mission: every field, defaults included, drones referred to by name.
/// MissionReader reads it back to the same mission.
class MissionWriter
{
public:
    static QJsonObject write(const Mission &mission);
};

} // namespace swarm::mission

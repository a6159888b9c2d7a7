#pragma once

#include "mission/Mission.h"

namespace swarm::mission {

/// The ranges and cross-checks of a mission (docs/missions.md, "Checks"): unique names, radio
/// ids and rigid bodies; formations that admit the swarm (core/formation's validators); phases in
/// flying order; fault targets that exist; every number finite and in its documented range.
/// Error.where is "<source>: <field path>".
class MissionValidator
{
public:
    static Status validate(const Mission &mission, const QString &source);
};

} // namespace swarm::mission

#pragma once

#include "formation/FormationSpec.h"
#include "formation/ReferenceGenerator.h"
#include "util/Result.h"

#include <memory>
#include <span>

namespace swarm::formation {

/// Builds the ReferenceGenerator of a FormationSpec for `droneCount` drones, after checking the
/// shape, the slot separation (FormationValidator), the leader and the graph. Error.where names
/// the field under `context` ("formation.slots[2]", "formation.leader", ...).
class ReferenceGeneratorFactory
{
public:
    /// slotOfDrone: which slot each drone flies (SlotAssigner); empty means drone i flies slot i.
    static Result<std::unique_ptr<ReferenceGenerator>> create(
        const FormationSpec &spec, int droneCount, std::span<const int> slotOfDrone = {},
        const QString &context = QStringLiteral("formation"));
};

} // namespace swarm::formation

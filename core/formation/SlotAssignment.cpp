#include "formation/SlotAssignment.h"

namespace swarm::formation {

QString slotAssignmentName(SlotAssignment assignment)
{
    return assignment == SlotAssignment::AsListed ? QStringLiteral("as_listed") : QStringLiteral("least_travel");
}

std::optional<SlotAssignment> slotAssignmentFromName(const QString &name)
{
    if (name == QLatin1String("least_travel"))
        return SlotAssignment::LeastTravel;
    if (name == QLatin1String("as_listed"))
        return SlotAssignment::AsListed;
    return std::nullopt;
}

} // namespace swarm::formation

#include "formation/ReferenceGeneratorFactory.h"

#include "formation/FormationLeader.h"
#include "formation/FormationValidator.h"
#include "formation/LeaderReferenced.h"
#include "formation/NeighbourReferenced.h"
#include "formation/SlotAssigner.h"
#include "formation/UnitCentred.h"
#include "formation/VirtualStructure.h"

#include <utility>

namespace swarm::formation {

namespace {

template <typename Generator>
Result<std::unique_ptr<ReferenceGenerator>> boxed(Result<Generator> generator)
{
    if (!generator)
        return generator.error();
    return std::unique_ptr<ReferenceGenerator>(
        std::make_unique<Generator>(std::move(generator).value()));
}

Status checkSlotOfDrone(std::span<const int> slotOfDrone, int droneCount, const QString &context)
{
    const QString where = context + QStringLiteral(".assignment");
    if (static_cast<int>(slotOfDrone.size()) != droneCount) {
        return makeError(where, QStringLiteral("assigns %1 drones but the swarm has %2")
                                    .arg(slotOfDrone.size())
                                    .arg(droneCount));
    }
    std::vector<bool> taken(static_cast<std::size_t>(droneCount), false);
    for (std::size_t i = 0; i < slotOfDrone.size(); ++i) {
        const int slot = slotOfDrone[i];
        if (slot < 0 || slot >= droneCount || taken[static_cast<std::size_t>(slot)]) {
            return makeError(where + QStringLiteral("[%1]").arg(i),
                             QStringLiteral("slot %1 is out of range or already taken").arg(slot));
        }
        taken[static_cast<std::size_t>(slot)] = true;
    }
    return Done{};
}

} // namespace

Result<std::unique_ptr<ReferenceGenerator>> ReferenceGeneratorFactory::create(
    const FormationSpec &spec, int droneCount, std::span<const int> slotOfDrone,
    const QString &context)
{
    Result<std::vector<Eigen::Vector3d>> shapeSlots = spec.shape.slotOffsets(droneCount, context);
    if (!shapeSlots)
        return shapeSlots.error();
    if (Status status =
            FormationValidator::checkSeparation(shapeSlots.value(), spec.collisionRadius, context);
        !status)
        return status.error();

    std::vector<Eigen::Vector3d> offsets = std::move(shapeSlots).value();
    if (!slotOfDrone.empty()) {
        if (Status status = checkSlotOfDrone(slotOfDrone, droneCount, context); !status)
            return status.error();
        offsets = SlotAssigner::slotsForDrones(offsets, slotOfDrone);
    }

    switch (spec.taxonomy) {
    case Taxonomy::LeaderReferenced:
        return boxed(LeaderReferenced::create(std::move(offsets), spec.leader, context));
    case Taxonomy::NeighbourReferenced:
        return boxed(
            NeighbourReferenced::create(std::move(offsets), spec.graph, spec.anchors, context));
    case Taxonomy::FormationLeader:
        return boxed(FormationLeader::create(std::move(offsets), spec.graph, spec.leader, context));
    case Taxonomy::UnitCentred:
        return boxed(UnitCentred::create(std::move(offsets), spec.maxLead, context));
    case Taxonomy::VirtualStructure:
        return boxed(VirtualStructure::create(std::move(offsets), context));
    }
    return makeError(context + QStringLiteral(".taxonomy"), QStringLiteral("unknown taxonomy"));
}

} // namespace swarm::formation

#pragma once

#include "formation/MissionReference.h"
#include "formation/SlotReference.h"
#include "formation/SwarmState.h"
#include "formation/Taxonomy.h"

#include <span>

namespace swarm::formation {

/// Turns the measured swarm and the mission reference into one reference per drone, every control
/// tick (thesis §4.1; docs/architecture.md, Data flow of one control tick). One implementation
/// per taxonomy.
///
/// Drone i flies slot offset i: the offsets are given per drone at construction, already permuted
/// by the slot assignment (SlotAssigner). In every taxonomy the offsets are turned by the mission
/// heading, and the velocity feed-forward includes the turn rate (yawRate e_z x offset).
///
/// Sizes are fixed at construction and references() allocates nothing, so the engine can call it
/// on its hot path. The implementations are immutable after construction and hence thread-safe.
class ReferenceGenerator
{
public:
    virtual ~ReferenceGenerator() = default;

    virtual Taxonomy taxonomy() const = 0;

    /// The number of drones the generator was built for.
    virtual int droneCount() const = 0;

    /// Writes out[i] for every drone i. Preconditions (asserted): swarm.size() == out.size() ==
    /// droneCount(); states and mission finite.
    virtual void references(SwarmState swarm, const MissionReference &mission,
                            std::span<SlotReference> out) const = 0;

protected:
    ReferenceGenerator() = default;
    ReferenceGenerator(const ReferenceGenerator &) = default;
    ReferenceGenerator &operator=(const ReferenceGenerator &) = default;
};

} // namespace swarm::formation

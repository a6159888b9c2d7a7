#pragma once

#include "formation/Shape.h"

namespace swarm::mission {

/// How a mission scales to another drone count for a comparison study ("study" in
/// docs/missions.md, docs/study.md): the drones stand on the floor in `start`'s layout (its kind,
/// spacing, rotation and centre; altitude and custom slots are not used), made from the first
/// drone of the file as a template. The formations keep their shapes, which
/// formation::Shape::slotOffsets scales to the count.
struct StudyScaling
{
    formation::Shape start;
};

} // namespace swarm::mission

#pragma once

#include "mission/Mission.h"
#include "util/Result.h"

#include <QString>

#include <optional>

namespace swarm::study {

/// A mission made for a drone count, or why that count cannot fly it (a study's skipped cell).
struct ResizedMission
{
    std::optional<mission::Mission> mission;
    QString skipped; ///< set when mission is empty: the shape or the file that refuses the count
};

/// Resizes a mission to `drones` by its study block (docs/study.md, "Resizing"): the drones are
/// made from the first one as a template (names cf1..cfN, rigid bodies 1..N, at most
/// kDronesPerDongle per dongle, the address's last byte the drone's number), standing in the
/// block's start layout; the formations keep their shapes, scaled to the count; the geofence grows
/// to hold the starts and the flown slots with a margin. A count a shape does not admit (a
/// diamond of 50) is skipped with its reason, never changed to a nearby one. A mission without a
/// study block flies only at its own size.
class MissionResizer
{
public:
    /// The pre-flight's radio budget refuses 8 drones on one dongle at 100 Hz (docs/missions.md,
    /// preflight.maxRadioLoad), so a resized swarm opens a new dongle every 7 drones.
    static constexpr int kDronesPerDongle = 7;
    static constexpr double kFenceMargin = 0.5; ///< m around the starts and the flown slots

    static ResizedMission resize(const mission::Mission &mission, int drones);
};

} // namespace swarm::study

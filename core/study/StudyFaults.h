#pragma once

#include "mission/Mission.h"

namespace swarm::study {

/// The faults of a study's `--faults` cells (docs/study.md, "Faults"): mid-flight, the last drone
/// loses its mocap body for kMocapLoss, and later its dongle blacks out for kRadioBlackout. Each is
/// longer than its safety timeout (safety.mocapTimeout 0.25 s, safety.radioTimeout 0.5 s by
/// default), so the rules' loss and recovery run, and short of the firmware's 2 s commander
/// watchdog that stops the motors (docs/engine.md, "Faults").
class StudyFaults
{
public:
    static constexpr double kMocapLoss = 0.6;     ///< s
    static constexpr double kRadioBlackout = 0.8; ///< s
    /// s from the run start to the take-off: connecting and the script's pre-flight rest.
    static constexpr double kBeforeTakeOff = 1.5;

    /// Appends the two faults to the mission's own, at 40 % and 65 % of its planned flight.
    static void add(mission::Mission &mission);
};

} // namespace swarm::study

#pragma once

#include "report/RunData.h"

#include <vector>

namespace swarm::report {

/// A time series; NaN values are gaps (QCustomPlot breaks the line there).
struct Series
{
    std::vector<double> t, value;
};

/// |p - p_ref| of one drone [m] at each of its samples; NaN while it is not airborne, where the
/// reference is the take-off or landing pad rather than a formation slot.
Series droneDeviation(const DroneSeries &drone);

/// The mean of the airborne drones' deviations at each tick [m]; ticks without an airborne drone
/// are gaps. Used to overlay runs with different drone counts.
Series meanDeviation(const RunData &run);

} // namespace swarm::report

#pragma once

#include "report/RunData.h"

#include <array>
#include <optional>

namespace swarm::report {

/// Position noise of one drone at rest (thesis §6.4): the spread of its position estimate while
/// it sits on the ground before its first take-off (idle, ready or landed).
struct DroneRestNoise
{
    int drone = 0;
    QString name;
    qint64 samples = 0;
    double duration = 0.0;             ///< s, first to last sample at rest
    std::array<double, 3> stddev{};    ///< m, x y z (sample standard deviation)
};

/// Fewer samples than this at rest give no estimate.
constexpr qint64 kMinRestSamples = 20;

/// One entry per drone with at least kMinRestSamples samples at rest.
std::vector<DroneRestNoise> restNoise(const RunData &run);

} // namespace swarm::report

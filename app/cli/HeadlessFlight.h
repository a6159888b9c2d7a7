#pragma once

#include <QJsonObject>

#include <cstdint>
#include <functional>

namespace swarm::app {

struct HeadlessFlightOptions
{
    int drones = 4;
    double figureEightSeconds = 20.0; ///< one lap of the figure-eight
    double height = 1.0;
    std::uint64_t seed = 1;
};

/// Flies the built-in simulated swarm on virtual time: take off with the per-drone hover loop,
/// go into a diamond (grid beyond 4 drones) under the centralized MPC, fly one figure-eight in
/// formation, land with the hover loop. Reports what happened per phase and per drone; progress(p)
/// gets 0..1 as the flight goes. (The engine's missions replace this fixed script.)
QJsonObject flyHeadless(const HeadlessFlightOptions &options, const std::function<void(double)> &progress);

} // namespace swarm::app

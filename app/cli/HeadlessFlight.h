#pragma once

#include <QJsonObject>

#include <cstdint>
#include <functional>

namespace swarm::app {

struct HeadlessFlightOptions
{
    int drones = 4;
    double hoverSeconds = 10.0;
    double height = 1.0;
    std::uint64_t seed = 1;
};

/// Flies the built-in simulated swarm through take-off, hover and landing with the per-drone hover
/// loop, on virtual time, and reports what happened per phase and per drone. progress(p) gets
/// 0..1 as the flight goes.
QJsonObject flyHeadless(const HeadlessFlightOptions &options, const std::function<void(double)> &progress);

} // namespace swarm::app

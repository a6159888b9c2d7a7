#pragma once

#include <QJsonObject>

#include <cstdint>

namespace swarm::bench {

/// Simulates n drones taking off and hovering for 'seconds' of simulated time, with firmware,
/// mocap and radio simulation on and the hover loop closing the loop at 100 Hz, on
/// one thread. Returns the figures, realtime_factor among them.
QJsonObject runSimBenchmark(int drones, double seconds, std::uint64_t seed);

} // namespace swarm::bench

#pragma once

#include "util/Result.h"

#include <QJsonObject>

#include <cstdint>
#include <vector>

namespace swarm::bench {

/// What `swarmstation-bench connect` runs.
struct ConnectBenchmarkOptions
{
    std::vector<int> droneCounts{1, 4, 10};
    int perDongle = 10; ///< drones sharing one simulated Crazyradio; 10: all of them on one
    std::uint64_t seed = 1;
};

/**
 * Connect time of a simulated swarm through the whole engine (SwarmEngine on the simulated
 * world, ConnectCommand for every drone, virtual time), for each drone count twice: with an empty
 * log TOC cache (cold: every drone downloads its TOC) and again with the cache the cold connect
 * left (warm: no GET_ITEM_V2 at all). The cache is a temporary folder per count, handed to the
 * engine through $SWARMSTATION_TOC_CACHE.
 *
 * Per run: run_seconds, the run clock from the connect command to the tick in which every drone
 * is Ready (the simulated radio models the exchange time and the dongle's packet budget, so it
 * is the figure a real swarm would approach); wall_seconds, the machine's time for those ticks;
 * and, counted on the engine's uplink packets, toc_info_requests and toc_item_requests.
 * Errors come from the engine's settings or from a drone that did not become Ready in 30 s.
 */
Result<QJsonObject> runConnectBenchmark(const ConnectBenchmarkOptions &options);

} // namespace swarm::bench

#pragma once

// A one-shot check of a Motive server for the GUI's mocap settings page: connect, listen for a
// while, report what was seen. Blocks the calling thread for about `listen` (plus the connect
// timeout if the server is silent), so the GUI calls it off its own thread.

#include "mocap/NatNetMessages.h"
#include "mocap/NatNetSettings.h"
#include "util/Result.h"

#include <chrono>
#include <cstdint>
#include <vector>

namespace swarm::mocap {

struct NatNetProbe
{
    natnet::ServerInfo serverInfo;
    double frameRate = 0.0; ///< Hz, mean over the listen ((frames - 1) / time between first and last)
    std::uint64_t framesReceived = 0;
    std::uint64_t decodeErrors = 0;
    std::vector<int> rigidBodyIds; ///< sorted, every id seen
    bool multicast = false; ///< the transport that was used
};

/// Connects with `settings` (an error if the server does not answer, as NatNetClient::start),
/// listens for `listen` and returns the server info, the measured frame rate and the rigid-body
/// ids seen. Zero frames is not an error (Motive connected but not streaming): frameRate is 0.
Result<NatNetProbe> probeNatNetServer(const NatNetSettings &settings, std::chrono::milliseconds listen);

} // namespace swarm::mocap

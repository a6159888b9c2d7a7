#include "NatNetProbe.h"

#include "NatNetClient.h"

#include <thread>

namespace swarm::mocap {

Result<NatNetProbe> probeNatNetServer(const NatNetSettings &settings, std::chrono::milliseconds listen)
{
    NatNetClient client(settings);
    if (Status started = client.start(); !started)
        return started.error();
    std::this_thread::sleep_for(listen);
    client.stop();
    const NatNetStatistics s = client.statistics();
    NatNetProbe probe;
    if (s.serverInfo)
        probe.serverInfo = *s.serverInfo;
    probe.frameRate = s.meanFrameRate();
    probe.framesReceived = s.framesReceived;
    probe.decodeErrors = s.decodeErrors;
    probe.rigidBodyIds = s.rigidBodyIdsSeen;
    probe.multicast = s.multicast;
    return probe;
}

} // namespace swarm::mocap

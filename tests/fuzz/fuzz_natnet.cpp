// NatNet datagrams from the network (core/mocap/NatNetPacket.cpp): the header, the server info
// (NAT_SERVERINFO) and the frame of data for the NatNet version the first two input bytes name
// (major, minor: the layouts differ between 3.0, 4.0 and 4.1+). The rest is the datagram. The frame
// is decoded twice: fresh, and into one FrameOfData reused across inputs as NatNetClient reuses
// its own, so a decode that leaves stale bodies from a longer earlier frame shows up.

#include "mocap/NatNetPacket.h"

#include "FuzzInput.h"

#include <cstdlib>

namespace {

bool sameFrame(const swarm::mocap::natnet::FrameOfData &a, const swarm::mocap::natnet::FrameOfData &b)
{
    if (a.frameNumber != b.frameNumber || a.markerSetCount != b.markerSetCount
        || a.labeledMarkerCount != b.labeledMarkerCount || a.rigidBodies.size() != b.rigidBodies.size())
        return false;
    for (std::size_t i = 0; i < a.rigidBodies.size(); ++i) {
        if (a.rigidBodies[i].id != b.rigidBodies[i].id || a.rigidBodies[i].params != b.rigidBodies[i].params)
            return false;
    }
    return a.timing.timecode == b.timing.timecode && a.timing.transmit == b.timing.transmit;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace swarm::mocap::natnet;
    swarm::fuzz::FuzzInput in(data, size);
    Version version;
    version.parts[0] = in.byte();
    version.parts[1] = in.byte();
    const std::span<const std::uint8_t> datagram = in.rest();
    (void)decodeHeader(datagram);
    (void)decodeServerInfo(datagram);
    const auto fresh = decodeFrameOfData(datagram, version);
    static FrameOfData reused;
    const swarm::Status status = decodeFrameOfData(datagram, version, reused);
    if (bool(fresh) != bool(status) || (fresh && !sameFrame(fresh.value(), reused)))
        std::abort();
    return 0;
}

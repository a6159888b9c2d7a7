// The Crazyradio PA's bulk IN reply (core/radio/CrazyradioProtocol.cpp, parseAckReply): the status
// byte (ack, power detector, retransmissions) and the ack payload behind it, then the payload's CRTP
// decoding as the link does it. A reply that parses is rebuilt with buildAckReply and must parse to
// the same ack: the simulated dongle answers through buildAckReply.

#include "radio/CrazyradioProtocol.h"
#include "radio/CrtpMessages.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace swarm::radio;
    const auto ack = parseAckReply({data, size});
    if (!ack)
        return 0;
    if (ack.value().hasPayload)
        (void)swarm::crtp::decodeDownlink(ack.value().payload);
    const auto again = parseAckReply(buildAckReply(ack.value()).bytes());
    if (!again || !(again.value() == ack.value()))
        std::abort();
    return 0;
}

// CRTP downlink decoding (core/radio/CrtpDownlinkCodec.cpp): whatever a Crazyflie or a broken radio
// sends in an ack payload. The input is the packet's bytes, header first. A message that decodes
// must survive encode and decode unchanged: the codec is shared with the simulated Crazyflie,
// so a field the encoder cannot write back is a bug on one side or the other.

#include "radio/CrtpMessages.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace swarm::crtp;
    const auto packet = Packet::fromBytes({data, size});
    if (!packet)
        return 0;
    const auto message = decodeDownlink(packet.value());
    if (!message)
        return 0;
    const auto again = decodeDownlink(encode(message.value()));
    if (!again || !(again.value() == message.value()))
        std::abort();
    return 0;
}

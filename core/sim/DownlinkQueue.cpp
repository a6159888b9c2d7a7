#include "sim/DownlinkQueue.h"

namespace swarm::sim {

bool DownlinkQueue::push(const crtp::Packet &packet)
{
    if (m_queue.push(packet))
        return true;
    ++m_dropped;
    return false;
}

crtp::Packet DownlinkQueue::popForAck()
{
    if (m_queue.empty()) {
        static constexpr std::uint8_t kEmptyAckByte[] = {0xF3};
        static const crtp::Packet kEmptyAck = crtp::Packet::fromBytes(kEmptyAckByte).value();
        return kEmptyAck;
    }
    return m_queue.pop();
}

} // namespace swarm::sim

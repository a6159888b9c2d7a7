#pragma once

#include "radio/CrtpPacket.h"
#include "util/BoundedQueue.h"

#include <cstdint>

namespace swarm::sim {

/// The Crazyflie's outgoing CRTP queue: what the nRF puts into the next acks. Bounded like the
/// firmware's CRTP TX queue; a full queue drops the newest packet and counts it.
class DownlinkQueue
{
public:
    static constexpr std::size_t kCapacity = 32;

    bool push(const crtp::Packet &packet);
    /// The next ack payload: the oldest queued packet, or the nRF's empty ack 0xF3 (a null-port
    /// header, nrf esb.c) when there is nothing to send.
    crtp::Packet popForAck();

    /// A reset of the chip that holds the queue (nRF reset, STM32 powered off) loses what is queued.
    void clear() { m_queue.clear(); }

    std::size_t size() const { return m_queue.size(); }
    std::uint64_t dropped() const { return m_dropped; }

private:
    BoundedQueue<crtp::Packet> m_queue{kCapacity};
    std::uint64_t m_dropped = 0;
};

} // namespace swarm::sim

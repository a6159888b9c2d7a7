#pragma once

#include "radio/CrtpPacket.h"
#include "radio/LinkStatistics.h"

#include <cstddef>

namespace swarm::radio {

/// The answer to one unicast exchange, as the ground side sees it: whether the Crazyflie acked
/// (after up to ARC retransmissions) and the ack payload it piggy-backed.
struct LinkReply
{
    int drone = -1;         ///< index of the drone in the link's drone list
    double sentAt = 0.0;    ///< s on the run clock, when the packet left the queue
    double receivedAt = 0.0; ///< s, when the ack (or its absence) was known
    bool acked = false;
    int retries = 0;
    bool hasPayload = false;
    crtp::Packet payload;   ///< valid when hasPayload; 0xF3 (null) when the Crazyflie had nothing
};

/// What the engine talks to: one or more Crazyradio dongles with their drones, simulated or real.
/// Non-blocking on both sides: packets go into bounded per-dongle queues and replies come back
/// through poll(); the radio threads (or the simulated radio) do the exchanges.
class RadioLink
{
public:
    virtual ~RadioLink() = default;

    virtual std::size_t droneCount() const = 0;
    /// Queues a unicast packet for a drone. False (and counted) when that dongle's queue is full.
    virtual bool send(int drone, const crtp::Packet &packet) = 0;
    /// Sends a packet without ack to every drone on every dongle (broadcast address).
    virtual bool broadcast(const crtp::Packet &packet) = 0;
    /// Takes the next reply; false when there is none yet.
    virtual bool poll(LinkReply &reply) = 0;
    virtual const LinkStatistics &statistics(int drone) const = 0;
    /// The dongle that serves a drone; drones on one dongle share its exchanges in turn, which is
    /// what the pre-flight's radio budget counts.
    virtual int dongleOf(int drone) const = 0;
    /// Mean time [s] the dongle is busy with one exchange (retransmissions included), as
    /// measured so far; 0 before the first. A dongle does one exchange at a time.
    virtual double exchangeTime(int dongle) const = 0;
};

} // namespace swarm::radio

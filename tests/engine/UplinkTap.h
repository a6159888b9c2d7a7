#pragma once

// The packets the engine hands to its radio, recorded between the engine and the simulated
// radio: what the tests judge as "sent on the wire" does not depend on what the engine reports
// to its observers.

#include "radio/RadioLink.h"
#include "util/Clock.h"

#include <vector>

namespace swarm::testing {

class UplinkTap final : public radio::RadioLink
{
public:
    struct Sent
    {
        double t = 0.0; ///< s on the world's clock
        int drone = -1; ///< -1: broadcast
        crtp::Packet packet;
    };

    UplinkTap(radio::RadioLink &link, const Clock &clock) : m_link(link), m_clock(clock) {}

    std::size_t droneCount() const override { return m_link.droneCount(); }
    bool send(int drone, const crtp::Packet &packet) override
    {
        if (recording)
            sent.push_back({m_clock.now(), drone, packet});
        return m_link.send(drone, packet);
    }
    bool broadcast(const crtp::Packet &packet) override
    {
        if (recording)
            sent.push_back({m_clock.now(), -1, packet});
        return m_link.broadcast(packet);
    }
    bool poll(radio::LinkReply &reply) override { return m_link.poll(reply); }
    const radio::LinkStatistics &statistics(int drone) const override { return m_link.statistics(drone); }
    int dongleOf(int drone) const override { return m_link.dongleOf(drone); }
    double exchangeTime(int dongle) const override { return m_link.exchangeTime(dongle); }

    bool recording = false; ///< off by default: most tests need no record of every packet
    std::vector<Sent> sent;

private:
    radio::RadioLink &m_link;
    const Clock &m_clock;
};

} // namespace swarm::testing

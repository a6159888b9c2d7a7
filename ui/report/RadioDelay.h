#pragma once

#include "log/RunReader.h"

#include <vector>

namespace swarm::report {

/// Radio delay of one drone (thesis §6.3): for every 'up' packet (PC to drone), the time to the
/// next 'down' packet (the ack, drone to PC) of the same drone.
struct DroneRadioDelay
{
    int drone = 0;
    qint64 up = 0, down = 0;
    qint64 unanswered = 0;     ///< up packets with no later down packet
    std::vector<double> delays; ///< s, one per answered up packet
};

/// One entry per drone index that has packets, in index order.
std::vector<DroneRadioDelay> radioDelays(const std::vector<log::StoredPacket> &packets);

} // namespace swarm::report

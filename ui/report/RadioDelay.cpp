#include "report/RadioDelay.h"

#include <algorithm>
#include <map>

namespace swarm::report {

std::vector<DroneRadioDelay> radioDelays(const std::vector<log::StoredPacket> &packets)
{
    struct Times
    {
        std::vector<double> up, down;
    };
    std::map<int, Times> byDrone;
    for (const log::StoredPacket &p : packets) {
        Times &t = byDrone[p.drone];
        (p.direction == log::PacketDirection::Up ? t.up : t.down).push_back(p.t);
    }

    std::vector<DroneRadioDelay> out;
    for (auto &[drone, times] : byDrone) {
        std::sort(times.up.begin(), times.up.end());
        std::sort(times.down.begin(), times.down.end());
        DroneRadioDelay d;
        d.drone = drone;
        d.up = static_cast<qint64>(times.up.size());
        d.down = static_cast<qint64>(times.down.size());
        d.delays.reserve(times.up.size());
        // Both lists are sorted, so the "next down" pointer only moves forward. An ack logged at
        // the same time stamp as its request (a delay below the clock's resolution) counts.
        auto next = times.down.begin();
        for (double up : times.up) {
            next = std::lower_bound(next, times.down.end(), up);
            if (next == times.down.end())
                ++d.unanswered;
            else
                d.delays.push_back(*next - up);
        }
        out.push_back(std::move(d));
    }
    return out;
}

} // namespace swarm::report

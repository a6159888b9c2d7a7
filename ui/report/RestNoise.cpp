#include "report/RestNoise.h"

#include "report/Statistics.h"

namespace swarm::report {

std::vector<DroneRestNoise> restNoise(const RunData &run)
{
    using log::FlightState;
    std::vector<DroneRestNoise> out;
    for (const DroneSeries &d : run.drones) {
        std::array<std::vector<double>, 3> axis;
        double first = 0.0, last = 0.0;
        for (const log::SampleRecord &s : d.samples) {
            if (isAirborne(s.flightState))
                break; // only before the first take-off: after a landing the pad may differ
            if (s.flightState != FlightState::Idle && s.flightState != FlightState::Ready
                && s.flightState != FlightState::Landed)
                continue; // connecting, emergency: the estimate may not be settled
            if (axis[0].empty())
                first = s.t;
            last = s.t;
            for (std::size_t k = 0; k < 3; ++k)
                axis[k].push_back(s.position[k]);
        }
        if (static_cast<qint64>(axis[0].size()) < kMinRestSamples)
            continue;
        DroneRestNoise n;
        n.drone = d.info.index;
        n.name = d.info.name;
        n.samples = static_cast<qint64>(axis[0].size());
        n.duration = last - first;
        for (std::size_t k = 0; k < 3; ++k)
            n.stddev[k] = summarize(axis[k]).stddev;
        out.push_back(n);
    }
    return out;
}

} // namespace swarm::report

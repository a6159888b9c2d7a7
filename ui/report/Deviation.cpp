#include "report/Deviation.h"

#include <cmath>
#include <limits>
#include <map>

namespace swarm::report {

namespace {

double distance(const log::SampleRecord &s)
{
    const double dx = s.position[0] - s.referencePosition[0];
    const double dy = s.position[1] - s.referencePosition[1];
    const double dz = s.position[2] - s.referencePosition[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

} // namespace

Series droneDeviation(const DroneSeries &drone)
{
    Series s;
    s.t.reserve(drone.samples.size());
    s.value.reserve(drone.samples.size());
    for (const log::SampleRecord &r : drone.samples) {
        s.t.push_back(r.t);
        s.value.push_back(isAirborne(r.flightState) ? distance(r) : std::numeric_limits<double>::quiet_NaN());
    }
    return s;
}

Series meanDeviation(const RunData &run)
{
    struct Sum
    {
        double sum = 0.0;
        int n = 0;
    };
    std::map<double, Sum> ticks;
    for (const DroneSeries &d : run.drones) {
        for (const log::SampleRecord &r : d.samples) {
            Sum &tick = ticks[r.t];
            if (isAirborne(r.flightState)) {
                tick.sum += distance(r);
                ++tick.n;
            }
        }
    }
    Series s;
    s.t.reserve(ticks.size());
    s.value.reserve(ticks.size());
    for (const auto &[t, tick] : ticks) {
        s.t.push_back(t);
        s.value.push_back(tick.n > 0 ? tick.sum / tick.n : std::numeric_limits<double>::quiet_NaN());
    }
    return s;
}

} // namespace swarm::report

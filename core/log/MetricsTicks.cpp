#include "log/MetricsTicks.h"

#include <cmath>

namespace swarm::log::metrics {

DroneSlots::DroneSlots(std::vector<DroneInfo> drones) : m_drones(std::move(drones))
{
    for (std::size_t slot = 0; slot < m_drones.size(); ++slot)
        m_slotOfDrone.emplace(m_drones[slot].index, slot);
}

std::size_t DroneSlots::slotOf(int drone)
{
    const auto found = m_slotOfDrone.find(drone);
    if (found != m_slotOfDrone.end())
        return found->second;
    DroneInfo info;
    info.index = drone;
    m_drones.push_back(info);
    m_slotOfDrone.emplace(drone, m_drones.size() - 1);
    return m_drones.size() - 1;
}

bool TickDrone::airborne() const
{
    return present && stateKnown && engine::isAirborne(state);
}

Result<qint64> scanTicks(RunReader &reader, qint64 runId, DroneSlots &droneSlots,
                         const std::function<void(const MetricsTick &)> &onTick)
{
    MetricsTick tick;
    bool open = false;
    qint64 rows = 0;
    const auto emitTick = [&] {
        if (open)
            onTick(tick);
        open = false;
    };

    const Status read = reader.forEachSample(runId, [&](const SampleRecord &s) {
        ++rows;
        if (open && std::abs(s.t - tick.t) > kSameTickTolerance)
            emitTick();
        const std::size_t slot = droneSlots.slotOf(s.drone);
        if (!open) {
            tick.t = s.t;
            tick.drones.assign(droneSlots.size(), TickDrone{});
            open = true;
        } else if (tick.drones.size() < droneSlots.size()) {
            tick.drones.resize(droneSlots.size());
        }

        TickDrone &d = tick.drones[slot];
        d = TickDrone{};
        d.present = true;
        d.stateKnown = s.flightStateKnown;
        d.state = s.flightState;
        double squared = 0.0;
        for (std::size_t k = 0; k < 3; ++k) {
            d.position[k] = s.position[k];
            const double e = s.position[k] - s.referencePosition[k];
            squared += e * e;
        }
        // A NULL cell reads as NaN (RunReader's policy), so one absent coordinate makes it NaN.
        d.deviation = std::sqrt(squared);
        d.hasPosition = std::isfinite(d.deviation);
    });
    if (!read)
        return read.error();
    emitTick();
    return rows;
}

} // namespace swarm::log::metrics

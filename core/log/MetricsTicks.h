#pragma once

// Internal to the formation metrics (docs/metrics.md): the samples table read back as control
// ticks, one entry per drone, in a single ordered pass.

#include "log/RunReader.h"
#include "log/RunRecords.h"
#include "util/Result.h"

#include <array>
#include <functional>
#include <limits>
#include <map>
#include <vector>

namespace swarm::log::metrics {

/// The drones of a run in a fixed order ("slots"): the drones table first, then any drone index
/// that only the samples mention (a store written by hand or by an older engine).
class DroneSlots
{
public:
    explicit DroneSlots(std::vector<DroneInfo> drones);

    /// Slot of a drone index, adding a slot for an index not seen yet.
    std::size_t slotOf(int drone);
    std::size_t size() const { return m_drones.size(); }
    const DroneInfo &drone(std::size_t slot) const { return m_drones[slot]; }
    const std::vector<DroneInfo> &drones() const { return m_drones; }

private:
    std::vector<DroneInfo> m_drones;
    std::map<int, std::size_t> m_slotOfDrone;
};

/// One drone at one tick.
struct TickDrone
{
    bool present = false;      ///< the drone has a sample at this tick
    bool stateKnown = false;   ///< flight_state was not NULL
    FlightState state = FlightState::Idle;
    bool hasPosition = false; ///< x, y, z and ref_x, ref_y, ref_z all non-NULL and finite
    std::array<double, 3> position{};
    double deviation = std::numeric_limits<double>::quiet_NaN(); ///< |p - r| in m when hasPosition

    /// taking_off, hovering, formation or landing (docs/metrics.md, "airborne").
    bool airborne() const;
    bool inFormation() const { return present && stateKnown && state == FlightState::InFormation; }
};

struct MetricsTick
{
    double t = 0.0;                ///< s since run start (of the tick's first sample)
    std::vector<TickDrone> drones; ///< indexed by slot; always droneSlots.size() long
};

/// Samples of different drones belong to the same tick when their t agree within this (s).
constexpr double kSameTickTolerance = 1e-6;

/// Reads the samples of `runId` ordered by t (RunReader::forEachSample) and calls `onTick` once
/// per tick, in order. NULL cells never fail: a NULL (NaN) or infinite position or reference
/// leaves hasPosition false, a NULL state leaves stateKnown false. Returns the number of sample
/// rows read.
Result<qint64> scanTicks(RunReader &reader, qint64 runId, DroneSlots &droneSlots,
                         const std::function<void(const MetricsTick &)> &onTick);

} // namespace swarm::log::metrics

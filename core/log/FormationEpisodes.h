#pragma once

// Internal to the formation metrics: cuts the ticks of a run into formation episodes and computes
// T_f, deviations and time in formation of each (docs/metrics.md, thesis §6.2).

#include "log/FormationMetrics.h"
#include "log/MetricsTicks.h"

#include <vector>

namespace swarm::log::metrics {

/// A change of formation in flight: an episode ends before it and the next starts at it.
bool isEpisodeSplit(const EventRecord &event);

/// The times of the changes of formation among `events` (ordered by t), ascending. One change
/// usually leaves two events a tick apart (the mission's phase event after tick k, the engine's
/// command event at tick k + 1, when it applies the change): split events closer than
/// kSplitCoalescePeriods nominal periods are one change, at the last of them.
std::vector<double> episodeSplitTimes(const std::vector<EventRecord> &events, double nominalPeriod);
constexpr double kSplitCoalescePeriods = 5.0;

/// Every airborne drone is in the formation state and at least one is.
bool isFormationTick(const MetricsTick &tick);

/// Fed every tick in order; keeps only the ticks of the episode in progress.
class EpisodeTracker
{
public:
    /// `splitTimes`: times (s) of the episode-splitting events, ascending.
    EpisodeTracker(const MetricsSettings &settings, std::vector<double> splitTimes);

    void addTick(const MetricsTick &tick, const DroneSlots &droneSlots);
    /// Closes the episode in progress and returns them all, in time order.
    std::vector<FormationEpisode> finish(const DroneSlots &droneSlots);

private:
    void closeEpisode(const DroneSlots &droneSlots);
    FormationEpisode computeEpisode(const DroneSlots &droneSlots) const;
    DroneFormationMetrics computeDrone(std::size_t slot, std::size_t formed, double windowEnd) const;
    bool allWithin(std::size_t tick) const;

    MetricsSettings m_settings;
    std::vector<double> m_splitTimes;
    std::size_t m_nextSplit = 0;

    // The open episode: tick times and, per slot, one cell per tick. A cell is NaN when the drone
    // is not in formation at that tick, +inf when it is but has no position, else its deviation.
    std::vector<double> m_t;
    std::vector<std::vector<double>> m_cells;
    std::vector<FormationEpisode> m_episodes;
};

} // namespace swarm::log::metrics

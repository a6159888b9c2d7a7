#include "log/FormationEpisodes.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace swarm::log::metrics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNoPosition = std::numeric_limits<double>::infinity();
/// Window ends and gaps are compared with this slack (s), far below a control period, so a tick
/// that lands on a boundary up to rounding counts as on it.
constexpr double kTimeSlack = 1e-9;

bool inFormation(double cell) { return !std::isnan(cell); }

/// A stretch without ticks longer than this ends an episode (the recording was interrupted).
/// Shorter ones, a real-time loop that dropped ticks under load or records the store dropped, do
/// not: the formation flew on, and splitting there would restart its time to formation.
constexpr double kEpisodeGap = 1.0; // s

} // namespace

bool isEpisodeSplit(const EventRecord &event)
{
    return event.kind == QLatin1String("command.change_formation") ||
           (event.kind == QLatin1String("mission.phase") &&
            event.message.startsWith(QLatin1String("change_formation")));
}

std::vector<double> episodeSplitTimes(const std::vector<EventRecord> &events, double nominalPeriod)
{
    std::vector<double> times;
    for (const EventRecord &e : events) {
        if (!isEpisodeSplit(e))
            continue;
        if (!times.empty() && e.t - times.back() <= kSplitCoalescePeriods * nominalPeriod + kTimeSlack)
            times.back() = e.t;
        else
            times.push_back(e.t);
    }
    return times;
}

bool isFormationTick(const MetricsTick &tick)
{
    bool any = false;
    for (const TickDrone &d : tick.drones) {
        if (d.inFormation())
            any = true;
        else if (d.airborne())
            return false;
    }
    return any;
}

EpisodeTracker::EpisodeTracker(const MetricsSettings &settings, std::vector<double> splitTimes)
    : m_settings(settings), m_splitTimes(std::move(splitTimes))
{
}

void EpisodeTracker::addTick(const MetricsTick &tick, const DroneSlots &droneSlots)
{
    // A split event at s belongs to the first tick at or after it (within the same-tick tolerance).
    bool split = false;
    while (m_nextSplit < m_splitTimes.size() && m_splitTimes[m_nextSplit] <= tick.t + kSameTickTolerance) {
        split = true;
        ++m_nextSplit;
    }
    if (!isFormationTick(tick)) {
        closeEpisode(droneSlots);
        return;
    }
    if (!m_t.empty() && (split || tick.t - m_t.back() > kEpisodeGap + kTimeSlack))
        closeEpisode(droneSlots);

    const std::size_t n = m_t.size();
    m_t.push_back(tick.t);
    if (m_cells.size() < tick.drones.size())
        m_cells.resize(tick.drones.size(), std::vector<double>(n, kNaN));
    for (std::size_t slot = 0; slot < m_cells.size(); ++slot) {
        double cell = kNaN;
        if (slot < tick.drones.size() && tick.drones[slot].inFormation())
            cell = tick.drones[slot].hasPosition ? tick.drones[slot].deviation : kNoPosition;
        m_cells[slot].push_back(cell);
    }
}

std::vector<FormationEpisode> EpisodeTracker::finish(const DroneSlots &droneSlots)
{
    closeEpisode(droneSlots);
    return std::move(m_episodes);
}

void EpisodeTracker::closeEpisode(const DroneSlots &droneSlots)
{
    if (m_t.empty())
        return;
    m_episodes.push_back(computeEpisode(droneSlots));
    m_t.clear();
    m_cells.clear();
}

bool EpisodeTracker::allWithin(std::size_t tick) const
{
    // A drone without a position cannot be shown to be in formation: +inf fails the test.
    for (const std::vector<double> &column : m_cells) {
        if (inFormation(column[tick]) && !(column[tick] < m_settings.formationThreshold))
            return false;
    }
    return true;
}

FormationEpisode EpisodeTracker::computeEpisode(const DroneSlots &droneSlots) const
{
    const std::size_t n = m_t.size();
    assert(n > 0);
    FormationEpisode episode;
    episode.start = m_t.front();
    episode.end = m_t.back();
    episode.ticks = static_cast<qint64>(n);

    std::size_t formed = 0; // first tick with every drone within the threshold, n if none
    while (formed < n && !allWithin(formed))
        ++formed;
    const bool reached = formed < n;
    const std::size_t from = reached ? formed : 0;
    // Mean: [T_f, min(T_f + window, end)], both ends included; without T_f the whole episode.
    const double windowEnd = reached ? m_t[formed] + m_settings.deviationWindow + kTimeSlack
                                     : std::numeric_limits<double>::infinity();
    if (reached)
        episode.timeToFormation = m_t[formed] - episode.start;

    double sum = 0.0, max = kNaN;
    qint64 count = 0, within = 0;
    for (std::size_t k = from; k < n; ++k) {
        for (const std::vector<double> &column : m_cells) {
            const double v = column[k];
            if (!std::isfinite(v))
                continue;
            if (m_t[k] <= windowEnd) {
                sum += v;
                ++count;
            }
            if (!(v <= max))
                max = v;
        }
        if (reached && allWithin(k))
            ++within;
    }
    episode.meanDeviation = count > 0 ? sum / static_cast<double>(count) : kNaN;
    episode.maxDeviation = max;
    episode.timeInFormationPercent = reached ? 100.0 * static_cast<double>(within) / static_cast<double>(n - formed) : 0.0;

    for (std::size_t slot = 0; slot < m_cells.size(); ++slot) {
        bool flew = false;
        for (double v : m_cells[slot])
            flew = flew || inFormation(v);
        if (!flew)
            continue;
        DroneFormationMetrics drone = computeDrone(slot, formed, windowEnd);
        drone.drone = droneSlots.drone(slot).index;
        drone.name = droneSlots.drone(slot).name;
        episode.drones.push_back(std::move(drone));
    }
    return episode;
}

DroneFormationMetrics EpisodeTracker::computeDrone(std::size_t slot, std::size_t formed, double windowEnd) const
{
    const std::vector<double> &column = m_cells[slot];
    const std::size_t n = m_t.size();
    const double threshold = m_settings.formationThreshold;
    DroneFormationMetrics drone;

    // Its own T_f: the first tick this drone is within the threshold.
    for (std::size_t k = 0; k < n; ++k) {
        if (column[k] < threshold) {
            drone.timeToFormation = m_t[k] - m_t.front();
            break;
        }
    }

    // Mean, max and time in formation over the episode's windows, as for the episode.
    const bool reached = formed < n;
    double sum = 0.0, max = kNaN;
    qint64 count = 0, flying = 0, within = 0;
    for (std::size_t k = reached ? formed : 0; k < n; ++k) {
        const double v = column[k];
        if (!inFormation(v))
            continue;
        ++flying;
        if (v < threshold)
            ++within;
        if (!std::isfinite(v))
            continue;
        if (m_t[k] <= windowEnd) {
            sum += v;
            ++count;
        }
        if (!(v <= max))
            max = v;
    }
    drone.meanDeviation = count > 0 ? sum / static_cast<double>(count) : kNaN;
    drone.maxDeviation = max;
    drone.timeInFormationPercent = reached && flying > 0 ? 100.0 * static_cast<double>(within) / static_cast<double>(flying) : 0.0;
    return drone;
}

} // namespace swarm::log::metrics

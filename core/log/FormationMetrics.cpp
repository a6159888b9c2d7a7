#include "log/FormationMetrics.h"

#include "log/FormationEpisodes.h"
#include "log/MetricsTicks.h"
#include "log/TimingSummary.h"

#include <algorithm>
#include <cmath>

namespace swarm::log {

namespace {

using metrics::DroneSlots;
using metrics::MetricsTick;
using metrics::TickDrone;

std::optional<Error> checkSettings(const MetricsSettings &s)
{
    const auto bad = [](const char *field, const char *expected, double value) {
        return makeError(QStringLiteral("metrics settings"), QStringLiteral("%1: expected %2, got %3")
                                                                 .arg(QLatin1String(field), QLatin1String(expected))
                                                                 .arg(value));
    };
    if (!(s.formationThreshold > 0.0) || !std::isfinite(s.formationThreshold))
        return bad("formation threshold", "a positive distance in m", s.formationThreshold);
    if (!(s.deviationWindow >= 0.0) || !std::isfinite(s.deviationWindow))
        return bad("deviation window", "a duration >= 0 s", s.deviationWindow);
    if (!(s.nominalPeriod > 0.0) || !std::isfinite(s.nominalPeriod))
        return bad("nominal period", "a positive duration in s", s.nominalPeriod);
    return std::nullopt;
}

/// Closest approach of two airborne drones with known positions, over every tick.
void updateClosestApproach(const MetricsTick &tick, const DroneSlots &droneSlots, RunMetrics &m)
{
    for (std::size_t a = 0; a < tick.drones.size(); ++a) {
        const TickDrone &da = tick.drones[a];
        if (!da.airborne() || !da.hasPosition)
            continue;
        for (std::size_t b = a + 1; b < tick.drones.size(); ++b) {
            const TickDrone &db = tick.drones[b];
            if (!db.airborne() || !db.hasPosition)
                continue;
            const double distance = std::hypot(da.position[0] - db.position[0], da.position[1] - db.position[1],
                                               da.position[2] - db.position[2]);
            if (!m.minInterDroneDistance || distance < *m.minInterDroneDistance) {
                m.minInterDroneDistance = distance;
                const int ia = droneSlots.drone(a).index, ib = droneSlots.drone(b).index;
                m.closestPairA = std::min(ia, ib);
                m.closestPairB = std::max(ia, ib);
                m.closestPairTime = tick.t;
            }
        }
    }
}

/// The flight state of a drone's last sample.
struct LastSample
{
    bool seen = false;
    bool stateKnown = false;
    FlightState state = FlightState::Idle;

    bool onTheGround() const
    {
        // A drone with no sample never flew; one whose last state is NULL cannot be shown to be down.
        if (!seen)
            return true;
        return stateKnown && (state == FlightState::Landed || state == FlightState::Idle || state == FlightState::Ready);
    }
};

} // namespace

Result<RunMetrics> computeRunMetrics(RunReader &reader, qint64 runId, const MetricsSettings &settings)
{
    if (auto error = checkSettings(settings))
        return *error;

    // Look the run up in the list, so "no such run" is not confused with a read error.
    auto runs = reader.listRuns();
    if (!runs)
        return runs.error();
    const RunSummary *run = nullptr;
    for (const RunSummary &r : runs.value()) {
        if (r.id == runId)
            run = &r;
    }
    if (!run)
        return makeError(reader.path(), QStringLiteral("no run %1 in this store").arg(runId));

    auto drones = reader.drones(runId);
    if (!drones)
        return drones.error();
    auto events = reader.events(runId);
    if (!events)
        return events.error();

    RunMetrics m;
    m.runId = runId;
    m.missionName = run->info.missionName;
    m.status = run->status;
    m.settings = settings;

    for (const EventRecord &e : events.value()) {
        if (e.isSafety())
            ++m.safetyEvents;
    }

    DroneSlots droneSlots(std::move(drones).value());
    metrics::EpisodeTracker episodes(settings, metrics::episodeSplitTimes(events.value(), settings.nominalPeriod));
    std::vector<LastSample> lastSample;
    auto rows = metrics::scanTicks(reader, runId, droneSlots, [&](const MetricsTick &tick) {
        episodes.addTick(tick, droneSlots);
        updateClosestApproach(tick, droneSlots, m);
        lastSample.resize(tick.drones.size());
        for (std::size_t slot = 0; slot < tick.drones.size(); ++slot) {
            const TickDrone &d = tick.drones[slot];
            if (d.present)
                lastSample[slot] = LastSample{true, d.stateKnown, d.state};
        }
        m.duration = tick.t;
    });
    if (!rows)
        return rows.error();
    if (rows.value() == 0)
        return makeError(reader.path(), QStringLiteral("run %1 has no samples: nothing to compute metrics from").arg(runId));

    m.episodes = episodes.finish(droneSlots);
    m.drones = droneSlots.drones();
    m.droneCount = static_cast<int>(droneSlots.size());
    m.allLanded = true;
    for (const LastSample &last : lastSample)
        m.allLanded = m.allLanded && last.onTheGround();

    auto timing = metrics::readControlTiming(reader, runId, settings.nominalPeriod);
    if (!timing)
        return timing.error();
    m.timing = timing.value();
    return m;
}

} // namespace swarm::log

// RunMetrics::toJson(): the machine-readable form of docs/metrics.md. Keys are snake_case with the
// unit in the name and stay stable (reports, the CLI's --json and scripts read them); a value
// that does not exist (no T_f, no airborne pair, no timing rows) is null, never 0.

#include "log/FormationMetrics.h"

#include <QJsonArray>

#include <cmath>

namespace swarm::log {

namespace {

/// Version of the key set below; bump when a key changes meaning or goes away.
constexpr int kMetricsJsonVersion = 1;

QJsonValue number(double value)
{
    return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null);
}

QJsonValue number(const std::optional<double> &value)
{
    return value ? number(*value) : QJsonValue(QJsonValue::Null);
}

QJsonObject statistics(const TimingStatistics &s)
{
    const bool any = s.count > 0;
    return QJsonObject{
        {QStringLiteral("count"), s.count},
        {QStringLiteral("mean_s"), any ? number(s.mean) : QJsonValue()},
        {QStringLiteral("median_s"), any ? number(s.median) : QJsonValue()},
        {QStringLiteral("p99_s"), any ? number(s.p99) : QJsonValue()},
        {QStringLiteral("max_s"), any ? number(s.max) : QJsonValue()},
    };
}

QJsonObject drone(const DroneFormationMetrics &d)
{
    return QJsonObject{
        {QStringLiteral("drone"), d.drone},
        {QStringLiteral("name"), d.name},
        {QStringLiteral("time_to_formation_s"), number(d.timeToFormation)},
        {QStringLiteral("mean_deviation_m"), number(d.meanDeviation)},
        {QStringLiteral("max_deviation_m"), number(d.maxDeviation)},
        {QStringLiteral("time_in_formation_pct"), number(d.timeInFormationPercent)},
    };
}

QJsonObject episode(const FormationEpisode &e, qsizetype index)
{
    QJsonArray drones;
    for (const DroneFormationMetrics &d : e.drones)
        drones.append(drone(d));
    return QJsonObject{
        {QStringLiteral("index"), index},
        {QStringLiteral("start_s"), number(e.start)},
        {QStringLiteral("end_s"), number(e.end)},
        {QStringLiteral("duration_s"), number(e.end - e.start)},
        {QStringLiteral("ticks"), e.ticks},
        {QStringLiteral("time_to_formation_s"), number(e.timeToFormation)},
        {QStringLiteral("mean_deviation_m"), number(e.meanDeviation)},
        {QStringLiteral("max_deviation_m"), number(e.maxDeviation)},
        {QStringLiteral("time_in_formation_pct"), number(e.timeInFormationPercent)},
        {QStringLiteral("drones"), drones},
    };
}

} // namespace

QJsonObject RunMetrics::toJson() const
{
    QJsonArray episodeArray;
    for (std::size_t i = 0; i < episodes.size(); ++i)
        episodeArray.append(episode(episodes[i], static_cast<qsizetype>(i)));
    QJsonArray droneArray;
    for (const DroneInfo &d : drones)
        droneArray.append(QJsonObject{{QStringLiteral("drone"), d.index}, {QStringLiteral("name"), d.name}});

    QJsonValue closest;
    if (minInterDroneDistance) {
        closest = QJsonObject{{QStringLiteral("drone_a"), closestPairA},
                              {QStringLiteral("drone_b"), closestPairB},
                              {QStringLiteral("t_s"), number(closestPairTime)}};
    }

    return QJsonObject{
        {QStringLiteral("metrics_version"), kMetricsJsonVersion},
        {QStringLiteral("run_id"), runId},
        {QStringLiteral("mission_name"), missionName},
        {QStringLiteral("status"), QLatin1String(runStatusName(status))},
        {QStringLiteral("duration_s"), number(duration)},
        {QStringLiteral("drone_count"), droneCount},
        {QStringLiteral("drones"), droneArray},
        {QStringLiteral("settings"),
         QJsonObject{{QStringLiteral("formation_threshold_m"), number(settings.formationThreshold)},
                     {QStringLiteral("deviation_window_s"), number(settings.deviationWindow)},
                     {QStringLiteral("nominal_period_s"), number(settings.nominalPeriod)}}},
        {QStringLiteral("episodes"), episodeArray},
        {QStringLiteral("min_inter_drone_distance_m"), number(minInterDroneDistance)},
        {QStringLiteral("closest_pair"), closest},
        {QStringLiteral("timing"),
         QJsonObject{{QStringLiteral("ticks"), timing.ticks},
                     {QStringLiteral("solver_not_ok"), timing.solverNotOk},
                     {QStringLiteral("controller"), statistics(timing.controller)},
                     {QStringLiteral("loop_period"), statistics(timing.loopPeriod)},
                     {QStringLiteral("jitter"), statistics(timing.jitter)},
                     {QStringLiteral("latency"), statistics(timing.latency)}}},
        {QStringLiteral("safety_events"), safetyEvents},
        {QStringLiteral("all_landed"), allLanded},
    };
}

} // namespace swarm::log

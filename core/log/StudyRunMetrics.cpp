#include "log/StudyRunMetrics.h"

#include "control/FormationProblemSettings.h"
#include "engine/FlightState.h"
#include "log/MetricsTicks.h"
#include "log/TimingSummary.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <utility>

namespace swarm::log {

namespace {

/// Full scale of the CRTP commander's 16-bit thrust (docs/run-store.md, samples.cmd_thrust).
constexpr double thrustFullScale = 65535.0;
constexpr double degToRad = std::numbers::pi / 180.0;
/// Samples of different drones belong to one tick as the formation metrics group them.
constexpr double sameTick = metrics::kSameTickTolerance;

/// R_r of the mission the run flew: controller.problem.collisionRadius of its mission_json, the
/// mission format's default when the key is absent (docs/missions.md).
Result<double> collisionRadiusOf(const QString &path, const RunSummary &run)
{
    const QString where = QStringLiteral("run %1: mission_json").arg(run.id);
    QJsonParseError parseError{};
    const QJsonDocument document = QJsonDocument::fromJson(run.info.missionJson.toUtf8(), &parseError);
    if (!document.isObject())
        return makeError(path, where + QStringLiteral(": expected the mission as a JSON object (%1)")
                                           .arg(run.info.missionJson.isNull() ? QStringLiteral("none stored")
                                                                              : parseError.errorString()));
    const QJsonValue radius =
        document.object().value(QStringLiteral("controller")).toObject().value(QStringLiteral("problem")).toObject().value(
            QStringLiteral("collisionRadius"));
    if (radius.isUndefined())
        return control::FormationProblemSettings{}.collisionRadius;
    if (!radius.isDouble() || !(radius.toDouble() > 0.0))
        return makeError(path, where + QStringLiteral(": controller.problem.collisionRadius: expected a distance > 0 m"));
    return radius.toDouble();
}

struct AirborneDrone
{
    int drone;
    std::array<double, 3> position;
};

/// One pass over the samples: effort, closeness and the formation's size per tick.
class SamplePass
{
public:
    SamplePass(StudyRunMetrics &m, bool keepSeries) : m_m(m), m_keepSeries(keepSeries) {}

    void add(const SampleRecord &s)
    {
        if (m_open && std::abs(s.t - m_t) > sameTick)
            closeTick();
        if (!m_open) {
            m_t = s.t;
            m_open = true;
        }
        const bool airborne = s.flightStateKnown && engine::isAirborne(s.flightState);
        const bool known = std::isfinite(s.position[0]) && std::isfinite(s.position[1]) && std::isfinite(s.position[2]);
        if (airborne && known)
            m_airborne.push_back({s.drone, s.position});
        const bool inFormation = s.flightStateKnown && s.flightState == engine::FlightState::InFormation;
        auto previous = m_lastThrust.find(s.drone);
        if (!inFormation) {
            if (previous != m_lastThrust.end())
                m_lastThrust.erase(previous);
            return;
        }
        ++m_formationCount;
        const double roll = s.rollDeg * degToRad, pitch = s.pitchDeg * degToRad;
        double effort = roll * roll + pitch * pitch;
        if (previous != m_lastThrust.end()) {
            const double change = (static_cast<double>(s.thrust) - previous->second) / thrustFullScale;
            effort += change * change;
            previous->second = s.thrust;
        } else {
            m_lastThrust.emplace(s.drone, static_cast<double>(s.thrust));
        }
        if (std::isfinite(effort)) {
            m_m.controlEffort += effort;
            ++m_m.formationDroneTicks;
        }
        double squared = 0.0;
        for (std::size_t k = 0; k < 3; ++k) {
            const double e = s.position[k] - s.referencePosition[k];
            squared += e * e;
        }
        if (std::isfinite(squared)) {
            m_deviationSum += std::sqrt(squared);
            ++m_deviationTerms;
        }
    }

    void finish()
    {
        if (m_open)
            closeTick();
    }

    /// Ticks (t) and the drones in formation at each, in time order.
    const std::vector<std::pair<double, int>> &formationCounts() const { return m_formationCounts; }

private:
    void closeTick()
    {
        m_formationCounts.emplace_back(m_t, m_formationCount);
        if (m_keepSeries && m_deviationTerms > 0) {
            m_m.seriesT.push_back(m_t);
            m_m.seriesDeviation.push_back(m_deviationSum / m_deviationTerms);
        }
        const double contact = StudyRunMetrics::collisionShare * m_m.collisionRadius;
        std::set<std::pair<int, int>> close;
        double smallest = std::numeric_limits<double>::infinity();
        for (std::size_t a = 0; a < m_airborne.size(); ++a) {
            for (std::size_t b = a + 1; b < m_airborne.size(); ++b) {
                const auto &pa = m_airborne[a].position, &pb = m_airborne[b].position;
                const double distance = std::hypot(pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]);
                smallest = std::min(smallest, distance);
                if (distance < contact)
                    close.emplace(std::minmax(m_airborne[a].drone, m_airborne[b].drone));
            }
        }
        for (const auto &pair : close) {
            if (m_close.count(pair) == 0)
                ++m_m.collisions;
        }
        m_close = std::move(close);
        if (m_keepSeries && std::isfinite(smallest))
            m_m.tickMinDistance.push_back(smallest);
        m_airborne.clear();
        m_formationCount = 0;
        m_deviationSum = 0.0;
        m_deviationTerms = 0;
        m_open = false;
    }

    StudyRunMetrics &m_m;
    const bool m_keepSeries;
    bool m_open = false;
    double m_t = 0.0;
    std::vector<AirborneDrone> m_airborne;
    int m_formationCount = 0;
    double m_deviationSum = 0.0;
    int m_deviationTerms = 0;
    std::map<int, double> m_lastThrust;     ///< drone -> commanded thrust at its previous formation tick
    std::set<std::pair<int, int>> m_close;  ///< pairs closer than the contact distance at the last tick
    std::vector<std::pair<double, int>> m_formationCounts;
};

/// The episodes of docs/metrics.md folded into one figure per run.
void foldEpisodes(const RunMetrics &formation, StudyRunMetrics &m)
{
    m.episodes = static_cast<int>(formation.episodes.size());
    if (formation.episodes.empty())
        return;
    m.timeToFormation = formation.episodes.front().timeToFormation;
    double deviation = 0.0, inFormation = 0.0, maxDeviation = -1.0;
    qint64 deviationTicks = 0, ticks = 0;
    for (const FormationEpisode &e : formation.episodes) {
        if (std::isfinite(e.meanDeviation)) {
            deviation += e.meanDeviation * static_cast<double>(e.ticks);
            deviationTicks += e.ticks;
        }
        if (std::isfinite(e.maxDeviation))
            maxDeviation = std::max(maxDeviation, e.maxDeviation);
        inFormation += e.timeInFormationPercent * static_cast<double>(e.ticks);
        ticks += e.ticks;
    }
    if (deviationTicks > 0)
        m.meanDeviation = deviation / static_cast<double>(deviationTicks);
    if (maxDeviation >= 0.0)
        m.maxDeviation = maxDeviation;
    if (ticks > 0)
        m.timeInFormationPercent = inFormation / static_cast<double>(ticks);
}

} // namespace

double StudyRunMetrics::shareLossPercent() const
{
    return shareMessages > 0 ? 100.0 * static_cast<double>(sharesLost) / static_cast<double>(shareMessages) : nan;
}

Result<StudyRunMetrics> computeStudyRunMetrics(RunReader &reader, const StudyRun &run, const StudyMetricsOptions &options)
{
    auto formation = computeRunMetrics(reader, run.runId, options.formation);
    if (!formation)
        return formation.error();
    auto summary = reader.run(run.runId);
    if (!summary)
        return summary.error();
    auto radius = collisionRadiusOf(reader.path(), summary.value());
    if (!radius)
        return radius.error();

    StudyRunMetrics m;
    m.runId = run.runId;
    m.cell = run.cell;
    m.status = summary.value().status;
    m.collisionRadius = radius.value();
    foldEpisodes(formation.value(), m);
    m.minInterDroneDistance = formation.value().minInterDroneDistance;
    m.computePerTick = formation.value().timing.controller;

    SamplePass samples(m, options.keepSeries);
    if (Status read = reader.forEachSample(run.runId, [&samples](const SampleRecord &s) { samples.add(s); }); !read)
        return read.error();
    samples.finish();

    // The timing row of a tick and its samples carry the same t (session::RunRecorder).
    const std::vector<std::pair<double, int>> &counts = samples.formationCounts();
    std::size_t next = 0;
    std::vector<double> perDrone;
    qint64 sharedTicks = 0;
    const Status timing = reader.forEachTiming(run.runId, [&](const TimingRecord &r) {
        if (r.status == QLatin1String(metrics::kStatusIdle))
            return;
        if (r.shareMessages >= 0) {
            ++sharedTicks;
            m.shareMessages += r.shareMessages;
            m.sharesLost += std::max(r.sharesLost, 0);
        }
        while (next < counts.size() && counts[next].first < r.t - sameTick)
            ++next;
        if (next < counts.size() && std::abs(counts[next].first - r.t) <= sameTick && counts[next].second > 0 &&
            std::isfinite(r.controllerS))
            perDrone.push_back(r.controllerS / counts[next].second);
    });
    if (!timing)
        return timing.error();
    m.computePerDrone = metrics::summarize(perDrone);
    if (sharedTicks > 0)
        m.shareMessagesPerTick = static_cast<double>(m.shareMessages) / static_cast<double>(sharedTicks);
    return m;
}

} // namespace swarm::log

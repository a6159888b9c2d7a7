#include "runs/RunMetricsSummary.h"

#include <algorithm>
#include <cmath>

namespace swarm::ui {

RunMetricsSummary RunMetricsSummary::of(const log::RunMetrics &metrics)
{
    RunMetricsSummary s;
    s.episodes = static_cast<int>(metrics.episodes.size());
    s.minDistance = metrics.minInterDroneDistance;
    for (const log::FormationEpisode &e : metrics.episodes) {
        if (!e.timeToFormation)
            s.neverFormed = true;
        else
            s.timeToFormation = std::max(s.timeToFormation.value_or(0.0), *e.timeToFormation);
        if (std::isfinite(e.meanDeviation))
            s.meanDeviation = std::max(s.meanDeviation.value_or(0.0), e.meanDeviation);
        if (std::isfinite(e.maxDeviation))
            s.maxDeviation = std::max(s.maxDeviation.value_or(0.0), e.maxDeviation);
        s.timeInFormation = std::min(s.timeInFormation.value_or(100.0), e.timeInFormationPercent);
    }
    if (s.neverFormed)
        s.timeToFormation.reset();
    return s;
}

namespace runtext {

QString number(std::optional<double> value, int decimals)
{
    if (!value || !std::isfinite(*value))
        return QStringLiteral("–");
    return QString::number(*value, 'f', decimals);
}

QString duration(double seconds)
{
    const int whole = static_cast<int>(std::lround(seconds));
    return QStringLiteral("%1 min %2 s").arg(whole / 60).arg(whole % 60, 2, 10, QLatin1Char('0'));
}

} // namespace runtext

} // namespace swarm::ui

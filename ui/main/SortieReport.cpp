#include "main/SortieReport.h"

#include "log/RunReader.h"
#include "runs/RunMetricsSummary.h"

namespace swarm::ui::sortieReport {

Result<log::RunMetrics> compute(const QString &databasePath, qint64 runId)
{
    Result<log::RunReader> reader = log::RunReader::open(databasePath);
    if (!reader)
        return reader.error();
    return log::computeRunMetrics(reader.value(), runId);
}

QString text(const log::RunMetrics &metrics, const QStringList &flown)
{
    // The same numbers, and the same worst-episode rule, as the runs table (RunMetricsSummary).
    const RunMetricsSummary s = RunMetricsSummary::of(metrics);
    QString formation;
    if (s.episodes == 0)
        formation = QStringLiteral("no formation flown");
    else
        formation = QStringLiteral("T_f %1, mean deviation %2 cm, max %3 cm, in formation %4 %")
                        .arg(s.neverFormed ? QStringLiteral("never reached") : runtext::number(s.timeToFormation, 1) + QStringLiteral(" s"),
                            runtext::number(s.meanDeviation ? std::optional<double>(*s.meanDeviation * 100.0) : std::nullopt, 1),
                            runtext::number(s.maxDeviation ? std::optional<double>(*s.maxDeviation * 100.0) : std::nullopt, 1),
                            runtext::number(s.timeInFormation, 0));
    return QStringLiteral("Sortie over (%1 down), run %2: %3; closest drones %4 m; safety events %5; all landed: %6.")
        .arg(flown.join(QStringLiteral(", ")))
        .arg(metrics.runId)
        .arg(formation, runtext::number(s.minDistance, 2))
        .arg(metrics.safetyEvents)
        .arg(metrics.allLanded ? QStringLiteral("yes") : QStringLiteral("no"));
}

} // namespace swarm::ui::sortieReport

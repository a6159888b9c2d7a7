#include "runs/RunComparison.h"

#include "runs/RunMetricsSummary.h"

#include <QHeaderView>
#include <QTableWidget>

#include <functional>

namespace swarm::ui {

namespace {

enum class Better { None, Lower, Higher };

} // namespace

void showComparison(QTableWidget &table, const std::vector<ComparedRun> &runs)
{
    table.clear();
    table.setColumnCount(static_cast<int>(runs.size()));
    QStringList headers;
    for (const ComparedRun &run : runs)
        headers << QObject::tr("Run %1").arg(run.summary.id);
    table.setHorizontalHeaderLabels(headers);
    table.setRowCount(0);
    QStringList rowNames;

    auto addText = [&](const QString &name, const std::function<QString(const ComparedRun &)> &text) {
        const int row = table.rowCount();
        table.insertRow(row);
        rowNames << name;
        for (std::size_t c = 0; c < runs.size(); ++c)
            table.setItem(row, static_cast<int>(c), new QTableWidgetItem(text(runs[c])));
    };
    // A metric row: the value per run (none while computing or when absent), best one bold.
    auto addMetric = [&](const QString &name, int decimals, Better better,
                         const std::function<std::optional<double>(const log::RunMetrics &)> &value) {
        const int row = table.rowCount();
        table.insertRow(row);
        rowNames << name;
        std::vector<std::optional<double>> values;
        for (const ComparedRun &run : runs)
            values.push_back(run.metrics ? value(*run.metrics) : std::nullopt);
        std::optional<double> best;
        for (const auto &v : values) {
            if (v && (!best || (better == Better::Lower ? *v < *best : *v > *best)))
                best = v;
        }
        for (std::size_t c = 0; c < runs.size(); ++c) {
            const QString text = runs[c].metrics ? runtext::number(values[c], decimals)
                                                 : (runs[c].metricsError.isEmpty() ? QObject::tr("computing…") : QObject::tr("no metrics"));
            auto *item = new QTableWidgetItem(text);
            if (!runs[c].metricsError.isEmpty())
                item->setToolTip(runs[c].metricsError);
            if (better != Better::None && runs.size() > 1 && values[c] && best && *values[c] == *best) {
                QFont bold = item->font();
                bold.setBold(true);
                item->setFont(bold);
            }
            table.setItem(row, static_cast<int>(c), item);
        }
    };
    auto summary = [](const log::RunMetrics &m) { return RunMetricsSummary::of(m); };

    addText(QObject::tr("Mission"), [](const ComparedRun &r) { return r.summary.info.missionName; });
    // Status and start time are in the runs table beside the pane (RunsBrowser), not repeated.
    addText(QObject::tr("Controller"), [](const ComparedRun &r) { return r.summary.info.controller; });
    const int durationRow = table.rowCount();
    addMetric(QObject::tr("Duration [s]"), 1, Better::None, [](const log::RunMetrics &m) { return m.duration; });
    for (std::size_t c = 0; c < runs.size(); ++c) {
        if (runs[c].summary.status == log::RunStatus::Running && runs[c].metrics)
            table.item(durationRow, static_cast<int>(c))
                ->setToolTip(QObject::tr("The last sample when the metrics were computed, at the end of the last "
                                         "sortie; the runs table counts the time since the run started."));
    }
    addMetric(QObject::tr("Drones"), 0, Better::None, [](const log::RunMetrics &m) { return static_cast<double>(m.droneCount); });
    addMetric(QObject::tr("Formation episodes"), 0, Better::None,
              [&](const log::RunMetrics &m) { return static_cast<double>(summary(m).episodes); });
    addMetric(QObject::tr("T_f, worst [s]"), 2, Better::Lower,
              [&](const log::RunMetrics &m) { return summary(m).timeToFormation; });
    addMetric(QObject::tr("Mean deviation, worst [cm]"), 2, Better::Lower, [&](const log::RunMetrics &m) {
        const auto d = summary(m).meanDeviation;
        return d ? std::optional<double>(*d * 100.0) : std::nullopt;
    });
    addMetric(QObject::tr("Max deviation, worst [cm]"), 2, Better::Lower, [&](const log::RunMetrics &m) {
        const auto d = summary(m).maxDeviation;
        return d ? std::optional<double>(*d * 100.0) : std::nullopt;
    });
    addMetric(QObject::tr("Time in formation, worst [%]"), 1, Better::Higher,
              [&](const log::RunMetrics &m) { return summary(m).timeInFormation; });
    addMetric(QObject::tr("Closest approach [m]"), 3, Better::Higher,
              [](const log::RunMetrics &m) { return m.minInterDroneDistance; });
    addMetric(QObject::tr("Controller time, mean [ms]"), 2, Better::Lower, [](const log::RunMetrics &m) {
        return m.timing.controller.count > 0 ? std::optional<double>(m.timing.controller.mean * 1e3) : std::nullopt;
    });
    addMetric(QObject::tr("Controller time, p99 [ms]"), 2, Better::Lower, [](const log::RunMetrics &m) {
        return m.timing.controller.count > 0 ? std::optional<double>(m.timing.controller.p99 * 1e3) : std::nullopt;
    });
    addMetric(QObject::tr("Loop jitter, p99 [ms]"), 2, Better::Lower, [](const log::RunMetrics &m) {
        return m.timing.jitter.count > 0 ? std::optional<double>(m.timing.jitter.p99 * 1e3) : std::nullopt;
    });
    addMetric(QObject::tr("Solver failures [ticks]"), 0, Better::Lower,
              [](const log::RunMetrics &m) { return static_cast<double>(m.timing.solverNotOk); });
    addMetric(QObject::tr("Safety events"), 0, Better::Lower, [](const log::RunMetrics &m) { return static_cast<double>(m.safetyEvents); });
    addText(QObject::tr("All landed"), [](const ComparedRun &r) {
        return r.metrics ? (r.metrics->allLanded ? QObject::tr("yes") : QObject::tr("no")) : QStringLiteral("–");
    });
    table.setVerticalHeaderLabels(rowNames);
    table.resizeColumnsToContents();
}

} // namespace swarm::ui

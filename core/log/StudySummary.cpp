#include "log/StudySummary.h"

#include <cmath>
#include <functional>

namespace swarm::log {

namespace {

using Field = std::function<double(const StudyRunMetrics &)>;

MeanStd over(const std::vector<const StudyRunMetrics *> &runs, const Field &field)
{
    std::vector<double> values;
    for (const StudyRunMetrics *run : runs) {
        const double v = field(*run);
        if (std::isfinite(v))
            values.push_back(v);
    }
    return MeanStd::of(values);
}

double orNan(const std::optional<double> &value) { return value.value_or(StudyRunMetrics::nan); }

/// A timing statistic over no values is not a zero time.
double statistic(const TimingStatistics &s, double TimingStatistics::*which)
{
    return s.count > 0 ? s.*which : StudyRunMetrics::nan;
}

} // namespace

MeanStd MeanStd::of(const std::vector<double> &values)
{
    MeanStd out;
    out.count = static_cast<int>(values.size());
    if (values.empty())
        return out;
    double sum = 0.0;
    for (double v : values)
        sum += v;
    out.mean = sum / static_cast<double>(values.size());
    double squares = 0.0;
    for (double v : values)
        squares += (v - out.mean) * (v - out.mean);
    out.std = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
    return out;
}

std::vector<StudyCellSummary> summarizeCells(const std::vector<StudyRunMetrics> &runs)
{
    std::vector<StudyCellSummary> cells;
    std::vector<std::vector<const StudyRunMetrics *>> members;
    for (const StudyRunMetrics &run : runs) {
        std::size_t i = 0;
        for (; i < cells.size(); ++i) {
            const StudyCellSummary &c = cells[i];
            if (c.mission == run.cell.mission && c.controller == run.cell.controller && c.drones == run.cell.drones &&
                c.faults == run.cell.faults)
                break;
        }
        if (i == cells.size()) {
            StudyCellSummary cell;
            cell.mission = run.cell.mission;
            cell.controller = run.cell.controller;
            cell.drones = run.cell.drones;
            cell.faults = run.cell.faults;
            cells.push_back(cell);
            members.emplace_back();
        }
        cells[i].runIds.push_back(run.runId);
        members[i].push_back(&run);
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
        StudyCellSummary &c = cells[i];
        const auto &m = members[i];
        for (const StudyRunMetrics *run : m)
            c.formed += run->timeToFormation ? 1 : 0;
        c.timeToFormation = over(m, [](const StudyRunMetrics &r) { return orNan(r.timeToFormation); });
        c.meanDeviation = over(m, [](const StudyRunMetrics &r) { return r.meanDeviation; });
        c.maxDeviation = over(m, [](const StudyRunMetrics &r) { return r.maxDeviation; });
        c.timeInFormationPercent = over(m, [](const StudyRunMetrics &r) { return r.timeInFormationPercent; });
        c.minInterDroneDistance = over(m, [](const StudyRunMetrics &r) { return orNan(r.minInterDroneDistance); });
        c.collisions = over(m, [](const StudyRunMetrics &r) { return static_cast<double>(r.collisions); });
        c.controlEffort = over(m, [](const StudyRunMetrics &r) { return r.controlEffort; });
        c.computePerDroneMedian = over(m, [](const StudyRunMetrics &r) { return statistic(r.computePerDrone, &TimingStatistics::median); });
        c.computePerDroneP99 = over(m, [](const StudyRunMetrics &r) { return statistic(r.computePerDrone, &TimingStatistics::p99); });
        c.computePerTickMedian = over(m, [](const StudyRunMetrics &r) { return statistic(r.computePerTick, &TimingStatistics::median); });
        c.computePerTickP99 = over(m, [](const StudyRunMetrics &r) { return statistic(r.computePerTick, &TimingStatistics::p99); });
        c.shareMessagesPerTick = over(m, [](const StudyRunMetrics &r) { return r.shareMessagesPerTick; });
        c.shareLossPercent = over(m, [](const StudyRunMetrics &r) { return r.shareLossPercent(); });
    }
    return cells;
}

Result<StudyMetrics> computeStudyMetrics(const QString &dbPath, qint64 studyId, const StudyMetricsOptions &options)
{
    auto store = StudyStore::openReadOnly(dbPath);
    if (!store)
        return store.error();
    auto study = store.value().study(studyId);
    if (!study)
        return study.error();
    auto members = store.value().runs(studyId);
    if (!members)
        return members.error();
    auto reader = RunReader::open(dbPath);
    if (!reader)
        return reader.error();

    StudyMetrics out;
    out.study = study.value();
    for (const StudyRun &run : members.value()) {
        auto metrics = computeStudyRunMetrics(reader.value(), run, options);
        if (metrics)
            out.runs.push_back(std::move(metrics).value());
        else
            out.skipped.push_back(metrics.error());
    }
    out.cells = summarizeCells(out.runs);
    return out;
}

} // namespace swarm::log

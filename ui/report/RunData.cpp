#include "report/RunData.h"

#include "report/ReportLogging.h"

#include <algorithm>
#include <map>

namespace swarm::report {

qint64 RunData::sampleCount() const
{
    qint64 n = 0;
    for (const DroneSeries &d : drones)
        n += static_cast<qint64>(d.samples.size());
    return n;
}

QString RunData::label() const
{
    const QString mission = run.info.missionName.isEmpty() ? QStringLiteral("no mission name") : run.info.missionName;
    return QStringLiteral("run %1 (%2)").arg(run.id).arg(mission);
}

namespace {

template <typename T>
Status take(Result<T> result, T &into)
{
    if (!result)
        return result.error();
    into = std::move(result).value();
    return Done{};
}

} // namespace

Result<RunData> loadRunData(log::RunReader &reader, qint64 runId)
{
    RunData data;
    if (auto run = reader.run(runId); run)
        data.run = run.value();
    else
        return run.error();

    std::vector<log::DroneInfo> droneInfos;
    std::vector<log::SampleRecord> samples;
    for (Status s : {take(reader.drones(runId), droneInfos), take(reader.samples(runId), samples),
                     take(reader.timing(runId), data.timing), take(reader.events(runId), data.events),
                     take(reader.radioPackets(runId), data.radioPackets),
                     take(reader.telemetry(runId), data.telemetry)}) {
        if (!s)
            return s.error();
    }

    // Drones listed in the drones table first, then any index only the samples mention.
    std::map<int, std::size_t> slot;
    for (const log::DroneInfo &info : droneInfos) {
        slot.emplace(info.index, data.drones.size());
        data.drones.push_back(DroneSeries{info, {}});
    }
    for (const log::SampleRecord &s : samples) {
        auto it = slot.find(s.drone);
        if (it == slot.end()) {
            it = slot.emplace(s.drone, data.drones.size()).first;
            data.drones.push_back(DroneSeries{log::DroneInfo{s.drone, QStringLiteral("drone %1").arg(s.drone), {}, -1}, {}});
        }
        data.drones[it->second].samples.push_back(s);
    }
    std::sort(data.drones.begin(), data.drones.end(),
              [](const DroneSeries &a, const DroneSeries &b) { return a.info.index < b.info.index; });

    for (const DroneSeries &d : data.drones) {
        if (!d.samples.empty())
            data.duration = std::max(data.duration, d.samples.back().t);
    }
    if (!data.timing.empty())
        data.duration = std::max(data.duration, data.timing.back().t);
    for (const log::TelemetryRecord &t : data.telemetry)
        data.duration = std::max(data.duration, t.t);

    data.parameters = RunParameters::parse(data.run.info.parametersJson);
    if (data.parameters.nominalPeriod)
        data.settings.nominalPeriod = data.parameters.nominalPeriod->value;

    auto metrics = log::computeRunMetrics(reader, runId, data.settings);
    if (metrics) {
        data.metrics = std::move(metrics).value();
    } else {
        data.metricsError = metrics.error().toString();
        qCInfo(lcReport) << "run" << runId << "has no metrics:" << data.metricsError;
    }
    return data;
}

} // namespace swarm::report

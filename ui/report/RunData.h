#pragma once

#include "log/FormationMetrics.h"
#include "log/RunReader.h"
#include "log/RunRecords.h"
#include "report/RunParameters.h"
#include "util/Result.h"

#include <optional>
#include <vector>

namespace swarm::report {

/// One drone's samples in time order, split out of the samples table.
struct DroneSeries
{
    log::DroneInfo info;
    std::vector<log::SampleRecord> samples;
};

/// Everything a report needs of one run, read once through RunReader, so the sections only
/// compute and draw. A partial run (aborted, no timing, no telemetry) loads with empty tables.
struct RunData
{
    log::RunSummary run;
    std::vector<DroneSeries> drones; ///< by drone index; drones of the drones table first
    std::vector<log::TimingRecord> timing;
    std::vector<log::EventRecord> events;
    std::vector<log::StoredPacket> radioPackets;
    std::vector<log::TelemetryRecord> telemetry;
    RunParameters parameters;
    log::MetricsSettings settings;
    std::optional<log::RunMetrics> metrics;
    QString metricsError; ///< why `metrics` is empty
    double duration = 0.0; ///< s, the latest time stamp in any table

    qint64 sampleCount() const;
    /// "run 3 (square-4)".
    QString label() const;
    /// Nominal control period: the run's parameters, else the metrics default.
    double nominalPeriod() const { return settings.nominalPeriod; }
};

/// Reads run `runId`. Fails only when the run does not exist or a table cannot be read (the
/// Error names the file and what failed); metrics that cannot be computed are noted instead.
Result<RunData> loadRunData(log::RunReader &reader, qint64 runId);

} // namespace swarm::report

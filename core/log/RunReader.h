#pragma once

#include "log/RunRecords.h"
#include "log/SqliteConnection.h"
#include "util/Result.h"

#include <functional>
#include <optional>
#include <vector>

namespace swarm::log {

/// A radio packet as read back (variable length).
struct StoredPacket
{
    double t = 0.0;
    int drone = 0;
    PacketDirection direction = PacketDirection::Up;
    QByteArray bytes;
};

/// Read-only access to a run store for metrics, reports and the run browser.
///
/// NULL is read as absent, never as 0: a NULL REAL reads as NaN (SQLite stores a NaN as NULL, so
/// what the engine wrote as NaN reads back as NaN), a NULL or unknown flight_state as
/// SampleRecord::flightStateKnown false, a NULL text as a null QString; the other integer columns
/// say what their NULL reads as below (RunRecords.h). Callers test with std::isnan. Safe while a
/// RunStore writes the same file (WAL readers do not block the writer). Never writes or migrates
/// the file, and leaves no -wal/-shm behind (SqliteConnection::Mode::ReadOnly); a file of an
/// older schema version is read as it is. Errors name the file and what failed.
class RunReader
{
public:
    static Result<RunReader> open(const QString &path);

    const QString &path() const { return m_db.path(); }

    Result<int> schemaVersion();
    /// "ok" when PRAGMA integrity_check finds nothing, else its first message.
    Result<QString> integrityCheck();

    Result<std::vector<RunSummary>> listRuns();
    Result<RunSummary> run(qint64 runId);
    Result<std::vector<DroneInfo>> drones(qint64 runId);
    /// Ordered by t, then drone; all drones unless `drone` is given.
    Result<std::vector<SampleRecord>> samples(qint64 runId, std::optional<int> drone = std::nullopt);
    /// The same rows one at a time, none kept (the metrics read a whole day this way).
    Status forEachSample(qint64 runId, const std::function<void(const SampleRecord &)> &visit,
                         std::optional<int> drone = std::nullopt);
    /// t of the run's last sample (s since run start: virtual time in simulation); none without
    /// samples. One lookup in the (run_id, t) index.
    Result<std::optional<double>> lastSampleTime(qint64 runId);
    Result<qint64> sampleCount(qint64 runId);
    Result<std::vector<TimingRecord>> timing(qint64 runId);
    /// The same rows one at a time, none kept: a day at 100 Hz is 8.6 million of them.
    Status forEachTiming(qint64 runId, const std::function<void(const TimingRecord &)> &visit);
    Result<std::vector<EventRecord>> events(qint64 runId);
    Result<std::vector<StoredPacket>> radioPackets(qint64 runId);
    /// Ordered by t, then drone; a NULL supervisor state reads as -1.
    /// Empty for a file older than schema version 2 (no telemetry table).
    Result<std::vector<TelemetryRecord>> telemetry(qint64 runId);

private:
    explicit RunReader(SqliteConnection db) : m_db(std::move(db)) {}
    Result<std::vector<RunSummary>> queryRuns(const char *sql, qint64 runId, const QString &what);

    SqliteConnection m_db;
    int m_version = 0; ///< the file's schema version, read at open
};

} // namespace swarm::log

#pragma once

#include "log/RunRecords.h"
#include "log/SqliteConnection.h"
#include "util/Result.h"

#include <chrono>
#include <memory>
#include <variant>
#include <vector>

namespace swarm::log {

/// A record as it travels through the queue: stamped with its run by the producer.
struct QueuedRecord
{
    qint64 runId = 0;
    std::variant<SampleRecord, TimingRecord, EventRecord, RadioPacketRecord, TelemetryRecord> payload;
};

/// The SQL side of RunStore, used only on the logger thread: the connection, its pragmas, the
/// prepared statements (reused for every row) and the transaction of the current batch.
class RunStoreWriter
{
public:
    /// Opens or creates the file in WAL mode, migrates it and marks runs a previous process left
    /// 'running' as 'aborted'.
    static Result<std::unique_ptr<RunStoreWriter>> open(const QString &path, std::chrono::milliseconds busyTimeout);

    const QString &path() const { return m_db.path(); }
    int abortedOnOpen() const { return m_abortedOnOpen; }

    Status begin();
    Status commit();
    void rollback();

    /// Inside a transaction opened by begin().
    Status insert(const QueuedRecord &record);
    Status insertEvent(qint64 runId, const EventRecord &event);

    /// Each in its own transaction.
    Result<qint64> insertRun(const RunInfo &info, const std::vector<DroneInfo> &drones);
    Status endRun(qint64 runId, RunStatus status);

private:
    explicit RunStoreWriter(SqliteConnection db) : m_db(std::move(db)) {}
    Status configure(std::chrono::milliseconds busyTimeout);
    Status prepareStatements();
    Status markStaleRunsAborted();
    Status stepDone(SqliteStatement &statement, const QString &what);

    SqliteConnection m_db;
    SqliteStatement m_begin, m_commit, m_rollback;
    SqliteStatement m_sample, m_timing, m_event, m_packet, m_telemetry, m_run, m_drone, m_endRun;
    int m_abortedOnOpen = 0;
};

} // namespace swarm::log

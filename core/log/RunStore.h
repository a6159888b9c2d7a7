#pragma once

#include "log/RecordQueue.h"
#include "log/RunRecords.h"
#include "log/RunStoreWriter.h"
#include "util/Result.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace swarm::log {

struct RunStoreOptions
{
    std::size_t queueCapacity = std::size_t{1} << 16;   ///< records; power of two
    std::size_t maxBatchRows = 20000;                   ///< rows per transaction at most
    std::chrono::milliseconds maxBatchLatency{250};     ///< a row waits at most this long for its commit
    std::chrono::milliseconds busyTimeout{100};         ///< sqlite busy wait on the logger thread
    std::chrono::milliseconds shutdownTimeout{2000};    ///< close() gives up writing after this
    std::chrono::milliseconds retryDelay{50};           ///< after a failed BEGIN (locked database)
};

struct RunStoreStats
{
    quint64 accepted = 0;    ///< records taken into the queue
    quint64 written = 0;     ///< records committed to the file
    quint64 dropped = 0;     ///< records refused: queue full or no run started
    quint64 lost = 0;        ///< accepted records whose batch failed to commit
    quint64 writeErrors = 0; ///< failed sqlite operations on the logger thread
    quint64 batches = 0;     ///< committed transactions
};

/// The run store writer (docs/run-store.md). One SQLite file in WAL mode, owned by a logger
/// thread (docs/architecture.md, Threads). record() never blocks: it pushes into a bounded lock-free queue
/// and a full queue drops and counts. The thread commits batches at most maxBatchLatency apart,
/// so a crash loses at most ~maxBatchLatency of data. Failures (full disk, locked or read-only
/// file) are counted, kept in lastError() and written as 'log.*' events when the file recovers.
class RunStore
{
public:
    explicit RunStore(RunStoreOptions options = {});
    ~RunStore();
    RunStore(const RunStore &) = delete;
    RunStore &operator=(const RunStore &) = delete;

    /// Opens or creates the file and starts the logger thread. Runs a previous process left
    /// 'running' are marked 'aborted'. On failure the store stays usable: record() drops.
    Status open(const QString &path);
    /// Bounded: writes what it can within shutdownTimeout, then joins the thread.
    void close();
    bool isOpen() const { return m_thread.joinable(); }
    QString path() const { return m_path; }
    int abortedOnOpen() const { return m_abortedOnOpen; }

    /// Inserts the run and its drones; records go to this run until finishRun().
    Result<qint64> startRun(const RunInfo &info, const std::vector<DroneInfo> &drones);
    /// Writes what was recorded, then sets the run's status and ended_at.
    Status finishRun(RunStatus status = RunStatus::Finished);
    qint64 currentRunId() const { return m_currentRun.load(std::memory_order_acquire); }

    /// Non-blocking; false when the record was dropped (queue full, no run, store not open).
    bool record(const SampleRecord &sample);
    bool record(const TimingRecord &timing);
    bool record(const EventRecord &event);
    bool record(const RadioPacketRecord &packet);
    bool record(const TelemetryRecord &telemetry);

    /// Waits until everything accepted before the call is committed (or lost), at most timeout.
    Status flush(std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));

    RunStoreStats stats() const;
    std::optional<Error> lastError() const;
    std::size_t queueDepth() const { return m_queue.size(); }
    std::size_t queueCapacity() const { return m_queue.capacity(); }

private:
    using Command = std::function<void(RunStoreWriter &)>;

    bool push(QueuedRecord &&record);
    void threadMain(QString path, std::function<void(Status)> reportOpen);
    void runCommands(RunStoreWriter &writer);
    void commitBatch(RunStoreWriter &writer);
    void failBatch(const Error &error);
    void noteError(const Error &error);
    void waitForWork(std::chrono::milliseconds timeout);
    void markHandled(quint64 count);
    /// Runs `command` on the logger thread and waits for it (startRun, finishRun).
    template <typename T>
    Result<T> call(std::function<Result<T>(RunStoreWriter &)> command, std::chrono::milliseconds timeout);

    const RunStoreOptions m_options;
    RecordQueue<QueuedRecord> m_queue;
    QString m_path;
    std::thread m_thread;
    int m_abortedOnOpen = 0;

    std::atomic<bool> m_stop{false};
    std::atomic<qint64> m_currentRun{0};
    std::atomic<quint64> m_accepted{0}, m_written{0}, m_dropped{0}, m_lost{0}, m_writeErrors{0}, m_batches{0};
    std::atomic<quint64> m_handled{0};
    std::atomic<int> m_flushWaiters{0};

    mutable std::mutex m_errorMutex;
    std::optional<Error> m_lastError;
    std::optional<Error> m_unloggedError; ///< written as a 'log.write_error' event when possible

    std::mutex m_wakeMutex; ///< guards m_commands; m_wake wakes the logger thread
    std::condition_variable m_wake;
    std::deque<Command> m_commands;
    std::mutex m_handledMutex;
    std::condition_variable m_handledChanged;

    // Logger-thread state.
    std::size_t m_batchRows = 0;
    bool m_inBatch = false;
    /// When the oldest record not yet in a batch was first seen queued; none while the queue is empty.
    std::optional<std::chrono::steady_clock::time_point> m_pendingSince;
    quint64 m_droppedLogged = 0;
    double m_lastT = 0.0;
};

} // namespace swarm::log

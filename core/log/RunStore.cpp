#include "log/RunStore.h"

#include <QLoggingCategory>

#include <future>
#include <memory>

namespace swarm::log {

namespace {
Q_LOGGING_CATEGORY(lcLog, "swarm.log")

// Records popped per pass before the thread checks commands and batch deadlines again.
constexpr std::size_t popChunk = 512;
} // namespace

RunStore::RunStore(RunStoreOptions options) : m_options(options), m_queue(options.queueCapacity) {}

RunStore::~RunStore() { close(); }

Status RunStore::open(const QString &path)
{
    if (isOpen())
        return makeError(path, QStringLiteral("the run store is already open on ") + m_path);
    m_path = path;
    m_stop.store(false);
    auto opened = std::make_shared<std::promise<Status>>();
    std::future<Status> result = opened->get_future();
    m_thread = std::thread([this, path, opened] { threadMain(path, [opened](Status s) { opened->set_value(std::move(s)); }); });
    Status status = result.get();
    if (!status) {
        m_thread.join();
        noteError(status.error());
    }
    return status;
}

void RunStore::close()
{
    if (!m_thread.joinable())
        return;
    m_stop.store(true, std::memory_order_release);
    m_wake.notify_all();
    m_thread.join();
    m_currentRun.store(0);
}

void RunStore::threadMain(QString path, std::function<void(Status)> reportOpen)
{
    auto opened = RunStoreWriter::open(path, m_options.busyTimeout);
    if (!opened) {
        reportOpen(opened.error());
        return;
    }
    std::unique_ptr<RunStoreWriter> writer = std::move(opened).value();
    m_abortedOnOpen = writer->abortedOnOpen();
    reportOpen(Done{});

    std::optional<std::chrono::steady_clock::time_point> stopDeadline;
    for (;;) {
        runCommands(*writer);
        const auto now = std::chrono::steady_clock::now();
        if (m_stop.load(std::memory_order_acquire) && !stopDeadline)
            stopDeadline = now + m_options.shutdownTimeout;
        const bool stopping = stopDeadline.has_value();
        if (stopping && (m_queue.size() == 0 || now >= *stopDeadline))
            break;

        if (!m_inBatch) {
            const std::size_t queued = m_queue.size();
            if (queued == 0 && m_dropped.load() == m_droppedLogged) {
                m_pendingSince.reset();
                waitForWork(std::chrono::milliseconds(5));
                continue;
            }
            if (!m_pendingSince)
                m_pendingSince = now;
            // The write lock is taken only once the batch is due and held only while it is
            // written: several stores writing one file (a study's parallel cells, docs/study.md)
            // would otherwise wait on each other's idle open transactions.
            const bool due = queued >= m_options.maxBatchRows || now - *m_pendingSince >= m_options.maxBatchLatency
                || m_flushWaiters.load() > 0 || stopping;
            if (!due) {
                waitForWork(std::chrono::milliseconds(2));
                continue;
            }
            if (Status begun = writer->begin(); !begun) {
                // Locked or unwritable: leave the records queued (the queue bounds the memory and
                // drops the excess), retry later.
                noteError(begun.error());
                waitForWork(m_options.retryDelay);
                continue;
            }
            m_inBatch = true;
            m_batchRows = 0;
        }

        std::size_t popped = 0;
        while (popped < popChunk && m_batchRows < m_options.maxBatchRows) {
            std::optional<QueuedRecord> item = m_queue.tryPop();
            if (!item)
                break;
            ++popped;
            ++m_batchRows;
            Status written = writer->insert(*item);
            if (!written) {
                writer->rollback();
                failBatch(written.error());
                break;
            }
            std::visit([this](const auto &r) { m_lastT = r.t; }, item->payload);
        }
        if (!m_inBatch)
            continue;
        // Commit as soon as the queue is drained or the batch is full: no transaction stays open
        // waiting for records.
        if (m_batchRows >= m_options.maxBatchRows || popped < popChunk) {
            commitBatch(*writer);
            if (!m_inBatch)
                m_pendingSince.reset();
        }
    }
    if (m_inBatch)
        commitBatch(*writer);
    // Whatever is still queued after the shutdown deadline is lost, and counted.
    quint64 abandoned = 0;
    while (m_queue.tryPop())
        ++abandoned;
    if (abandoned > 0) {
        m_lost.fetch_add(abandoned);
        markHandled(abandoned);
        noteError(makeError(path, QStringLiteral("%1 records not written before the shutdown deadline").arg(abandoned)));
    }
}

void RunStore::commitBatch(RunStoreWriter &writer)
{
    const qint64 run = m_currentRun.load(std::memory_order_acquire);
    // The store reports on itself in the same file: drops and write errors become events.
    const quint64 dropped = m_dropped.load();
    Status status = Done{};
    if (dropped != m_droppedLogged) {
        EventRecord event{m_lastT, std::nullopt, QStringLiteral("log.dropped"),
                          QStringLiteral("%1 records dropped (log queue full or no run), %2 in total")
                              .arg(dropped - m_droppedLogged)
                              .arg(dropped)};
        status = writer.insertEvent(run, event);
    }
    std::optional<Error> unlogged;
    {
        std::lock_guard lock(m_errorMutex);
        unlogged = std::exchange(m_unloggedError, std::nullopt);
    }
    if (status && unlogged) {
        EventRecord event{m_lastT, std::nullopt, QStringLiteral("log.write_error"),
                          unlogged->toString() + QStringLiteral(" (%1 write errors, %2 records lost so far)")
                                                     .arg(m_writeErrors.load())
                                                     .arg(m_lost.load())};
        status = writer.insertEvent(run, event);
    }
    if (status)
        status = writer.commit();
    if (!status) {
        writer.rollback();
        failBatch(status.error());
        std::lock_guard lock(m_errorMutex);
        if (!m_unloggedError)
            m_unloggedError = unlogged;
        return;
    }
    m_droppedLogged = dropped;
    m_written.fetch_add(m_batchRows);
    m_batches.fetch_add(1);
    markHandled(m_batchRows);
    m_inBatch = false;
    m_batchRows = 0;
}

void RunStore::failBatch(const Error &error)
{
    noteError(error);
    m_lost.fetch_add(m_batchRows);
    markHandled(m_batchRows);
    m_inBatch = false;
    m_batchRows = 0;
}

void RunStore::noteError(const Error &error)
{
    m_writeErrors.fetch_add(1);
    std::lock_guard lock(m_errorMutex);
    // Log the first of a series only: a locked file fails every retry.
    if (!m_lastError || m_lastError->what != error.what)
        qCWarning(lcLog).noquote() << error.toString();
    m_lastError = error;
    m_unloggedError = error;
}

void RunStore::markHandled(quint64 count)
{
    if (count == 0)
        return;
    {
        std::lock_guard lock(m_handledMutex);
        m_handled.fetch_add(count);
    }
    m_handledChanged.notify_all();
}

void RunStore::waitForWork(std::chrono::milliseconds timeout)
{
    std::unique_lock lock(m_wakeMutex);
    m_wake.wait_for(lock, timeout, [this] { return m_stop.load() || !m_commands.empty(); });
}

void RunStore::runCommands(RunStoreWriter &writer)
{
    for (;;) {
        Command command;
        {
            std::lock_guard lock(m_wakeMutex);
            if (m_commands.empty())
                return;
            command = std::move(m_commands.front());
            m_commands.pop_front();
        }
        if (m_inBatch)
            commitBatch(writer);
        command(writer);
    }
}

template <typename T>
Result<T> RunStore::call(std::function<Result<T>(RunStoreWriter &)> command, std::chrono::milliseconds timeout)
{
    if (!isOpen())
        return makeError(m_path, QStringLiteral("the run store is not open"));
    auto promise = std::make_shared<std::promise<Result<T>>>();
    std::future<Result<T>> future = promise->get_future();
    {
        std::lock_guard lock(m_wakeMutex);
        m_commands.push_back([promise, command = std::move(command)](RunStoreWriter &writer) {
            promise->set_value(command(writer));
        });
    }
    m_wake.notify_all();
    if (future.wait_for(timeout) != std::future_status::ready)
        return makeError(m_path, QStringLiteral("the logger thread did not answer within %1 ms").arg(timeout.count()));
    return future.get();
}

Result<qint64> RunStore::startRun(const RunInfo &info, const std::vector<DroneInfo> &drones)
{
    if (currentRunId() > 0)
        return makeError(m_path, QStringLiteral("run %1 is still open; finish it first").arg(currentRunId()));
    auto id = call<qint64>(
        [info, drones](RunStoreWriter &writer) { return writer.insertRun(info, drones); },
        m_options.busyTimeout * 4 + std::chrono::milliseconds(1000));
    if (id)
        m_currentRun.store(id.value(), std::memory_order_release);
    else if (isOpen())
        noteError(id.error());
    return id;
}

Status RunStore::finishRun(RunStatus status)
{
    const qint64 run = currentRunId();
    if (run <= 0)
        return makeError(m_path, QStringLiteral("no run is open"));
    Status flushed = flush();
    m_currentRun.store(0, std::memory_order_release);
    Status ended = call<Done>([run, status](RunStoreWriter &writer) { return writer.endRun(run, status); },
                              m_options.busyTimeout * 4 + std::chrono::milliseconds(1000));
    if (!ended) {
        noteError(ended.error());
        return ended;
    }
    return flushed;
}

bool RunStore::push(QueuedRecord &&record)
{
    record.runId = m_currentRun.load(std::memory_order_acquire);
    if (record.runId <= 0 || !m_thread.joinable() || !m_queue.tryPush(std::move(record))) {
        m_dropped.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    m_accepted.fetch_add(1, std::memory_order_release);
    return true;
}

bool RunStore::record(const SampleRecord &sample) { return push(QueuedRecord{0, sample}); }
bool RunStore::record(const TimingRecord &timing) { return push(QueuedRecord{0, timing}); }
bool RunStore::record(const EventRecord &event) { return push(QueuedRecord{0, event}); }
bool RunStore::record(const RadioPacketRecord &packet) { return push(QueuedRecord{0, packet}); }
bool RunStore::record(const TelemetryRecord &telemetry) { return push(QueuedRecord{0, telemetry}); }

Status RunStore::flush(std::chrono::milliseconds timeout)
{
    if (!isOpen())
        return makeError(m_path, QStringLiteral("the run store is not open"));
    const quint64 target = m_accepted.load(std::memory_order_acquire);
    m_flushWaiters.fetch_add(1);
    m_wake.notify_all();
    bool reached = false;
    {
        std::unique_lock lock(m_handledMutex);
        reached = m_handledChanged.wait_for(lock, timeout, [&] { return m_handled.load() >= target; });
    }
    m_flushWaiters.fetch_sub(1);
    if (!reached) {
        return makeError(m_path, QStringLiteral("flush timed out after %1 ms with %2 records pending")
                                     .arg(timeout.count())
                                     .arg(target - m_handled.load()));
    }
    return Done{};
}

RunStoreStats RunStore::stats() const
{
    RunStoreStats s;
    s.accepted = m_accepted.load();
    s.written = m_written.load();
    s.dropped = m_dropped.load();
    s.lost = m_lost.load();
    s.writeErrors = m_writeErrors.load();
    s.batches = m_batches.load();
    return s;
}

std::optional<Error> RunStore::lastError() const
{
    std::lock_guard lock(m_errorMutex);
    return m_lastError;
}

} // namespace swarm::log

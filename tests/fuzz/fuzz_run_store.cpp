// The run store opened from a damaged file (core/log/RunReader.cpp, RunStore, Schema,
// SqliteConnection): a disk error, a copy cut short, a file of another program. The input is the
// file; the reader opens it and reads every table of the runs it lists, as the report and the run
// browser do; then the writer opens it as a new session would (migration, aborting stale runs).
// SQLite itself is not instrumented: coverage is this code's handling of what SQLite returns.

#include "log/RunReader.h"
#include "log/RunStore.h"

#include <QFile>
#include <QTemporaryDir>

#include <cstdlib>

namespace {

using namespace swarm::log;

void readEverything(const QString &path)
{
    auto reader = RunReader::open(path);
    if (!reader)
        return;
    (void)reader.value().schemaVersion();
    (void)reader.value().integrityCheck();
    const auto runs = reader.value().listRuns();
    if (!runs)
        return;
    std::size_t read = 0;
    for (const RunSummary &run : runs.value()) {
        if (++read > 4) // a damaged file may list thousands; four show every table's decoding
            break;
        (void)reader.value().run(run.id);
        (void)reader.value().drones(run.id);
        (void)reader.value().samples(run.id);
        (void)reader.value().sampleCount(run.id);
        (void)reader.value().timing(run.id);
        (void)reader.value().events(run.id);
        (void)reader.value().radioPackets(run.id);
        (void)reader.value().telemetry(run.id);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const QTemporaryDir folder;
    const QString path = folder.filePath(QStringLiteral("damaged.sqlite"));
    for (const QString &leftover : {path + QStringLiteral("-wal"), path + QStringLiteral("-shm")})
        QFile::remove(leftover);
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate)
        || out.write(reinterpret_cast<const char *>(data), static_cast<qint64>(size)) != static_cast<qint64>(size))
        std::abort();
    out.close();
    readEverything(path);
    // A small queue and short waits: the defaults (a 65536-record queue, 250 ms batches) made an
    // input take a quarter of a second, and what is fuzzed here is the open, not the writing.
    RunStoreOptions options;
    options.queueCapacity = 16;
    options.maxBatchLatency = std::chrono::milliseconds(1);
    options.busyTimeout = std::chrono::milliseconds(1);
    options.retryDelay = std::chrono::milliseconds(1);
    RunStore store(options);
    if (store.open(path))
        store.close();
    return 0;
}

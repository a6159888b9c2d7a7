#pragma once

#include <atomic>
#include <barrier>
#include <thread>
#include <vector>

namespace swarm::control {

/// A job of WorkerPool: run(i) for every i in [0, count), each index once, on any thread.
class PoolJob
{
public:
    virtual void run(int index) = 0;

protected:
    ~PoolJob() = default;
};

/**
 * A fixed set of threads that run one job's indices in parallel and return when all are done
 * (the decentralized MPC's per-drone solves, docs/controller.md). The calling thread works too,
 * so a pool of size 1 has no thread of its own and runs everything inline. Indices are handed
 * out by an atomic counter: which thread runs which index varies, so a job must make each index's
 * result depend on that index's inputs alone. run() allocates nothing; not reentrant (one caller).
 */
class WorkerPool
{
public:
    /// size threads in all (the caller included); 0: std::thread::hardware_concurrency().
    explicit WorkerPool(int size);
    ~WorkerPool();
    WorkerPool(const WorkerPool &) = delete;
    WorkerPool &operator=(const WorkerPool &) = delete;

    int size() const { return static_cast<int>(m_threads.size()) + 1; }

    void run(PoolJob &job, int count);

private:
    void work();
    void drain();

    std::barrier<> m_start;
    std::barrier<> m_done;
    std::atomic<int> m_next{0};
    PoolJob *m_job = nullptr;
    int m_count = 0;
    bool m_stop = false;
    std::vector<std::thread> m_threads;
};

} // namespace swarm::control

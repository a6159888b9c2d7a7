#include "control/WorkerPool.h"

#include <algorithm>

namespace swarm::control {

namespace {

int poolSize(int requested)
{
    if (requested > 0)
        return requested;
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

} // namespace

WorkerPool::WorkerPool(int size) : m_start(poolSize(size)), m_done(poolSize(size))
{
    const int helpers = poolSize(size) - 1;
    m_threads.reserve(static_cast<std::size_t>(helpers));
    for (int i = 0; i < helpers; ++i)
        m_threads.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool()
{
    if (m_threads.empty())
        return;
    m_stop = true; // published to the workers by the barrier
    m_start.arrive_and_wait();
    for (std::thread &t : m_threads)
        t.join();
}

void WorkerPool::drain()
{
    for (int i = m_next.fetch_add(1, std::memory_order_relaxed); i < m_count;
         i = m_next.fetch_add(1, std::memory_order_relaxed))
        m_job->run(i);
}

void WorkerPool::work()
{
    for (;;) {
        m_start.arrive_and_wait(); // the barrier orders m_job, m_count, m_stop before the reads
        if (m_stop)
            return;
        drain();
        m_done.arrive_and_wait();
    }
}

void WorkerPool::run(PoolJob &job, int count)
{
    m_job = &job;
    m_count = count;
    m_next.store(0, std::memory_order_relaxed);
    if (m_threads.empty()) {
        drain();
        return;
    }
    m_start.arrive_and_wait();
    drain();
    m_done.arrive_and_wait(); // every index done and its writes visible to the caller
}

} // namespace swarm::control

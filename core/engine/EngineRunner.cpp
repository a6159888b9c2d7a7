#include "engine/EngineRunner.h"

#include <QLoggingCategory>

namespace swarm::engine {

Q_DECLARE_LOGGING_CATEGORY(lcEngine)

EngineRunner::EngineRunner(SwarmEngine &engine, CatchUp catchUp) : m_engine(engine), m_catchUp(std::move(catchUp)) {}

EngineRunner::~EngineRunner()
{
    stop();
}

void EngineRunner::runVirtual(double until, const AfterTick &afterTick)
{
    const double period = m_engine.settings().controlPeriod;
    for (;;) {
        // Tick times from the tick count, not by summing periods: no drift over long runs.
        const double t = static_cast<double>(m_ticks) * period;
        if (t > until + 1e-9 || step(t, afterTick))
            break;
    }
}

bool EngineRunner::step(double t, const AfterTick &afterTick)
{
    if (m_catchUp)
        m_catchUp(t);
    m_engine.tick(t);
    ++m_ticks;
    m_time.store(t, std::memory_order_release);
    return afterTick && afterTick(t);
}

void EngineRunner::startRealTime(AfterTick afterTick)
{
    Q_ASSERT(!m_thread.joinable());
    m_stop.store(false);
    m_running.store(true, std::memory_order_release);
    m_thread = std::thread([this, afterTick = std::move(afterTick)] { realTimeLoop(afterTick); });
}

void EngineRunner::realTimeLoop(AfterTick afterTick)
{
    using Clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(m_engine.settings().controlPeriod));
    const double offset = static_cast<double>(m_ticks) * m_engine.settings().controlPeriod; // resume after a virtual part
    const Clock::time_point start = Clock::now();
    for (std::int64_t k = 0; !m_stop.load(std::memory_order_acquire); ++k) {
        const Clock::time_point due = start + k * period;
        std::this_thread::sleep_until(due);
        const Clock::time_point now = Clock::now();
        if (now - due > period) {
            // Late by more than a period (descheduled): count it and drop the missed ticks
            // instead of firing them back to back; the next tick is due on the grid again.
            m_overruns.fetch_add(1, std::memory_order_relaxed);
            k = (now - start) / period;
        }
        // The run clock is the steady clock since the start: the tick carries when it really ran.
        if (step(offset + std::chrono::duration<double>(now - start).count(), afterTick))
            break;
    }
    {
        const std::lock_guard lock(m_finishedMutex);
        m_running.store(false, std::memory_order_release);
    }
    m_finished.notify_all();
}

bool EngineRunner::waitFinished(std::chrono::milliseconds timeout)
{
    std::unique_lock lock(m_finishedMutex);
    return m_finished.wait_for(lock, timeout, [this] { return !m_running.load(std::memory_order_acquire); });
}

bool EngineRunner::stop(std::chrono::milliseconds timeout)
{
    if (!m_thread.joinable())
        return true;
    m_stop.store(true, std::memory_order_release);
    if (!waitFinished(timeout)) {
        qCWarning(lcEngine) << "engine thread did not stop within" << timeout.count() << "ms; detaching it";
        m_thread.detach();
        return false;
    }
    m_thread.join();
    return true;
}

} // namespace swarm::engine

#include "engine/EngineRunner.h"

#include <QLoggingCategory>

#include <pthread.h>
#include <sched.h>
#include <sys/prctl.h>

#include <cstring>

namespace swarm::engine {

Q_DECLARE_LOGGING_CATEGORY(lcEngine)

namespace {

/// The last stretch before a tick is waited out by spinning: a sleeping thread wakes up late by
/// the scheduler's latency (tens to hundreds of microseconds), a spinning one does not.
constexpr auto kSpin = std::chrono::microseconds(300);

/// Asks for what a 100 Hz loop needs from Linux: 1 ns timer slack (the default 50 us delays
/// every wake-up) and, where the user may (CAP_SYS_NICE or an rtprio limit), SCHED_FIFO so a
/// compiler or a browser on the same core cannot delay a tick. Without it the loop still runs;
/// its jitter then depends on the machine's load.
void prepareRealTimeThread()
{
    (void)prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
    sched_param priority{};
    priority.sched_priority = 10;
    if (const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &priority); error != 0)
        qCInfo(lcEngine) << "engine thread runs without real-time priority (" << strerror(error)
                         << "); loop jitter depends on the load";
}

} // namespace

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

void EngineRunner::startRealTime(AfterTick afterTick, std::optional<SteadyTime> epoch)
{
    Q_ASSERT(!m_thread.joinable());
    m_stop.store(false);
    m_running.store(true, std::memory_order_release);
    m_thread = std::thread([this, afterTick = std::move(afterTick), epoch] { realTimeLoop(afterTick, epoch); });
}

void EngineRunner::realTimeLoop(AfterTick afterTick, std::optional<SteadyTime> epoch)
{
    using Clock = std::chrono::steady_clock;
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(m_engine.settings().controlPeriod));
    prepareRealTimeThread();
    // Without an epoch: the clock starts now, after what a virtual part already ran. With one: the
    // clock is the epoch's, and the first tick is the next grid point after now.
    const double offset = epoch ? 0.0 : static_cast<double>(m_ticks) * m_engine.settings().controlPeriod;
    const Clock::time_point start = epoch.value_or(Clock::now());
    const Clock::time_point launched = Clock::now();
    const std::int64_t first = epoch && launched > start ? (launched - start) / period + 1 : 0;
    for (std::int64_t k = first; !m_stop.load(std::memory_order_acquire); ++k) {
        const Clock::time_point due = start + k * period;
        std::this_thread::sleep_until(due - kSpin);
        while (Clock::now() < due) {
        }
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

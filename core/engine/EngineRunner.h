#pragma once

#include "engine/SwarmEngine.h"

#include <atomic>
#include <condition_variable>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

namespace swarm::engine {

/// Runs a SwarmEngine at its control rate (docs/architecture.md, Threads), either
///  - on virtual time, as fast as the machine goes (runVirtual: the calling thread, for the CLI,
///    tests and benchmarks), or
///  - on real time, on its own thread with sleep_until on the steady clock (startRealTime).
/// Before each tick `catchUp(t)` lets the world's peers reach time t: the simulated world steps
/// its physics there; with hardware it is empty, the world moves by itself.
class EngineRunner
{
public:
    using CatchUp = std::function<void(double t)>;
    /// Called on the engine thread after every tick; true stops the loop (mission over).
    using AfterTick = std::function<bool(double t)>;

    EngineRunner(SwarmEngine &engine, CatchUp catchUp);
    ~EngineRunner();
    EngineRunner(const EngineRunner &) = delete;
    EngineRunner &operator=(const EngineRunner &) = delete;

    /// Ticks from the current time until afterTick says stop or `until` [s] is reached.
    void runVirtual(double until, const AfterTick &afterTick);

    using SteadyTime = std::chrono::steady_clock::time_point;

    /// Starts the engine thread; tick k happens at start + k * period of wall time, and the run
    /// clock is the steady clock since the start (after any virtual part).
    /// With an `epoch` the run clock is instead seconds since that epoch: tick k is due at
    /// epoch + k * period, the first one at the next such grid point after now. Hardware sessions
    /// pass the epoch their radio link and mocap client stamp arrivals with, so mocap ages and
    /// latencies compare times on one clock (docs/architecture.md, Frames and units: one clock per run).
    void startRealTime(AfterTick afterTick, std::optional<SteadyTime> epoch = std::nullopt);
    /// Asks the thread to stop and joins it, waiting at most `timeout`; false if it did not
    /// stop in time (it is then detached: it only holds the engine, which must outlive it).
    bool stop(std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));
    bool running() const { return m_running.load(std::memory_order_acquire); }
    /// Blocks until the real-time loop ended by itself (afterTick) or stop(); bounded by timeout.
    bool waitFinished(std::chrono::milliseconds timeout);

    double time() const { return m_time.load(std::memory_order_acquire); }
    /// Ticks whose start was later than one period after their due time (real time only).
    std::uint64_t overruns() const { return m_overruns.load(std::memory_order_relaxed); }

private:
    void realTimeLoop(AfterTick afterTick, std::optional<SteadyTime> epoch);
    /// Catch up, tick, count; true when afterTick asks to stop.
    bool step(double t, const AfterTick &afterTick);

    SwarmEngine &m_engine;
    CatchUp m_catchUp;
    std::thread m_thread;
    std::atomic<bool> m_stop{false}, m_running{false};
    std::atomic<double> m_time{0.0};
    std::atomic<std::uint64_t> m_overruns{0};
    std::int64_t m_ticks = 0;
    std::mutex m_finishedMutex;
    std::condition_variable m_finished;
};

} // namespace swarm::engine

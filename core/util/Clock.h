#pragma once

#include <chrono>

namespace swarm {

/// The run clock: seconds as double since the run started, monotonic. The one clock type of the
/// project, injected everywhere time matters (the simulated world, the Crazyradio link, the NatNet
/// client) so that tests and fast simulation run on virtual time and a hardware session stamps
/// radio and mocap times on one time base. now() may be called from several threads.
class Clock
{
public:
    virtual ~Clock() = default;
    virtual double now() const = 0;
};

/// Virtual time, advanced explicitly by whoever drives the simulation (one thread).
class VirtualClock final : public Clock
{
public:
    double now() const override { return m_now; }
    void set(double t) { m_now = t; }

private:
    double m_now = 0.0;
};

/// Wall time from std::chrono::steady_clock, zero at construction or at the given epoch.
class SteadyClock final : public Clock
{
public:
    SteadyClock() : m_start(std::chrono::steady_clock::now()) {}
    explicit SteadyClock(std::chrono::steady_clock::time_point epoch) : m_start(epoch) {}
    double now() const override
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    }

private:
    std::chrono::steady_clock::time_point m_start;
};

} // namespace swarm

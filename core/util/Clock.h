#pragma once

#include <chrono>

namespace swarm::sim {

/// The run clock: seconds as double since the run started, monotonic. Injected everywhere time
/// matters so that tests and fast simulation run on virtual time.
class Clock
{
public:
    virtual ~Clock() = default;
    virtual double now() const = 0;
};

/// Virtual time, advanced explicitly by whoever drives the simulation.
class VirtualClock final : public Clock
{
public:
    double now() const override { return m_now; }
    void set(double t) { m_now = t; }

private:
    double m_now = 0.0;
};

/// Wall time from std::chrono::steady_clock, zero at construction.
class SteadyClock final : public Clock
{
public:
    SteadyClock() : m_start(std::chrono::steady_clock::now()) {}
    double now() const override
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    }

private:
    std::chrono::steady_clock::time_point m_start;
};

} // namespace swarm::sim

#pragma once

namespace swarm::ui {

/// The control loop's rate as the operator reads it: an exponential average of the engine's
/// measured loop periods (TickTiming::loopPeriod), so one late tick does not make the figure
/// jump. The connection strip and the status line show the same average.
class LoopRate
{
public:
    /// Takes one loop period [s]; a period <= 0 (no tick yet) is ignored.
    void add(double period)
    {
        if (period <= 0.0)
            return;
        m_period = m_period <= 0.0 ? period : (1.0 - kSmoothing) * m_period + kSmoothing * period;
    }
    void reset() { m_period = 0.0; }
    bool known() const { return m_period > 0.0; }
    /// Hz; meaningful when known().
    double hz() const { return 1.0 / m_period; }

private:
    /// Weight of the newest period: about a second of the window's 30 Hz reads.
    static constexpr double kSmoothing = 0.05;
    double m_period = 0.0; ///< s
};

} // namespace swarm::ui

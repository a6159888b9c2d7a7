#pragma once

#include <cmath>

namespace swarm::control {

/**
 * Horizon length of the receding-horizon problem, T(t) = Tf (1 - exp(-alpha (t - t0))) for
 * alpha > 0, or the constant Tf for alpha <= 0 (autogenu-jupyter include/cgmres/horizon.hpp).
 *
 * T(t0) = 0 is what makes the zero-horizon initialisation exact: with no horizon the optimality
 * conditions reduce to dH/du(t0, x0, u, phi_x(x0)) = 0 at one point. Before t0 the length is 0.
 */
class HorizonSchedule
{
public:
    HorizonSchedule(double finalLength, double growthRate, double startTime = 0.0)
        : m_finalLength(finalLength), m_growthRate(growthRate), m_startTime(startTime)
    {
    }

    /// T(t). expm1 keeps the small-t values accurate, where the continuation starts.
    double length(double t) const
    {
        if (!growing())
            return m_finalLength;
        const double elapsed = t - m_startTime;
        if (!(elapsed > 0.0))
            return 0.0;
        return -m_finalLength * std::expm1(-m_growthRate * elapsed);
    }

    /// Restarts the growth at t0 (no effect on a fixed horizon).
    void restart(double startTime) { m_startTime = startTime; }

    bool growing() const { return m_growthRate > 0.0; }
    double finalLength() const { return m_finalLength; }
    double growthRate() const { return m_growthRate; }
    double startTime() const { return m_startTime; }

private:
    double m_finalLength;
    double m_growthRate;
    double m_startTime;
};

} // namespace swarm::control

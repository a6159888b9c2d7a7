#pragma once

#include <algorithm>

namespace swarm::engine {

/// The one dt policy of the control loop: the time step every controller of a tick integrates
/// over (the hover PID's integral, the formation's bias estimator, the hover-thrust learner, the
/// blind descent of a lost drone) at a tick at run time t [s], given the time of the previous
/// tick (negative before the first) and the nominal control period.
///  - First tick: there is no previous tick to measure from, so one nominal period.
///  - Gaps: a late tick (the machine was busy; a gap of kLoopStall periods is reported as
///    "engine.loop_stall") integrates at most 4 periods. The drones flew on the old setpoints
///    meanwhile; integrating the whole gap in one step would put an error held for the gap into
///    the integrals at once and kick the next setpoint.
///  - Early ticks: at least a quarter period. EngineRunner keeps tick k at start + k * period,
///    so the tick after a late one comes early; the step stays of the order of the control
///    period the gains were tuned for (docs/controller.md).
/// The measured period itself (TickTiming::loopPeriod, the stall check) is not clamped.
inline double controlStep(double previousTick, double t, double period)
{
    if (previousTick < 0.0)
        return period;
    return std::clamp(t - previousTick, 0.25 * period, 4.0 * period);
}

} // namespace swarm::engine

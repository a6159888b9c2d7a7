#pragma once

#include "sim/Fault.h"
#include "sim/SimulatedCrazyflie.h"
#include "sim/SimulatedMocap.h"
#include "sim/SimulatedRadio.h"
#include "sim/SimulationSettings.h"
#include "util/Clock.h"
#include "util/Result.h"

#include <memory>
#include <vector>

namespace swarm::sim {

/// The simulated lab: drones (physics 1 kHz RK4, firmware 500 Hz), the mocap system and the
/// radios, on one virtual clock. Same seed and same inputs give bit-identical trajectories: all
/// randomness comes from per-part generators seeded from the settings' seed, and every step
/// runs in a fixed order.
class SimulatedWorld
{
public:
    SimulatedWorld(std::vector<DroneSetup> drones, const SimulationSettings &settings);
    SimulatedWorld(const SimulatedWorld &) = delete;
    SimulatedWorld &operator=(const SimulatedWorld &) = delete;

    /// Runs the world up to time t [s] (on the physics grid), then the radio up to t.
    void advanceTo(double t);
    void advanceBy(double dt) { advanceTo(time() + dt); }
    double time() const { return m_clock.now(); }
    const Clock &clock() const { return m_clock; }

    std::size_t droneCount() const { return m_drones.size(); }
    SimulatedCrazyflie &drone(std::size_t i) { return *m_drones.at(i); }
    const SimulatedCrazyflie &drone(std::size_t i) const { return *m_drones.at(i); }
    SimulatedRadio &radio() { return *m_radio; }
    SimulatedMocap &mocap() { return *m_mocap; }
    const SimulationSettings &settings() const { return m_settings; }

    /// Schedules a fault; the error names the field that does not fit this world.
    Status schedule(const Fault &fault);

    std::uint64_t physicsSteps() const { return m_tick; }

private:
    struct ScheduledFault
    {
        Fault fault;
        bool started = false;
        bool ended = false;
    };

    void stepOnce();
    void applyFaults(double t);
    void setFaultActive(const Fault &fault, bool active);
    void captureMocap(double t0, double t1);

    SimulationSettings m_settings;
    double m_dt;
    int m_firmwareDivider;
    VirtualClock m_clock;
    std::vector<std::unique_ptr<SimulatedCrazyflie>> m_drones;
    std::unique_ptr<SimulatedRadio> m_radio;
    std::unique_ptr<SimulatedMocap> m_mocap;
    std::vector<ScheduledFault> m_faults;
    std::vector<vehicle::RigidBodyState> m_previousBodies, m_currentBodies;
    std::vector<PoseSample> m_samples;
    std::uint64_t m_tick = 0;
};

/// Paces a world against the wall clock for interactive use (the GUI): advancing to simulated
/// time t first sleeps until t / speed of wall time has passed since the pacer started.
class RealTimePacer
{
public:
    explicit RealTimePacer(SimulatedWorld &world, double speed = 1.0);
    void advanceTo(double t);

private:
    SimulatedWorld &m_world;
    double m_speed;
    SteadyClock m_wall;
    double m_startSimTime;
};

} // namespace swarm::sim

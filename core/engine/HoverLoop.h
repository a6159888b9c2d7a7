#pragma once

#include "control/HoverPidController.h"
#include "engine/SwarmTracker.h"
#include "radio/CrtpMessages.h"
#include "radio/RadioLink.h"
#include "vehicle/ThrustMap.h"

#include <vector>

namespace swarm::engine {

/// A per-drone hover loop through the real boundaries: newest mocap frame in, one RPYT packet per
/// drone out over a RadioLink, with a PID position controller per drone. The simulator's tests and
/// benchmarks fly with it where the engine's state machine would be in the way (attitude steps,
/// telemetry, formation-loop experiments); the engine itself flies DronePilot. Not thread-safe:
/// one caller ticks it.
class HoverLoop
{
public:
    struct Target
    {
        Eigen::Vector3d position = Eigen::Vector3d(0, 0, 1);
        bool motorsOn = true;
    };

    HoverLoop(std::vector<int> rigidBodyIds, const vehicle::VehicleParameters &vehicle,
        vehicle::FirmwareVersion firmware);

    void setTarget(std::size_t drone, const Target &target) { m_targets.at(drone) = target; }
    /// Replaces the roll the position controller asks for by a fixed on-wire roll [deg] (attitude
    /// step experiments, thesis §6.5-6.6); NaN gives control back.
    void setRollOverride(std::size_t drone, double rollDeg) { m_rollOverride.at(drone) = rollDeg; }

    /// One control tick at time t [s].
    void tick(double t, mocap::MocapSource &mocap, radio::RadioLink &link);

    const crtp::RpytSetpoint &lastSetpoint(std::size_t drone) const { return m_last.at(drone); }
    const DroneEstimate &estimate(std::size_t drone) const { return m_tracker.estimate(drone); }
    std::size_t droneCount() const { return m_tracker.droneCount(); }

    static constexpr double kMaxTilt = 20.0 * 3.14159265358979323846 / 180.0; ///< firmware velocity-loop limit

private:
    SwarmTracker m_tracker;
    vehicle::ThrustMap m_thrustMap;
    std::vector<Target> m_targets;
    std::vector<double> m_rollOverride;
    std::vector<control::HoverPidController> m_controllers;
    std::vector<crtp::RpytSetpoint> m_last;
    std::vector<bool> m_unlocked;
    double m_lastTick = -1.0;
};

} // namespace swarm::engine

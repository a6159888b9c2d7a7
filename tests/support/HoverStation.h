#pragma once

#include "control/HoverPidController.h"
#include "engine/ControlStep.h"
#include "engine/RpytOutput.h"
#include "engine/SwarmTracker.h"
#include "radio/CrtpMessages.h"
#include "radio/RadioLink.h"
#include "vehicle/ThrustMap.h"

#include <cmath>
#include <limits>
#include <vector>

namespace swarm::testsupport {

/// A bare station for the simulator's own tests and benchmark: newest mocap frame in, one RPYT
/// packet per drone out over the RadioLink, a PID position controller per drone, and nothing
/// else (no connect, no telemetry, no state machine). They test the simulated firmware, radio and
/// mocap, and need what the engine does not offer: a fixed on-wire roll (attitude steps, thesis
/// §6.5-6.6), a station that falls silent (the firmware watchdog), the radio to themselves (a
/// TelemetryClient on its own). Flights of the station go through SwarmEngine
/// (tests/engine/EngineRig.h); this is not a second engine and does not ship. Its dt is the
/// engine's (engine::controlStep).
class HoverStation
{
public:
    struct Target
    {
        Eigen::Vector3d position = Eigen::Vector3d(0, 0, 1);
        bool motorsOn = true;
    };

    static constexpr double kPeriod = 0.01; ///< s, the engine's default control period
    static constexpr double kMaxTilt = 20.0 * 3.14159265358979323846 / 180.0; ///< firmware velocity-loop limit

    HoverStation(std::vector<int> rigidBodyIds, const vehicle::VehicleParameters &vehicle,
                 vehicle::FirmwareVersion firmware)
        : m_tracker(std::move(rigidBodyIds)), m_thrustMap(vehicle, firmware), m_targets(m_tracker.droneCount()),
          m_rollOverride(m_tracker.droneCount(), std::numeric_limits<double>::quiet_NaN()),
          m_controllers(m_tracker.droneCount(), control::HoverPidController(vehicle.mass)),
          m_unlocked(m_tracker.droneCount(), false)
    {}

    void setTarget(std::size_t drone, const Target &target) { m_targets.at(drone) = target; }
    /// Replaces the roll the position controller asks for by a fixed on-wire roll [deg]; NaN
    /// gives control back.
    void setRollOverride(std::size_t drone, double rollDeg) { m_rollOverride.at(drone) = rollDeg; }

    /// One control tick at time t [s].
    void tick(double t, mocap::MocapSource &mocap, radio::RadioLink &link)
    {
        const double dt = engine::controlStep(m_lastTick, t, kPeriod);
        m_lastTick = t;
        m_tracker.refresh(mocap);
        for (std::size_t i = 0; i < m_tracker.droneCount(); ++i) {
            crtp::RpytSetpoint sp; // zero thrust: the first packet unlocks the RPYT thrust lock
            const engine::DroneEstimate &e = m_tracker.estimate(i);
            if (m_unlocked[i] && m_targets[i].motorsOn && e.valid) {
                const Eigen::Vector3d force =
                    m_controllers[i].update(e.position, e.velocity, m_targets[i].position, Eigen::Vector3d::Zero(), dt);
                sp = engine::rpytForForce(force, e.yaw, 0.0, kMaxTilt, m_thrustMap);
                if (!std::isnan(m_rollOverride[i]))
                    sp.roll = static_cast<float>(m_rollOverride[i]);
            } else {
                m_controllers[i].reset();
            }
            m_unlocked[i] = true;
            link.send(static_cast<int>(i), crtp::encode(crtp::UplinkMessage{sp}));
        }
    }

private:
    engine::SwarmTracker m_tracker;
    vehicle::ThrustMap m_thrustMap;
    std::vector<Target> m_targets;
    std::vector<double> m_rollOverride;
    std::vector<control::HoverPidController> m_controllers;
    std::vector<bool> m_unlocked;
    double m_lastTick = -1.0;
};

} // namespace swarm::testsupport

#pragma once

#include "control/HoverPidController.h"
#include "engine/DroneStateEstimator.h"
#include "radio/CrtpMessages.h"
#include "vehicle/ThrustMap.h"
#include "vehicle/VehicleParameters.h"

namespace swarm::engine {

/// Flies one drone outside the formation: the take-off climb, hovering on a spot, the landing
/// descent, the blind descent after a mocap loss, and the zero-thrust stream that disarms it.
/// The per-drone PID position controller (control::HoverPidController) does the work; the pilot
/// moves its target along a ramp so a climb or descent has a bounded speed.
class DronePilot
{
public:
    enum class Mode {
        Off,          ///< zero thrust (also unlocks the RPYT thrust lock before a take-off)
        Climb,        ///< target ramps up to the take-off height
        Hold,         ///< target fixed
        Descend,      ///< target ramps down to the floor, then motors off
        BlindDescent, ///< no position: level, thrust below hover, then motors off
    };

    DronePilot(const vehicle::VehicleParameters &vehicle, vehicle::FirmwareVersion firmware, double maxTilt);

    void off();
    void climb(const DroneEstimate &from, double height, double speed, double t);
    void hold(const Eigen::Vector3d &position);
    void descend(const DroneEstimate &from, double speed, double t);
    void blindDescent(double height, double thrustRatio, double t);

    /// The setpoint for this tick; dt is the control period.
    crtp::RpytSetpoint update(double t, double dt, const DroneEstimate &estimate);

    Mode mode() const { return m_mode; }
    const Eigen::Vector3d &target() const { return m_target; }
    const Eigen::Vector3d &targetVelocity() const { return m_targetVelocity; }
    /// Climb: the ramp has reached the height and the drone is within `tolerance` of it.
    bool climbFinished(const DroneEstimate &estimate, double tolerance) const;
    /// Descend / BlindDescent finished: the motors are off now (Mode::Off).
    bool motorsOff() const { return m_mode == Mode::Off; }

private:
    double rampPosition(double t) const;

    vehicle::ThrustMap m_thrustMap;
    control::HoverPidController m_controller;
    double m_mass, m_maxTilt;
    Mode m_mode = Mode::Off;
    Eigen::Vector3d m_target = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_targetVelocity = Eigen::Vector3d::Zero();
    double m_rampStart = 0.0, m_rampFrom = 0.0, m_rampTo = 0.0, m_rampSpeed = 0.0;
    double m_blindUntil = 0.0, m_blindRatio = 1.0;
    double m_floorSince = -1.0;
};

} // namespace swarm::engine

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
        BlindDescent, ///< no position: brake, thrust below the learned hover, then motors off
    };

    DronePilot(const vehicle::VehicleParameters &vehicle, vehicle::FirmwareVersion firmware, double maxTilt);

    void off();
    void climb(const DroneEstimate &from, double height, double speed, double t);
    void hold(const Eigen::Vector3d &position);
    void descend(const DroneEstimate &from, double speed, double t);
    /// Mocap lost: flown open loop from the last estimate. The vertical force stays below
    /// `hoverForce` (the drone's own, HoverThrustLearner) at all times, so the drone cannot climb:
    /// `thrustRatio` of it until the dead-reckoned descent reaches kBlindDescentSpeed, then a
    /// quarter of that margin; the horizontal velocity at the loss is braked to zero. The motors
    /// stop when the dead-reckoned height reaches the floor, or after kBlindDescentMaxTime.
    void blindDescent(const DroneEstimate &from, double hoverForce, double thrustRatio, double t);

    static constexpr double kBlindDescentSpeed = 0.5;    ///< m/s, dead-reckoned, before the thrust eases
    static constexpr double kBlindDescentMaxTime = 10.0; ///< s: motors off whatever the dead reckoning says

    /// The setpoint for this tick; dt is the control period.
    crtp::RpytSetpoint update(double t, double dt, const DroneEstimate &estimate);

    Mode mode() const { return m_mode; }
    const Eigen::Vector3d &target() const { return m_target; }
    const Eigen::Vector3d &targetVelocity() const { return m_targetVelocity; }
    /// Climb: the ramp has reached the height and the drone is within `tolerance` of it.
    bool climbFinished(const DroneEstimate &estimate, double tolerance) const;
    /// Descend / BlindDescent finished: the motors are off now (Mode::Off).
    bool motorsOff() const { return m_mode == Mode::Off; }
    /// Blind descent: where the dead reckoning puts the drone (the report's reference while blind).
    const Eigen::Vector3d &deadReckonedPosition() const { return m_blind.position; }
    /// The nominal hover force of the vehicle parameters [N] (mass x g).
    double nominalHoverForce() const;

private:
    double rampPosition(double t) const;

    vehicle::ThrustMap m_thrustMap;
    control::HoverPidController m_controller;
    double m_mass, m_maxTilt;
    Mode m_mode = Mode::Off;
    Eigen::Vector3d m_target = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_targetVelocity = Eigen::Vector3d::Zero();
    double m_rampStart = 0.0, m_rampFrom = 0.0, m_rampTo = 0.0, m_rampSpeed = 0.0;
    struct BlindDescent
    {
        Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< dead-reckoned [m]
        Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); ///< dead-reckoned [m/s]
        double hoverForce = 0.0, ratio = 1.0, deadline = 0.0;
    } m_blind;
    crtp::RpytSetpoint blindSetpoint(double t, double dt, double yaw);
    double m_floorSince = -1.0;
};

} // namespace swarm::engine

#pragma once

#include "control/CgmresSettings.h"
#include "control/CollisionSafetyFilter.h"
#include "control/ConsensusSettings.h"
#include "control/ControllerKind.h"
#include "control/DecentralizedMpcSettings.h"
#include "control/FormationController.h"
#include "control/FormationProblemSettings.h"
#include "control/HoverPidController.h"
#include "control/PotentialFieldSettings.h"
#include "engine/DroneStateEstimator.h"
#include "engine/ForceBiasEstimator.h"
#include "formation/ReferenceGenerator.h"
#include "radio/CrtpMessages.h"
#include "vehicle/ThrustMap.h"

#include <memory>
#include <span>
#include <vector>

namespace swarm::engine {

/// What one step of the formation controller did, for the engine's timing record.
struct FormationTick
{
    control::CgmresReport report;
    bool fallback = false; ///< some drone's command was rejected: it flew the per-drone PID this tick
    double solveMicroseconds = 0.0;
    int shareMessages = 0; ///< decentralized MPC: control::ControllerTick::shareMessages
    int sharesLost = 0;    ///< decentralized MPC: control::ControllerTick::sharesLost
};

/// The formation loop of the engine's tick (thesis §4.2, §5.2; docs/controller.md, "In the loop"):
/// the members' estimates (SwarmEngine tracks every drone once) -> formation references
/// (taxonomy) -> one step of the formation controller (control::FormationController, built by
/// engine::makeFormationController for Settings::kind) -> one force per drone -> one RPYT
/// setpoint per drone, which the engine sends. The drones must already fly (they take off on their
/// DronePilot). A slow per-drone integral (ForceBiasEstimator) makes the model-based controllers
/// offset-free. A drone whose command is not valid this tick (a rejected solver step, an injected
/// rejection) flies a per-drone PID towards its reference instead.
class FormationLoop
{
public:
    struct Settings
    {
        /// Which controller flies the formation (controller.kind in docs/missions.md).
        control::ControllerKind kind = control::ControllerKind::CentralizedMpc;
        /// The centralized MPC's problem; its maxTilt bounds every controller's setpoints and its
        /// collisionRadius is the mission's one R_r (docs/missions.md).
        control::FormationProblemSettings problem;
        control::CgmresSettings solver; ///< the MPCs' C/GMRES settings
        control::DecentralizedMpcSettings decentralized;
        control::PotentialFieldSettings potentialField; ///< kind potential_field
        control::ConsensusSettings consensus;           ///< kind consensus
        /// ForceBiasEstimator gains [1/s^3] per axis and radius [m]; zero gains turn it off. The
        /// hover PID integrates its own error and flies without it.
        // z only by default: the simulated drones hover 1 cm low under the MPC (thrust-map
        // quantisation and battery-compensation lag); an x-y integral winds up on the approach and
        // overshoots (measured: 1.8 cm). Real drones with roll/pitch trim may want 0.2-0.5 there.
        Eigen::Vector3d biasGain = Eigen::Vector3d(0.0, 0.0, 6.0);
        double biasRadius = 0.05;
        /// Every command passes through it before it becomes RPYT (docs/controller.md, "Collision safety").
        control::CollisionSafetySettings safetyFilter;
    };

    /// `controller` flies the formation's droneCount drones (engine::makeFormationController);
    /// step() is given at most maxObstacles obstacles.
    static Result<std::unique_ptr<FormationLoop>> create(std::size_t droneCount, std::size_t maxObstacles,
                                                         const vehicle::VehicleParameters &vehicle,
                                                         vehicle::FirmwareVersion firmware, const Settings &settings,
                                                         std::unique_ptr<formation::ReferenceGenerator> formation,
                                                         std::unique_ptr<control::FormationController> controller);

    void setMission(const formation::MissionReference &mission) { m_mission = mission; }

    /// One control step at run time t over dt seconds (the engine's controlStep, ControlStep.h)
    /// on the members' estimates: estimates[i] is drone i of this loop. `obstacles` are the other
    /// airborne drones, which the safety filter keeps the members clear of. The setpoints are in
    /// lastSetpoint(); nothing is sent.
    const FormationTick &step(double t, double dt, std::span<const DroneEstimate> estimates,
                              std::span<const control::SafetyObstacle> obstacles);
    /// Consecutive ticks with a rejected command (any drone on the fallback) up to the last one
    /// (0 after a tick on which every drone flew the controller).
    int consecutiveRejections() const { return m_consecutiveRejections; }
    /// Forces the next `count` steps to be rejected (tests and fault drills of the supervisor).
    void injectRejections(int count) { m_injectedRejections = count; }

    const formation::SlotReference &reference(std::size_t drone) const { return m_references.at(drone); }
    const crtp::RpytSetpoint &lastSetpoint(std::size_t drone) const { return m_last.at(drone); }

private:
    FormationLoop(std::size_t droneCount, const vehicle::VehicleParameters &vehicle, vehicle::FirmwareVersion firmware,
                  const Settings &settings, std::unique_ptr<formation::ReferenceGenerator> formation,
                  std::unique_ptr<control::FormationController> controller, control::CollisionSafetyFilter safety);

    /// Estimates -> the taxonomy's references -> the controller's inputs.
    void measure();
    /// The controller's step, timed, and the injected rejections.
    void runController(double t, double dt);
    /// Invalid commands -> the per-drone PID; valid ones get the offset-free bias.
    void fallBack(double dt);
    /// The commands through the collision safety filter, as flown -> one RPYT setpoint per drone
    /// (the only place that makes them).
    void writeSetpoints(std::span<const control::SafetyObstacle> obstacles);

    vehicle::ThrustMap m_thrustMap;
    double m_maxTilt;
    bool m_biasOn;
    std::unique_ptr<formation::ReferenceGenerator> m_formation;
    std::unique_ptr<control::FormationController> m_controller;
    control::CollisionSafetyFilter m_safety;
    formation::MissionReference m_mission;
    std::vector<formation::DroneState> m_swarm;
    std::vector<formation::SlotReference> m_references;
    std::vector<control::ControlledDrone> m_inputs;
    std::vector<control::ControlCommand> m_commands;
    std::vector<control::HoverPidController> m_fallback;
    std::vector<ForceBiasEstimator> m_bias;
    std::vector<crtp::RpytSetpoint> m_last;
    std::span<const DroneEstimate> m_estimates;
    FormationTick m_tick;
    int m_consecutiveRejections = 0;
    int m_injectedRejections = 0;
};

} // namespace swarm::engine

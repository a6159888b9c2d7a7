#pragma once

#include "control/CgmresSolver.h"
#include "control/CollisionSafetyFilter.h"
#include "control/FormationProblem.h"
#include "control/HoverPidController.h"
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
    bool fallback = false; ///< the solver's step was rejected: per-drone PID this tick
    double solveMicroseconds = 0.0;
    int shareMessages = 0; ///< decentralized MPC: control::ControllerTick::shareMessages
    int sharesLost = 0;    ///< decentralized MPC: control::ControllerTick::sharesLost
};

/// The centralized formation controller of the engine's tick (thesis §4.2, §4.4, §5.2): the
/// members' estimates (SwarmEngine tracks every drone once) -> formation references (taxonomy) ->
/// one C/GMRES update for the whole swarm -> forces -> one RPYT setpoint per drone, which the
/// engine sends. The drones must already fly (they take off on their DronePilot). A slow
/// per-drone integral (ForceBiasEstimator) makes the tracking offset-free. When the solver
/// rejects a step, that tick falls back to a per-drone PID towards each reference and the solver
/// is re-initialised from the measured state.
class FormationLoop
{
public:
    struct Settings
    {
        control::FormationProblemSettings problem;
        control::CgmresSettings solver;
        /// ForceBiasEstimator gains [1/s^3] per axis and radius [m]; zero gains turn it off.
        Eigen::Vector3d biasGain = Eigen::Vector3d(0.0, 0.0, 6.0);
        double biasRadius = 0.05;
        /// false: every drone flies its slot reference with its own PID (no coupling, no solver),
        /// the mission's "hover_pid" controller and a baseline for comparisons.
        bool useMpc = true;
        /// Every command passes through it before it becomes RPYT (docs/controller.md, "Collision safety").
        control::CollisionSafetySettings safetyFilter;
        // z only by default: the simulated drones hover 1 cm low under the MPC (thrust-map
        // quantisation and battery-compensation lag); an x-y integral winds up on the approach and
        // overshoots (measured: 1.8 cm). Real drones with roll/pitch trim may want 0.2-0.5 there.

    };

    /// The loop keeps references into itself (the solver into the problem), hence a unique_ptr.
    static Result<std::unique_ptr<FormationLoop>> create(std::size_t droneCount,
                                                         const vehicle::VehicleParameters &vehicle,
                                                         vehicle::FirmwareVersion firmware, const Settings &settings,
                                                         std::unique_ptr<formation::ReferenceGenerator> formation);

    void setMission(const formation::MissionReference &mission) { m_mission = mission; }

    /// One control step at run time t over dt seconds (the engine's controlStep, ControlStep.h)
    /// on the members' estimates: estimates[i] is drone i of this loop. The setpoints are in
    /// lastSetpoint(); nothing is sent.
    const FormationTick &step(double t, double dt, std::span<const DroneEstimate> estimates);
    /// Consecutive rejected steps up to the last one (0 after an accepted step).
    int consecutiveRejections() const { return m_consecutiveRejections; }
    /// Forces the next `count` steps to be rejected (tests and fault drills of the supervisor).
    void injectRejections(int count) { m_injectedRejections = count; }

    const formation::SlotReference &reference(std::size_t drone) const { return m_references.at(drone); }
    const crtp::RpytSetpoint &lastSetpoint(std::size_t drone) const { return m_last.at(drone); }

private:
    FormationLoop(std::size_t droneCount, const vehicle::VehicleParameters &vehicle, vehicle::FirmwareVersion firmware,
                  const Settings &settings, control::FormationProblem problem,
                  std::unique_ptr<formation::ReferenceGenerator> formation);

    void measure();
    void compute(double t, double dt);
    /// m_commands through the collision safety filter, then to RPYT setpoints.
    void output();

    vehicle::ThrustMap m_thrustMap;
    control::FormationProblem m_problem;
    std::unique_ptr<control::CgmresSolver> m_solver;
    std::unique_ptr<formation::ReferenceGenerator> m_formation;
    formation::MissionReference m_mission;
    std::vector<formation::DroneState> m_swarm;
    std::vector<formation::SlotReference> m_references;
    std::vector<control::HoverPidController> m_fallback;
    std::vector<ForceBiasEstimator> m_bias;
    std::vector<crtp::RpytSetpoint> m_last;
    std::unique_ptr<control::CollisionSafetyFilter> m_safety;
    std::vector<control::ControlledDrone> m_measured;
    std::vector<control::ControlCommand> m_commands;
    std::span<const DroneEstimate> m_estimates;
    Eigen::VectorXd m_state;
    FormationTick m_tick;
    bool m_initialised = false;
    bool m_useMpc = true;
    int m_consecutiveRejections = 0;
    int m_injectedRejections = 0;
};

} // namespace swarm::engine

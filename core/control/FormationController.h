#pragma once

#include "control/CgmresReport.h"

#include <Eigen/Core>

#include <span>

namespace swarm::control {

/// One drone of the formation as a controller sees it at this tick (world frame, z up, SI): the
/// engine's estimate and the reference its formation taxonomy gives it (formation::ReferenceGenerator).
struct ControlledDrone
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero();          ///< [m] measured
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< [m/s] measured
    double yaw = 0.0;                                            ///< [rad] measured
    Eigen::Vector3d referencePosition = Eigen::Vector3d::Zero(); ///< [m] the slot at this tick
    Eigen::Vector3d referenceVelocity = Eigen::Vector3d::Zero(); ///< [m/s] its feed-forward
    double referenceYaw = 0.0;                                   ///< [rad] the formation heading
};

/// What a controller asks of one drone: the world force [N] the thrust vector must make (gravity
/// compensation included, as control::attitudeForForce takes it) and the yaw rate [rad/s].
/// `valid == false`: the controller has no trustworthy command for this drone this tick, and
/// the engine flies it on its per-drone PID fallback instead (engine::FormationLoop).
struct ControlCommand
{
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    double yawRate = 0.0;
    bool valid = true;
};

/// What one step did, for the engine's timing record and the study (docs/study.md).
struct ControllerTick
{
    /// The MPCs' solver report (the decentralized MPC: the worst drone's, by status then
    /// residual); the other controllers leave it Ok.
    CgmresReport report;
    int invalidDrones = 0; ///< commands with valid == false
    int shareMessages = 0; ///< decentralized MPC: predicted trajectories delivered this tick
    int sharesLost = 0;    ///< decentralized MPC: shares lost this tick (extrapolated instead)
};

/**
 * A formation controller of the engine's tick (docs/controller.md): the members' measured states
 * and references in, one command per drone out. Implementations: the centralized C/GMRES MPC
 * (thesis §4.4), the decentralized MPC (§4.2, figure 7b), the potential field and the Laplacian
 * consensus (§4.3), the per-drone hover PID.
 *
 * Sizes are fixed at creation (the engine builds a new controller when the members change) and
 * step() allocates nothing. Not thread-safe: one engine thread steps it; an implementation may
 * use worker threads inside step() but returns only when they are done.
 */
class FormationController
{
public:
    virtual ~FormationController() = default;

    /// The number of drones the controller was built for.
    virtual int droneCount() const = 0;

    /// One control step at run time t [s] over dt [s] (engine::controlStep). Preconditions
    /// (asserted): drones.size() == out.size() == droneCount(), every value finite.
    virtual ControllerTick step(double t, double dt, std::span<const ControlledDrone> drones,
                                std::span<ControlCommand> out) = 0;

    /// Forget the internal state (solver warm start, integrals, shared trajectories): the next
    /// step starts again from the measured state, as after a fallback tick.
    virtual void reset() = 0;

protected:
    FormationController() = default;
    FormationController(const FormationController &) = default;
    FormationController &operator=(const FormationController &) = default;
};

} // namespace swarm::control

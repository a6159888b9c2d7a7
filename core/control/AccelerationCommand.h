#pragma once

#include "control/FormationController.h"

#include <Eigen/Core>

namespace swarm::control {

/// Turns the acceleration a formation law asks of a drone into its ControlCommand, for the
/// controllers whose law is an acceleration (the potential field and the consensus, thesis §4.3):
/// saturate, add gravity, scale by the mass ("force -> RPYT as the MPC does": the engine converts
/// the force with control::attitudeForForce and toRpyt, as for the MPC).
///
/// Saturation. The horizontal specific force is bounded by g tan(alpha_max), keeping its
/// direction: at zero vertical acceleration that is exactly a tilt of alpha_max (the thesis'
/// input constraint f_x^2 + f_y^2 <= (m g alpha_max)^2 of §4.4 is the small-angle form of it).
/// The vertical acceleration is bounded by kVerticalLimit g either way, so the collective thrust
/// stays within 0.5..1.5 m g (about 1.55 m g at full tilt), inside the Crazyflie's ~2 m g of
/// thrust and never negative.
struct AccelerationCommand
{
    static constexpr double kVerticalLimit = 0.5; ///< |a_z| <= kVerticalLimit g

    double mass = 0.029;   ///< [kg]
    double gravity = 9.81; ///< [m/s^2]
    double maxTilt = 0.35; ///< alpha_max [rad], FormationProblemSettings::maxTilt

    /// `acceleration` [m/s^2] without gravity, bounded as above.
    Eigen::Vector3d saturate(const Eigen::Vector3d &acceleration) const;
    /// The valid command of force m (saturate(a) + g e_z) and the yaw rate [rad/s].
    ControlCommand command(const Eigen::Vector3d &acceleration, double yawRate) const;
};

/// gain [1/s] times the heading error referenceYaw - yaw wrapped to [-pi, pi]: the shortest turn.
double yawRateTowards(double yaw, double referenceYaw, double gain);

} // namespace swarm::control

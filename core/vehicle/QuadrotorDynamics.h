#pragma once

#include "vehicle/ThrustMap.h"
#include "vehicle/VehicleParameters.h"

#include <Eigen/Core>

namespace swarm::vehicle {

/// The 12 rigid-body states of thesis §3.1, in the z-up world frame (x, y horizontal, metres) with
/// a body frame x forward, y left, z up. The thesis derives its equations z-down; here gravity is
/// -g along z and thrust pushes along +z of the body.
struct RigidBodyState
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< m, world
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); ///< m/s, world
    /// Roll phi, pitch theta, yaw psi [rad]: R_WB = Rz(psi) Ry(theta) Rx(phi), the thesis' "(1,2,3)"
    /// sequence R_BW = R_Ox(phi) R_Oy(theta) R_Oz(psi) of passive rotations (§3.1).
    Eigen::Vector3d euler = Eigen::Vector3d::Zero();
    Eigen::Vector3d bodyRate = Eigen::Vector3d::Zero(); ///< rad/s, body
};

/// Rigid body plus the four rotor speeds that carry the first-order motor lag.
struct VehicleState
{
    RigidBodyState body;
    Eigen::Vector4d rotorSpeed = Eigen::Vector4d::Zero(); ///< rad/s, M1..M4
};

/// Inputs held constant over one integration step.
struct ActuatorInput
{
    Eigen::Vector4d duty = Eigen::Vector4d::Zero(); ///< PWM duty per motor, [0, 1]
    double supplyVoltage = 0.0;                      ///< V at the motors (loaded battery)
    /// Thrust efficiency per motor, 1 = healthy, 0 = failed (fault injection).
    Eigen::Vector4d motorHealth = Eigen::Vector4d::Ones();
};

/// Collective thrust along body z [N] and body torque [N m] of the four rotors.
struct Wrench
{
    double thrust = 0.0;
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

/// Newton-Euler model of thesis §3.2-3.3 with Förster's rotor maps, rotor drag and motor lag,
/// integrated with RK4; the floor at z = 0 holds a landed vehicle.
class QuadrotorDynamics
{
public:
    QuadrotorDynamics(const VehicleParameters &parameters, const ThrustMap &thrustMap);

    /// Advances the state by dt with RK4, then applies floor contact.
    void step(VehicleState &state, const ActuatorInput &input, double dt) const;

    /// Rotor thrusts [N] for rotor speeds, scaled by motor health.
    Eigen::Vector4d rotorThrusts(const Eigen::Vector4d &rotorSpeed, const Eigen::Vector4d &health) const;
    /// Thrust and torque for per-motor thrusts, with the configured motor layout and spin
    /// directions (M1 and M3 counter-clockwise seen from above, so their reaction torque is -z).
    Wrench wrench(const Eigen::Vector4d &rotorThrust) const;

    /// Rotation body -> world for the Euler angles (roll, pitch, yaw).
    static Eigen::Matrix3d rotation(const Eigen::Vector3d &euler);
    /// Euler-angle rates from body rates: the W matrix of thesis §3.2.
    static Eigen::Matrix3d eulerRateMatrix(const Eigen::Vector3d &euler);

    /// True when the vehicle rests on the floor.
    static bool onFloor(const RigidBodyState &body) { return body.position.z() <= 0.0; }

    const VehicleParameters &parameters() const { return m_p; }

private:
    using Vector16 = Eigen::Matrix<double, 16, 1>;
    Vector16 derivative(const Vector16 &x, const ActuatorInput &input, const Eigen::Vector4d &targetRotorSpeed) const;
    void applyFloorContact(VehicleState &state, const ActuatorInput &input) const;

    VehicleParameters m_p;
    ThrustMap m_thrustMap;
    Eigen::Matrix3d m_inertiaInverse;
    Eigen::Matrix<double, 4, 2> m_motorXY; ///< motor positions in the body x-y plane [m]
    Eigen::Vector4d m_spin;                ///< +1 counter-clockwise seen from above
};

} // namespace swarm::vehicle

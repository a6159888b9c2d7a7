#include "vehicle/QuadrotorDynamics.h"

#include "vehicle/StandardGravity.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>

namespace swarm::vehicle {

QuadrotorDynamics::QuadrotorDynamics(const VehicleParameters &parameters, const ThrustMap &thrustMap)
    : m_p(parameters), m_thrustMap(thrustMap), m_inertiaInverse(parameters.inertia.inverse())
{
    const double l = parameters.armLength;
    if (parameters.configuration == MotorConfiguration::Cross) {
        const double a = l / std::sqrt(2.0);
        m_motorXY << a, -a, -a, -a, -a, a, a, a; // M1 front-right ... M4 front-left
    } else {
        m_motorXY << l, 0, 0, -l, -l, 0, 0, l; // M1 front, M2 right, M3 back, M4 left
    }
    m_spin << 1, -1, 1, -1;
}

Eigen::Matrix3d QuadrotorDynamics::rotation(const Eigen::Vector3d &euler)
{
    return (Eigen::AngleAxisd(euler.z(), Eigen::Vector3d::UnitZ())
        * Eigen::AngleAxisd(euler.y(), Eigen::Vector3d::UnitY())
        * Eigen::AngleAxisd(euler.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Matrix3d QuadrotorDynamics::eulerRateMatrix(const Eigen::Vector3d &euler)
{
    const double sr = std::sin(euler.x()), cr = std::cos(euler.x());
    const double tp = std::tan(euler.y()), cp = std::cos(euler.y());
    Eigen::Matrix3d w;
    w << 1, sr * tp, cr * tp, 0, cr, -sr, 0, sr / cp, cr / cp;
    return w;
}

Eigen::Vector4d QuadrotorDynamics::rotorThrusts(const Eigen::Vector4d &rotorSpeed,
    const Eigen::Vector4d &health) const
{
    Eigen::Vector4d thrust;
    for (int i = 0; i < 4; ++i)
        thrust[i] = health[i] * m_thrustMap.rotorThrust(rotorSpeed[i]);
    return thrust;
}

Wrench QuadrotorDynamics::wrench(const Eigen::Vector4d &rotorThrust) const
{
    // tau = sum r_i x (0, 0, F_i) + reaction torque -spin_i k F_i about z.
    Wrench w;
    w.thrust = rotorThrust.sum();
    w.torque.x() = m_motorXY.col(1).dot(rotorThrust);
    w.torque.y() = -m_motorXY.col(0).dot(rotorThrust);
    w.torque.z() = -m_p.torquePerThrust * m_spin.dot(rotorThrust);
    return w;
}

QuadrotorDynamics::Vector16 QuadrotorDynamics::derivative(const Vector16 &x, const ActuatorInput &input,
    const Eigen::Vector4d &targetRotorSpeed) const
{
    const Eigen::Vector3d velocity = x.segment<3>(3);
    const Eigen::Vector3d omega = x.segment<3>(9);
    const Eigen::Vector4d rotorSpeed = x.segment<4>(12);

    // One set of sines and cosines serves both R_WB = Rz Ry Rx and the W matrix (hot path).
    const double sr = std::sin(x[6]), cr = std::cos(x[6]);
    const double sp = std::sin(x[7]), cp = std::cos(x[7]);
    const double sy = std::sin(x[8]), cy = std::cos(x[8]);
    Eigen::Matrix3d r;
    r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, //
        -sp, cp * sr, cp * cr;
    Eigen::Matrix3d w;
    w << 1, sr * sp / cp, cr * sp / cp, 0, cr, -sr, 0, sr / cp, cr / cp;

    const Wrench wr = wrench(rotorThrusts(rotorSpeed, input.motorHealth));
    // Rotor drag in the body frame, proportional to the summed rotor speed (Förster eq. 4.2).
    const Eigen::Vector3d bodyVelocity = r.transpose() * velocity;
    const double speedSum = rotorSpeed.cwiseMax(0.0).sum();
    const Eigen::Vector3d drag = -speedSum
        * Eigen::Vector3d(m_p.dragXY * bodyVelocity.x(), m_p.dragXY * bodyVelocity.y(),
            m_p.dragZ * bodyVelocity.z());

    Vector16 dx;
    dx.segment<3>(0) = velocity;
    dx.segment<3>(3) = (r * (Eigen::Vector3d(0, 0, wr.thrust) + drag)) / m_p.mass
        - Eigen::Vector3d(0, 0, kStandardGravity);
    dx.segment<3>(6) = w * omega;
    dx.segment<3>(9) = m_inertiaInverse * (wr.torque - omega.cross(m_p.inertia * omega));
    dx.segment<4>(12) = (targetRotorSpeed - rotorSpeed) / m_p.motorTimeConstant;
    return dx;
}

void QuadrotorDynamics::step(VehicleState &state, const ActuatorInput &input, double dt) const
{
    Eigen::Vector4d target;
    for (int i = 0; i < 4; ++i)
        target[i] = m_thrustMap.steadyRotorSpeed(input.duty[i], input.supplyVoltage);
    Vector16 x;
    x << state.body.position, state.body.velocity, state.body.euler, state.body.bodyRate, state.rotorSpeed;
    const Vector16 k1 = derivative(x, input, target);
    const Vector16 k2 = derivative(x + 0.5 * dt * k1, input, target);
    const Vector16 k3 = derivative(x + 0.5 * dt * k2, input, target);
    const Vector16 k4 = derivative(x + dt * k3, input, target);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);

    state.body.position = x.segment<3>(0);
    state.body.velocity = x.segment<3>(3);
    state.body.euler = x.segment<3>(6);
    state.body.bodyRate = x.segment<3>(9);
    state.rotorSpeed = x.segment<4>(12).cwiseMax(0.0);
    state.body.euler.z() = std::remainder(state.body.euler.z(), 2.0 * M_PI);
    applyFloorContact(state, input);
}

void QuadrotorDynamics::applyFloorContact(VehicleState &state, const ActuatorInput &input) const
{
    RigidBodyState &body = state.body;
    if (body.position.z() > 0.0)
        return;
    // The floor takes the impact without bounce. While the rotors cannot lift the vehicle it rests
    // level, held by friction; once lift exceeds weight the contact force vanishes and it rises.
    body.position.z() = 0.0;
    body.velocity.z() = std::max(0.0, body.velocity.z());
    const double lift = rotorThrusts(state.rotorSpeed, input.motorHealth).sum();
    if (lift < m_p.mass * kStandardGravity) {
        body.velocity.setZero();
        body.euler.x() = 0.0;
        body.euler.y() = 0.0;
        body.bodyRate.setZero();
    }
}

} // namespace swarm::vehicle

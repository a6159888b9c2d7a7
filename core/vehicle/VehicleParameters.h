#pragma once

#include "util/Result.h"

#include <Eigen/Core>

#include <QString>

namespace swarm::vehicle {

/// Motor layout relative to the body axes (thesis §3, figure 3). Cross (x) is the Crazyflie 2.x
/// default: M1 front-right, M2 back-right, M3 back-left, M4 front-left. Plus (+): M1 front,
/// M2 right, M3 back, M4 left. In both, M1 and M3 spin counter-clockwise seen from above.
enum class MotorConfiguration { Plus, Cross };

/// Physical parameters of one quadrotor, SI units. Defaults are the Crazyflie 2.x set of
/// docs/simulation.md, Parameters (Förster 2015 maps and inertia; CF_MASS and ARM_LENGTH of
/// crazyflie-firmware src/platform/interface/platform_defaults_cf2.h).
struct VehicleParameters
{
    QString name = QStringLiteral("crazyflie-2.x");
    double mass = 0.029;     ///< kg, firmware CF_MASS (27 g bare + deck/markers)
    double armLength = 0.046; ///< m, centre to motor axis (92 mm motor-to-motor diagonal)
    /// Full inertia matrix in the body frame, kg m^2 (Förster 2015, off-diagonals included).
    Eigen::Matrix3d inertia = (Eigen::Matrix3d() << 16.571710e-6, 0.830806e-6, 0.718277e-6,
        0.830806e-6, 16.655602e-6, 1.800197e-6, 0.718277e-6, 1.800197e-6, 29.261652e-6)
                                  .finished();
    MotorConfiguration configuration = MotorConfiguration::Cross;

    /// Förster thrust per motor F(c) = a2 c^2 + a1 c + a0 [N], c the 16-bit duty command.
    double thrustA2 = 2.130295e-11;
    double thrustA1 = 1.032633e-6;
    double thrustA0 = 5.484560e-4;
    /// Förster rotor speed omega(c) = b1 c + b0 [rad/s].
    double speedB1 = 0.04076521;
    double speedB0 = 380.8359;
    /// Yaw reaction torque per newton of rotor thrust [m] (Förster 0.005964552; offset dropped so a
    /// stopped rotor makes no torque).
    double torquePerThrust = 0.005964552;
    /// Motor supply voltage at which Förster's raw maps hold [V]. An assumption (the thesis body is
    /// not readable): 3.5 V makes Förster and the firmware's 2015 voltage model agree at hover
    /// within 1.5 % (docs/simulation.md).
    double mapVoltage = 3.5;
    /// First-order rotor-speed lag [s] (brushed motors: RotorPy's Crazyflie uses 72 ms,
    /// rotorpy/vehicles/crazyflie_params.py).
    double motorTimeConstant = 0.05;
    /// Rotor drag, body frame: F = -K (sum of rotor speeds) v_body [kg/rad] (Förster eq. 4.2).
    double dragXY = 9.1785e-7;
    double dragZ = 10.311e-7;

    /// 1S LiPo: capacity [Ah], internal resistance [ohm], electronics current [A], and the
    /// coefficient of the momentum-theory load model I = idle + k sum(F_i^1.5) [A/N^1.5], fitted so
    /// a 29 g Crazyflie hovers about 7 minutes (Bitcraze's Crazyflie 2.1 flight time); it puts the
    /// 2015 full-power point at 5.6 A against 4.4 A measured on a sagging bench supply.
    double batteryCapacity = 0.250;
    double batteryResistance = 0.20;
    double batteryIdleCurrent = 0.10;
    double batteryLoadCoefficient = 25.5;

    /// The platform's firmware build requires an explicit arming request before the motors may
    /// run (CONFIG_MOTORS_REQUIRE_ARMING, set in crazyflie-firmware configs/cf21bl_defconfig for
    /// the Crazyflie 2.1 Brushless); otherwise the supervisor auto-arms (AUTO_ARMING in
    /// supervisor.c). Only firmware with the supervisor (2023.06+) knows arming.
    bool armingRequired = false;
    /// Motor command the armed motors idle at (powerDist.idleThrust, Kconfig
    /// MOTORS_DEFAULT_IDLE_THRUST, default 7000 when arming is required); the firmware forces it to
    /// 0 without armingRequired (power_distribution_quadrotor.c). 0..15000.
    double idleThrust = 0.0;

    /// Loads a parameter set from JSON (docs/simulation.md lists the fields). Every field is
    /// optional and falls back to the default above; a present field with the wrong type or an
    /// impossible value is an error naming the file and field.
    static Result<VehicleParameters> fromJsonFile(const QString &path);
    static Result<VehicleParameters> fromJson(const QByteArray &json, const QString &source);

    /// Checks physical plausibility (positive mass, positive-definite inertia, ...).
    Status validate(const QString &source) const;
};

} // namespace swarm::vehicle

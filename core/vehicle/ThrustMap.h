#pragma once

#include "vehicle/FirmwareVersion.h"
#include "vehicle/VehicleParameters.h"

#include <cstdint>

namespace swarm::vehicle {

/// Maps between the 16-bit motor command, PWM duty, rotor speed and rotor thrust, for one
/// parameter set and firmware version. The physical side is Förster's fit (J. Förster,
/// "System Identification of the Crazyflie 2.0 Nano Quadrocopter", ETH Zurich, 2015) scaled by
/// supply voltage; the firmware side is what the command means to the firmware's battery
/// compensation (crazyflie-firmware src/drivers/src/motors.c: total thrust c/65536 x 60 g up to
/// 2025.0x, per-motor c/65535 x THRUST_MAX from 2025.09).
///
/// The thesis formula F_i = m (0.409e-3 p^2 + 140.5e-6 p - 0.099) (§6.1) has a unit error: its
/// linear coefficient is 140.5e-3 and its factor is g/1000/4, not m (checked against the 2015
/// table of crazyflie-firmware docs/functional-areas/pwm-to-thrust.md; docs/simulation.md, Thrust
/// maps). SwarmStation uses Förster's per-motor map instead; bitcrazeThrust2015() gives the
/// corrected thesis formula for comparison.
class ThrustMap
{
public:
    ThrustMap(const VehicleParameters &parameters, FirmwareVersion version);

    // Physical motor.
    /// Rotor thrust at a rotor speed [N]; Förster's quadratic in the equivalent command above the
    /// speed offset, a quadratic fade to zero below it.
    double rotorThrust(double rotorSpeed) const;
    /// Steady-state rotor speed for a PWM duty in [0, 1] at a motor supply voltage [rad/s].
    double steadyRotorSpeed(double duty, double supplyVoltage) const;
    /// Inverse of the physical map: the duty that makes a thrust at a supply voltage, in [0, 1].
    double dutyForThrust(double thrust, double supplyVoltage) const;

    // Firmware meaning of the command.
    /// Thrust per motor [N] that a motor command asks for (for RawDuty: at the map voltage).
    double thrustForCommand(double command) const;
    /// Inverse: the motor command that asks for a per-motor thrust, clamped to 0..65535. The
    /// ground side uses it to turn the controller's collective thrust into the RPYT thrust field.
    double commandForThrust(double thrustPerMotor) const;
    /// What the ground side must send for the thrust that `command` asks for at the map voltage
    /// when the motors run at `supplyVoltage` [V]: firmware that passes the command to the motors
    /// as a raw duty (before battery compensation, 2017 firmware) makes more thrust on a fuller
    /// cell, so the command is scaled back; other firmware compensates on board and gets
    /// `command` unchanged, as does an unknown (non-finite) voltage.
    double commandAtSupply(double command, double supplyVoltage) const;
    /// The firmware output stage: battery compensation of a motor command into a duty, given the
    /// firmware's filtered battery voltage, quantised to the 8-bit timer (motors.h
    /// MOTORS_PWM_BITS 8).
    double dutyForCommand(std::uint16_t command, double filteredBatteryVoltage) const;

    /// Corrected thesis / Bitcraze 2015 per-motor thrust [N] for an 8-bit duty p in [0, 255].
    static double bitcrazeThrust2015(double p);

    FirmwareVersion version() const { return m_version; }

private:
    double foersterThrust(double command) const;
    double foersterCommandForThrust(double thrust) const;

    VehicleParameters m_p;
    FirmwareVersion m_version;
    FirmwareTraits m_traits;
};

} // namespace swarm::vehicle

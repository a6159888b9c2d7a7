#pragma once

#include "vehicle/VehicleParameters.h"

namespace swarm::vehicle {

/// The ground's fuel gauge for a Crazyflie's 1S LiPo: the battery model of docs/simulation.md
/// ("Vehicle model", Battery) run backwards. A voltage measured under a known load gives the
/// open-circuit voltage (V + R I), the LiPo curve gives the state of charge, and coulomb
/// counting at the hover current gives the flight time until the loaded voltage falls to the
/// mission's landing threshold (safety.lowBatteryVoltage).
///
/// The load is not measured on a Crazyflie, so the gauge assumes the one the drone flies at:
/// its weight shared by four rotors while airborne (momentum theory, P ~ F^1.5), the
/// electronics' idle draw on the ground.
class BatteryGauge
{
public:
    explicit BatteryGauge(const VehicleParameters &parameters = {});

    /// A [A] drawn hovering: idle draw + k 4 (m g / 4)^1.5.
    double hoverCurrent() const { return m_hoverCurrent; }
    /// A [A] drawn on the ground with the motors off.
    double idleCurrent() const { return m_parameters.batteryIdleCurrent; }

    /// State of charge [0, 1] of a battery that reads `voltage` [V] while `current` [A] flows.
    double stateOfCharge(double voltage, double current) const;
    /// The same under the load of a drone that is (airborne) or is not flying.
    double stateOfCharge(double voltage, bool airborne) const;
    /// The charge at which a hovering drone's voltage reads `landVoltage` (the low-battery rule
    /// lands it there).
    double chargeAtLoadedVoltage(double landVoltage) const;
    /// The charge at which a drone on the ground reads `restVoltage` (the pre-flight check lets
    /// no drone take off below it).
    double chargeAtRestVoltage(double restVoltage) const;
    /// s of hovering from `charge` until the voltage under hover load reads `landVoltage`; 0 when
    /// it is there already.
    double hoverTimeLeft(double charge, double landVoltage) const;

private:
    VehicleParameters m_parameters;
    double m_hoverCurrent;
};

} // namespace swarm::vehicle

#pragma once

#include "vehicle/VehicleParameters.h"

namespace swarm::vehicle {

/// A 1S LiPo: open-circuit voltage from the state of charge (the firmware's LiPo curve,
/// pm_stm32f4.c: 3.00 V = 0 %, 3.78 V = 10 %, 3.92 V = 50 %, 4.10 V = 90 %, 4.20 V full), a
/// series resistance that makes the voltage sag under load, and coulomb counting.
class Battery
{
public:
    explicit Battery(const VehicleParameters &parameters, double stateOfCharge = 1.0);

    /// Draws current [A] for dt [s].
    void discharge(double current, double dt);
    /// Fault injection: the cell suddenly loses this fraction of its remaining charge.
    void dropCharge(double fraction);

    /// Supply current for the given rotor thrusts (momentum theory, P ~ F^1.5).
    double loadCurrent(double sumThrustPow15) const;
    double openCircuitVoltage() const;
    double terminalVoltage(double current) const;
    double stateOfCharge() const { return m_stateOfCharge; }
    /// Inverse of the LiPo curve: the charge [0, 1] the firmware infers from a voltage
    /// (pm.batteryLevel).
    static double chargeForVoltage(double voltage);

private:
    double m_capacityCoulomb;
    double m_resistance;
    double m_idleCurrent;
    double m_loadCoefficient;
    double m_stateOfCharge;
};

} // namespace swarm::vehicle

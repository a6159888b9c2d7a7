#include "vehicle/BatteryGauge.h"

#include "vehicle/Battery.h"
#include "vehicle/StandardGravity.h"

#include <algorithm>
#include <cmath>

namespace swarm::vehicle {

namespace {

/// Battery::loadCurrent of a hovering drone: each of the four rotors carries a quarter of
/// the weight (docs/simulation.md, batteryLoadCoefficient: P ~ F^1.5).
double hoverLoad(const VehicleParameters &p)
{
    const double perRotor = p.mass * kStandardGravity / 4.0;
    return Battery(p).loadCurrent(4.0 * perRotor * std::sqrt(perRotor));
}

} // namespace

BatteryGauge::BatteryGauge(const VehicleParameters &parameters) : m_parameters(parameters), m_hoverCurrent(hoverLoad(parameters)) {}

double BatteryGauge::stateOfCharge(double voltage, double current) const
{
    // Battery::terminalVoltage is V = OCV(charge) - R I: the open-circuit voltage is what the
    // measured one would be without the sag.
    return Battery::chargeForVoltage(voltage + m_parameters.batteryResistance * current);
}

double BatteryGauge::stateOfCharge(double voltage, bool airborne) const
{
    return stateOfCharge(voltage, airborne ? m_hoverCurrent : idleCurrent());
}

double BatteryGauge::chargeAtLoadedVoltage(double landVoltage) const
{
    return stateOfCharge(landVoltage, m_hoverCurrent);
}

double BatteryGauge::chargeAtRestVoltage(double restVoltage) const
{
    return stateOfCharge(restVoltage, idleCurrent());
}

double BatteryGauge::hoverTimeLeft(double charge, double landVoltage) const
{
    // Battery::discharge counts coulombs: charge falls by I dt / capacity.
    const double usable = std::max(0.0, charge - chargeAtLoadedVoltage(landVoltage));
    return usable * m_parameters.batteryCapacity * 3600.0 / m_hoverCurrent;
}

} // namespace swarm::vehicle

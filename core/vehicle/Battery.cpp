#include "vehicle/Battery.h"

#include <algorithm>
#include <array>

namespace swarm::vehicle {

namespace {
struct CurvePoint
{
    double charge;
    double voltage;
};
constexpr std::array<CurvePoint, 5> kLipoCurve{{{0.0, 3.00}, {0.10, 3.78}, {0.50, 3.92}, {0.90, 4.10}, {1.0, 4.20}}};
} // namespace

Battery::Battery(const VehicleParameters &parameters, double stateOfCharge)
    : m_capacityCoulomb(parameters.batteryCapacity * 3600.0), m_resistance(parameters.batteryResistance),
      m_idleCurrent(parameters.batteryIdleCurrent), m_loadCoefficient(parameters.batteryLoadCoefficient),
      m_stateOfCharge(std::clamp(stateOfCharge, 0.0, 1.0))
{
}

void Battery::discharge(double current, double dt)
{
    m_stateOfCharge = std::max(0.0, m_stateOfCharge - current * dt / m_capacityCoulomb);
}

void Battery::dropCharge(double fraction)
{
    m_stateOfCharge *= 1.0 - std::clamp(fraction, 0.0, 1.0);
}

double Battery::loadCurrent(double sumThrustPow15) const
{
    return m_idleCurrent + m_loadCoefficient * sumThrustPow15;
}

double Battery::openCircuitVoltage() const
{
    for (std::size_t i = 1; i < kLipoCurve.size(); ++i) {
        if (m_stateOfCharge <= kLipoCurve[i].charge) {
            const CurvePoint &a = kLipoCurve[i - 1], &b = kLipoCurve[i];
            return a.voltage + (b.voltage - a.voltage) * (m_stateOfCharge - a.charge) / (b.charge - a.charge);
        }
    }
    return kLipoCurve.back().voltage;
}

double Battery::chargeForVoltage(double voltage)
{
    if (voltage <= kLipoCurve.front().voltage)
        return 0.0;
    for (std::size_t i = 1; i < kLipoCurve.size(); ++i) {
        if (voltage <= kLipoCurve[i].voltage) {
            const CurvePoint &a = kLipoCurve[i - 1], &b = kLipoCurve[i];
            return a.charge + (b.charge - a.charge) * (voltage - a.voltage) / (b.voltage - a.voltage);
        }
    }
    return 1.0;
}

double Battery::terminalVoltage(double current) const
{
    return std::max(0.0, openCircuitVoltage() - m_resistance * current);
}

} // namespace swarm::vehicle

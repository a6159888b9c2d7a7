#include "main/BatteryHealth.h"

#include <cmath>

namespace swarm::ui {

QString BatteryReading::text() const
{
    const QString left = timeLeft < 60.0 ? QStringLiteral("%1 s").arg(timeLeft, 0, 'f', 0)
                                         : QStringLiteral("%1 min").arg(std::floor(timeLeft / 60.0), 0, 'f', 0);
    return QStringLiteral("%1 % · %2").arg(charge * 100.0, 0, 'f', 0).arg(left);
}

QString BatteryReading::details() const
{
    const QString load = underLoad ? QStringLiteral("under hover load") : QStringLiteral("at rest");
    QString meaning;
    switch (level) {
    case Level::Critical: meaning = QStringLiteral("at the mission's landing threshold: the low-battery rule lands it"); break;
    case Level::Warning: meaning = QStringLiteral("below the charge the pre-flight check needs for another take-off"); break;
    case Level::Ok: break;
    }
    return QStringLiteral("%1 V %2: %3 % charged, about %4 s of hovering left%5")
        .arg(voltage, 0, 'f', 2)
        .arg(load)
        .arg(charge * 100.0, 0, 'f', 0)
        .arg(timeLeft, 0, 'f', 0)
        .arg(meaning.isEmpty() ? QString() : QStringLiteral("; ") + meaning);
}

void BatteryHealth::setMission(const mission::Mission &mission)
{
    m_gauges.clear();
    for (const mission::DroneEntry &d : mission.drones)
        m_gauges.emplace_back(d.vehicleParameters);
    m_landVoltage = mission.safety.lowBatteryVoltage;
    m_restVoltage = mission.preflight.minRestVoltage;
}

std::optional<BatteryReading> BatteryHealth::read(std::size_t drone, const engine::DroneTelemetry &telemetry, engine::FlightState state) const
{
    if (drone >= m_gauges.size() || !std::isfinite(telemetry.batteryVoltage) || telemetry.batteryVoltage <= 0.0)
        return std::nullopt;
    const vehicle::BatteryGauge &gauge = m_gauges[drone];
    BatteryReading r;
    r.voltage = telemetry.batteryVoltage;
    r.underLoad = engine::isAirborne(state);
    r.charge = gauge.stateOfCharge(r.voltage, r.underLoad);
    r.timeLeft = gauge.hoverTimeLeft(r.charge, m_landVoltage);
    if (r.charge <= gauge.chargeAtLoadedVoltage(m_landVoltage))
        r.level = BatteryReading::Level::Critical;
    else if (r.charge < gauge.chargeAtRestVoltage(m_restVoltage))
        r.level = BatteryReading::Level::Warning;
    return r;
}

QColor BatteryHealth::colour(BatteryReading::Level level)
{
    switch (level) {
    case BatteryReading::Level::Critical: return QColor(0xef, 0x9a, 0x9a); // the swarm table's critical red
    case BatteryReading::Level::Warning: return QColor(0xff, 0xcc, 0x80);  // and its warning orange
    case BatteryReading::Level::Ok: return {};
    }
    return {};
}

} // namespace swarm::ui

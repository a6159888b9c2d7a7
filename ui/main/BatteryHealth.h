#pragma once

#include "engine/EngineObserver.h"
#include "mission/Mission.h"
#include "vehicle/BatteryGauge.h"

#include <QColor>
#include <QString>

#include <optional>
#include <vector>

namespace swarm::ui {

/// How full a drone's battery is, as the swarm table and the connection strip show it.
struct BatteryReading
{
    enum class Level { Ok, Warning, Critical };

    double voltage = 0.0;  ///< V, pm.vbat as measured
    double charge = 0.0;   ///< state of charge [0, 1]
    double timeLeft = 0.0; ///< s of hovering until the mission's landing threshold
    bool underLoad = false; ///< measured while flying (hover load assumed), else at rest
    Level level = Level::Ok;

    QString text() const;    ///< "72 % · 4 min"
    QString details() const; ///< the voltage, the load it was read under, what the level means
};

/// The mission's battery limits applied to each drone's gauge (vehicle::BatteryGauge): warning
/// below the charge the pre-flight check needs for another take-off (preflight.minRestVoltage,
/// at rest), critical at the charge where the low-battery rule lands the drone
/// (safety.lowBatteryVoltage, under hover load). No thresholds of its own.
class BatteryHealth
{
public:
    void setMission(const mission::Mission &mission);

    /// None until the drone's log block streams a voltage.
    std::optional<BatteryReading> read(std::size_t drone, const engine::DroneTelemetry &telemetry, engine::FlightState state) const;

    static QColor colour(BatteryReading::Level level); ///< invalid for Ok

private:
    std::vector<vehicle::BatteryGauge> m_gauges;
    double m_landVoltage = engine::SafetySettings{}.lowBatteryVoltage;
    double m_restVoltage = engine::PreflightSettings{}.minRestVoltage;
};

} // namespace swarm::ui

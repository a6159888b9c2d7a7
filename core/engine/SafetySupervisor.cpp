#include "engine/SafetySupervisor.h"

#include <cmath>

namespace swarm::engine {

const char *toString(SafetyResponse response)
{
    switch (response) {
    case SafetyResponse::Land: return "land";
    case SafetyResponse::LandAll: return "land_all";
    case SafetyResponse::Stop: return "stop";
    case SafetyResponse::StopAll: return "stop_all";
    }
    return "unknown";
}

const char *toString(MocapRecovery recovery)
{
    switch (recovery) {
    case MocapRecovery::Rejoin: return "rejoin";
    case MocapRecovery::Land: return "land";
    }
    return "unknown";
}

const char *toString(LeaderLoss loss)
{
    switch (loss) {
    case LeaderLoss::Promote: return "promote";
    case LeaderLoss::Land: return "land";
    }
    return "unknown";
}

const char *eventKind(SafetyRule rule)
{
    switch (rule) {
    case SafetyRule::MocapLost: return "safety.mocap_lost";
    case SafetyRule::Geofence: return "safety.geofence";
    case SafetyRule::GeofenceHard: return "safety.geofence_hard";
    case SafetyRule::LowBattery: return "safety.low_battery";
    case SafetyRule::ControllerFailure: return "safety.controller_failure";
    case SafetyRule::RadioLost: return "safety.radio_lost";
    case SafetyRule::MinDistance: return "safety.min_distance";
    }
    return "safety.unknown";
}

SafetySupervisor::SafetySupervisor(const SafetySettings &settings, std::size_t droneCount)
    : m_settings(settings), m_latches(droneCount), m_tooClose(droneCount * droneCount, 0)
{
}

void SafetySupervisor::evaluate(double t, const std::vector<DroneSafetyInput> &drones, int consecutiveRejections,
    std::vector<SafetyAction> &out)
{
    for (std::size_t i = 0; i < drones.size(); ++i)
        checkDrone(t, static_cast<int>(i), drones[i], out);
    if (m_settings.minDistanceEnabled)
        checkDistances(drones, out);
    if (m_settings.controllerFailureEnabled) {
        const bool failing = consecutiveRejections >= m_settings.maxConsecutiveRejections;
        if (failing && !m_controllerLatched) {
            out.push_back({SafetyRule::ControllerFailure, SafetyResponse::LandAll, -1,
                QStringLiteral("%1 consecutive controller steps rejected (limit %2); the hover fallback "
                               "flew them, now landing")
                    .arg(consecutiveRejections)
                    .arg(m_settings.maxConsecutiveRejections)});
        }
        m_controllerLatched = failing;
    }
}

void SafetySupervisor::checkDrone(double t, int index, const DroneSafetyInput &d, std::vector<SafetyAction> &out)
{
    Latch &latch = m_latches[static_cast<std::size_t>(index)];
    if (!isAirborne(d.state)) {
        // Re-arm on the ground; Lost and Emergency drones are past every response.
        latch = Latch{};
        return;
    }
    const SafetySettings &s = m_settings;
    if (s.radioLossEnabled && d.ackAge > s.radioTimeout) {
        if (!latch.radio) {
            out.push_back({SafetyRule::RadioLost, SafetyResponse::Stop, index,
                QStringLiteral("no ack for %1 s (limit %2 s); the firmware watchdog stops the motors")
                    .arg(d.ackAge, 0, 'f', 2)
                    .arg(s.radioTimeout)});
        }
        latch.radio = true;
        return; // nothing else can reach the drone
    }
    latch.radio = false;
    if (s.mocapLossEnabled && d.mocapAge > s.mocapTimeout) {
        if (!latch.mocap) {
            out.push_back({SafetyRule::MocapLost, SafetyResponse::Land, index,
                QStringLiteral("no tracked pose for %1 s (limit %2 s); descending blind")
                    .arg(d.mocapAge, 0, 'f', 2)
                    .arg(s.mocapTimeout)});
        }
        latch.mocap = true;
        return; // the position is stale: the geofence and distances cannot judge it
    }
    latch.mocap = false;
    if (s.geofenceEnabled) {
        Eigen::AlignedBox3d hard = s.geofence;
        hard.min().array() -= s.geofenceHardMargin;
        hard.max().array() += s.geofenceHardMargin;
        const auto where = [&] {
            return QStringLiteral("at (%1, %2, %3) m").arg(d.position.x(), 0, 'f', 2).arg(d.position.y(), 0, 'f', 2).arg(d.position.z(), 0, 'f', 2);
        };
        if (!hard.contains(d.position)) {
            if (!latch.hard)
                out.push_back({SafetyRule::GeofenceHard, SafetyResponse::Stop, index,
                    QStringLiteral("%1, more than %2 m outside the geofence; motors stopped").arg(where()).arg(s.geofenceHardMargin)});
            latch.hard = true;
        } else if (const Eigen::Vector3d ahead = d.position + s.geofenceLookahead * d.velocity; !s.geofence.contains(ahead)) {
            if (!latch.geofence && d.state != FlightState::Landing) {
                const QString what = s.geofence.contains(d.position)
                    ? QStringLiteral("heading out of the geofence at %1 m/s (outside in %2 s)").arg(d.velocity.norm(), 0, 'f', 2).arg(s.geofenceLookahead)
                    : QStringLiteral("outside the geofence");
                out.push_back({SafetyRule::Geofence, SafetyResponse::Land, index, QStringLiteral("%1, %2; landing").arg(where(), what)});
            }
            latch.geofence = true;
        } else {
            latch.geofence = latch.hard = false;
        }
    }
    if (s.lowBatteryEnabled && (d.batteryUnreadable || !std::isnan(d.batteryVoltage))) {
        if (!d.batteryUnreadable && d.batteryVoltage >= s.lowBatteryVoltage) {
            latch.lowSince = -1.0;
        } else if (latch.lowSince < 0.0) {
            latch.lowSince = t;
        } else if (t - latch.lowSince >= s.lowBatteryHoldTime && !latch.battery && d.state != FlightState::Landing) {
            const QString voltage = d.batteryUnreadable ? QStringLiteral("battery voltage unreadable, taken as below %1 V").arg(s.lowBatteryVoltage)
                                                        : QStringLiteral("battery %1 V below %2 V").arg(d.batteryVoltage, 0, 'f', 2).arg(s.lowBatteryVoltage);
            out.push_back({SafetyRule::LowBattery, SafetyResponse::Land, index,
                QStringLiteral("%1 for %2 s; landing, the formation re-assigns its slots").arg(voltage).arg(s.lowBatteryHoldTime)});
            latch.battery = true;
        }
    }
}

void SafetySupervisor::checkDistances(const std::vector<DroneSafetyInput> &drones, std::vector<SafetyAction> &out)
{
    const std::size_t n = drones.size();
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            char &latched = m_tooClose[i * n + j];
            const bool tracked = drones[i].mocapAge <= m_settings.mocapTimeout && drones[j].mocapAge <= m_settings.mocapTimeout;
            const bool flying = isAirborne(drones[i].state) && isAirborne(drones[j].state);
            const double distance = (drones[i].position - drones[j].position).norm();
            const bool tooClose = flying && tracked && distance < m_settings.minDistance;
            if (tooClose && !latched) {
                const QString reason = QStringLiteral("drones %1 and %2 are %3 m apart (minimum %4 m); %5")
                                           .arg(i).arg(j).arg(distance, 0, 'f', 3).arg(m_settings.minDistance)
                                           .arg(QLatin1String(toString(m_settings.minDistanceResponse)));
                out.push_back({SafetyRule::MinDistance, m_settings.minDistanceResponse, static_cast<int>(i), reason});
                out.push_back({SafetyRule::MinDistance, m_settings.minDistanceResponse, static_cast<int>(j), reason});
            }
            latched = tooClose ? 1 : 0;
        }
    }
}

} // namespace swarm::engine

#include "engine/PreflightCheck.h"

#include <QStringList>

#include <cmath>

namespace swarm::engine {

bool PreflightReport::passed() const
{
    for (const PreflightItem &i : items) {
        if (!i.passed)
            return false;
    }
    return !items.empty();
}

QString PreflightReport::failures() const
{
    QStringList out;
    for (const PreflightItem &i : items) {
        if (!i.passed)
            out << i.check + QStringLiteral(": ") + i.detail;
    }
    return out.join(QStringLiteral("; "));
}

QString PreflightReport::summary() const
{
    QStringList out;
    for (const PreflightItem &i : items)
        out << QStringLiteral("%1 %2 (%3)").arg(i.check, i.passed ? QStringLiteral("ok") : QStringLiteral("FAILED"), i.detail);
    return out.join(QStringLiteral("; "));
}

namespace {

using radio::SupervisorFlag;

// Firmware that does not report a flag (older releases, or no supervisor.info at all) is not held
// on the ground for it: it has no such state to be in (docs/engine.md, "The firmware supervisor").
bool supervisorAllowsFlight(const radio::SupervisorInfo &s)
{
    if (s.isSet(SupervisorFlag::Locked) || s.isSet(SupervisorFlag::Tumbled) || s.isSet(SupervisorFlag::Crashed))
        return false;
    const bool needsArming = s.flag(SupervisorFlag::AutoArm) == false && !s.isSet(SupervisorFlag::Armed);
    return !needsArming || s.flag(SupervisorFlag::CanBeArmed) != false;
}

QString supervisorDetail(const radio::SupervisorInfo &s)
{
    if (s.knownBits() == 0)
        return QStringLiteral("supervisor.info not reported by this firmware");
    QString text = s.summaryText();
    if (s.flag(SupervisorFlag::AutoArm) == false && !s.isSet(SupervisorFlag::Armed))
        text += s.flag(SupervisorFlag::CanBeArmed) != false ? QStringLiteral(", can be armed (its firmware needs an arm)")
                                                            : QStringLiteral(", cannot be armed: its own pre-flight checks have not passed");
    return text + QStringLiteral(" (supervisor.info 0x%1)").arg(s.value(), 4, 16, QLatin1Char('0'));
}

} // namespace

PreflightCheck::PreflightCheck(const PreflightSettings &settings, const SafetySettings &safety)
    : m_settings(settings), m_safety(safety)
{
}

PreflightReport PreflightCheck::check(const PreflightInput &in) const
{
    const PreflightSettings &s = m_settings;
    PreflightReport r;
    const auto add = [&r](const char *check, bool passed, QString detail) {
        r.items.push_back({QLatin1String(check), passed, std::move(detail)});
    };
    if (in.lostInARow >= kMaxLostInARow)
        add("radio", false, QStringLiteral("the last %1 packets unacked: the link is down; firmware %2").arg(in.lostInARow).arg(in.firmware));
    else
        add("radio", in.ackRate >= s.minAckRate,
            QStringLiteral("%1 % of packets acked, at least %2 %; firmware %3")
                .arg(100.0 * in.ackRate, 0, 'f', 0).arg(100.0 * s.minAckRate, 0, 'f', 0).arg(in.firmware));
    add("supervisor", supervisorAllowsFlight(in.supervisor), supervisorDetail(in.supervisor));
    if (std::isnan(in.batteryVoltage))
        add("battery", false, QStringLiteral("pm.vbat unknown or unreadable"));
    else
        add("battery", in.batteryVoltage >= s.minRestVoltage,
            QStringLiteral("%1 V at rest, at least %2 V").arg(in.batteryVoltage, 0, 'f', 2).arg(s.minRestVoltage, 0, 'f', 2));
    const bool tracked = in.mocapAge <= m_safety.mocapTimeout;
    if (!tracked) {
        add("tracking", false, std::isinf(in.mocapAge) ? QStringLiteral("rigid body never streamed")
                                                      : QStringLiteral("no pose for %1 s").arg(in.mocapAge, 0, 'f', 2));
    } else if (in.spreadWindow < kCoveredShare * s.steadyWindow) {
        add("tracking", false, QStringLiteral("tracked for %1 s only, %2 s needed to judge the pose steady").arg(in.spreadWindow, 0, 'f', 2).arg(s.steadyWindow));
    } else {
        add("tracking", in.positionSpread <= s.maxPositionSpread,
            QStringLiteral("pose moved %1 mm at rest over %2 s, at most %3 mm")
                .arg(1000.0 * in.positionSpread, 0, 'f', 1).arg(s.steadyWindow).arg(1000.0 * s.maxPositionSpread, 0, 'f', 0));
    }
    if (tracked) {
        const double error = std::abs(std::remainder(in.yaw - in.expectedYaw, 2.0 * M_PI));
        constexpr double kDeg = 180.0 / M_PI;
        add("yaw", error <= s.maxYawError + 1e-9,
            QStringLiteral("%1 deg tracked, the mission expects %2 deg, at most %3 deg apart")
                .arg(in.yaw * kDeg, 0, 'f', 0).arg(in.expectedYaw * kDeg, 0, 'f', 0).arg(s.maxYawError * kDeg, 0, 'f', 0));
    }
    if (m_safety.geofenceEnabled) {
        add("geofence", tracked && m_safety.geofence.contains(in.position),
            QStringLiteral("at (%1, %2, %3) m").arg(in.position.x(), 0, 'f', 2).arg(in.position.y(), 0, 'f', 2).arg(in.position.z(), 0, 'f', 2));
    }
    if (m_safety.minDistanceEnabled) {
        add("spacing", in.nearestDrone >= m_safety.minDistance,
            std::isinf(in.nearestDrone) ? QStringLiteral("no other drone")
                                        : QStringLiteral("%1 m to the nearest drone, at least %2 m").arg(in.nearestDrone, 0, 'f', 2).arg(m_safety.minDistance));
    }
    if (in.exchangeTime > 0.0) {
        const double busy = in.dongleDrones * in.exchangeTime;
        add("radio budget", busy <= s.maxRadioLoad * in.controlPeriod + 1e-12,
            QStringLiteral("%1 drones on dongle %2 x %3 ms = %4 ms of the %5 ms period, at most %6 %")
                .arg(in.dongleDrones).arg(in.dongle).arg(1000.0 * in.exchangeTime, 0, 'f', 2).arg(1000.0 * busy, 0, 'f', 1)
                .arg(1000.0 * in.controlPeriod, 0, 'f', 0).arg(100.0 * s.maxRadioLoad, 0, 'f', 0));
    } else {
        add("radio budget", false, QStringLiteral("no exchange on dongle %1 measured yet").arg(in.dongle));
    }
    return r;
}

} // namespace swarm::engine

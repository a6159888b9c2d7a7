#include "PreflightChecklist.h"

#include "FlightReport.h"

#include <QJsonObject>
#include <QStringList>

#include <algorithm>

namespace swarm::cli {

namespace {

bool allPassed(const std::vector<engine::PreflightItem> &lines)
{
    return std::all_of(lines.begin(), lines.end(), [](const engine::PreflightItem &i) { return i.passed; });
}

QString droneLabel(const mission::Mission &mission, std::size_t i)
{
    const QString uri = i < mission.drones.size() ? mission.drones[i].uri.toString() : QString();
    return uri.isEmpty() ? droneName(mission, i) : QStringLiteral("%1 (%2)").arg(droneName(mission, i), uri);
}

} // namespace

std::vector<engine::PreflightItem> checklistLines(const session::DroneCheck &check)
{
    const bool connected = check.state == engine::FlightState::Ready || check.state == engine::FlightState::Landed;
    std::vector<engine::PreflightItem> lines{{QStringLiteral("connected"), connected,
        connected ? QStringLiteral("%1").arg(QLatin1String(engine::toString(check.state)))
                  : QStringLiteral("drone is %1, expected ready (the connect failed or timed out)").arg(QLatin1String(engine::toString(check.state)))}};
    lines.insert(lines.end(), check.report.items.begin(), check.report.items.end());
    return lines;
}

engine::DroneSelection clearedDrones(const std::vector<session::DroneCheck> &checks)
{
    engine::DroneSelection cleared;
    for (std::size_t i = 0; i < checks.size(); ++i) {
        if (allPassed(checklistLines(checks[i])))
            cleared.push_back(static_cast<int>(i));
    }
    return cleared;
}

void printChecklist(QTextStream &out, const mission::Mission &mission, const std::vector<session::DroneCheck> &checks)
{
    out << "Pre-flight checklist:\n";
    for (std::size_t i = 0; i < checks.size(); ++i) {
        const std::vector<engine::PreflightItem> lines = checklistLines(checks[i]);
        out << QStringLiteral("  %1: %2\n").arg(droneLabel(mission, i), allPassed(lines) ? QStringLiteral("passed") : QStringLiteral("FAILED"));
        for (const engine::PreflightItem &item : lines)
            out << QStringLiteral("    %1 %2 %3\n").arg(item.check, -13).arg(item.passed ? QStringLiteral("ok") : QStringLiteral("FAILED"), -7).arg(item.detail);
    }
    out.flush();
}

QString checklistFailures(const mission::Mission &mission, const std::vector<session::DroneCheck> &checks)
{
    QStringList failures;
    for (std::size_t i = 0; i < checks.size(); ++i) {
        QStringList failed;
        for (const engine::PreflightItem &item : checklistLines(checks[i])) {
            if (!item.passed)
                failed << item.check + QStringLiteral(": ") + item.detail;
        }
        if (!failed.isEmpty())
            failures << QStringLiteral("%1: %2").arg(droneLabel(mission, i), failed.join(QStringLiteral(", ")));
    }
    return failures.join(QStringLiteral("; "));
}

QJsonArray checklistJson(const mission::Mission &mission, const std::vector<session::DroneCheck> &checks)
{
    QJsonArray drones;
    for (std::size_t i = 0; i < checks.size(); ++i) {
        const std::vector<engine::PreflightItem> lines = checklistLines(checks[i]);
        QJsonArray items;
        for (const engine::PreflightItem &item : lines)
            items.append(QJsonObject{{QStringLiteral("check"), item.check}, {QStringLiteral("passed"), item.passed},
                                     {QStringLiteral("detail"), item.detail}});
        drones.append(QJsonObject{
            {QStringLiteral("drone"), droneName(mission, i)},
            {QStringLiteral("uri"), i < mission.drones.size() ? mission.drones[i].uri.toString() : QString()},
            {QStringLiteral("state"), QLatin1String(engine::toString(checks[i].state))},
            {QStringLiteral("passed"), allPassed(lines)},
            {QStringLiteral("items"), items},
        });
    }
    return drones;
}

} // namespace swarm::cli

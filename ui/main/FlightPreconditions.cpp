#include "main/FlightPreconditions.h"

#include "main/FlightStateStyle.h"

#include <map>

namespace swarm::ui {

namespace {

using S = engine::FlightState;

bool canConnect(S s) { return engine::isCommandTransition(s, S::Connecting); }
bool hovering(S s) { return s == S::Hovering; }
bool inFormation(S s) { return s == S::InFormation; }

const QString kStopped = QStringLiteral("The simulation is stopped: Run > Restart simulation starts a new one.");

} // namespace

FlightPreconditions::FlightPreconditions(const engine::EngineSnapshot &snapshot, std::vector<bool> enabled,
    QStringList names, bool running)
    : m_snapshot(snapshot), m_enabled(std::move(enabled)), m_names(std::move(names)), m_running(running)
{
}

bool FlightPreconditions::any(bool (*test)(engine::FlightState)) const
{
    for (const engine::DroneSample &d : m_snapshot.drones) {
        if (test(d.state))
            return true;
    }
    return false;
}

QString FlightPreconditions::stateSummary() const
{
    // Counted in the order of the flight state machine, so the summary reads the same each time.
    std::map<int, int> counts;
    for (const engine::DroneSample &d : m_snapshot.drones)
        ++counts[static_cast<int>(d.state)];
    QStringList parts;
    for (const auto &[state, count] : counts)
        parts << QStringLiteral("%1 %2").arg(count).arg(stateCellText(static_cast<S>(state)).toLower());
    return parts.isEmpty() ? QStringLiteral("no drones") : parts.join(QStringLiteral(", "));
}

Availability FlightPreconditions::connect() const
{
    if (!m_running)
        return Availability::no(kStopped);
    if (any(canConnect))
        return Availability::yes();
    if (any([](S s) { return s == S::Connecting; }))
        return Availability::no(QStringLiteral("Connecting already (%1).").arg(stateSummary()));
    return Availability::no(QStringLiteral("Every drone is connected (%1).").arg(stateSummary()));
}

std::vector<int> FlightPreconditions::takeOffCandidates() const
{
    std::vector<int> drones;
    for (std::size_t i = 0; i < m_snapshot.drones.size(); ++i) {
        const engine::DroneSample &d = m_snapshot.drones[i];
        if (i < m_enabled.size() && m_enabled[i] && canTakeOff(d.state) && d.tracked)
            drones.push_back(static_cast<int>(i));
    }
    return drones;
}

Availability FlightPreconditions::takeOff() const
{
    if (!m_running)
        return Availability::no(kStopped);
    if (!takeOffCandidates().empty())
        return Availability::yes();
    QStringList enabledNames, untracked;
    bool enabledConnected = false;
    for (std::size_t i = 0; i < m_snapshot.drones.size(); ++i) {
        if (i >= m_enabled.size() || !m_enabled[i])
            continue;
        enabledNames << m_names.value(static_cast<qsizetype>(i));
        if (canTakeOff(m_snapshot.drones[i].state)) {
            enabledConnected = true;
            if (!m_snapshot.drones[i].tracked)
                untracked << m_names.value(static_cast<qsizetype>(i));
        }
    }
    if (enabledNames.isEmpty())
        return Availability::no(QStringLiteral("No drone is enabled: tick \"Fly\" in the swarm table."));
    if (enabledConnected)
        return Availability::no(QStringLiteral("Not tracked by motion capture: %1.").arg(untracked.join(QStringLiteral(", "))));
    if (any(canConnect) && !any(engine::isAirborne))
        return Availability::no(QStringLiteral("Connect first (%1).").arg(stateSummary()));
    return Availability::no(QStringLiteral("No enabled drone is on the ground and connected (%1).").arg(stateSummary()));
}

Availability FlightPreconditions::goToFormation() const
{
    if (!m_running)
        return Availability::no(kStopped);
    if (any(hovering))
        return Availability::yes();
    if (any(inFormation))
        return Availability::no(QStringLiteral("The swarm is in formation already (%1).").arg(stateSummary()));
    return Availability::no(QStringLiteral("No drone is hovering: take off first (%1).").arg(stateSummary()));
}

Availability FlightPreconditions::moveFormation() const
{
    if (!m_running)
        return Availability::no(kStopped);
    if (any(inFormation))
        return Availability::yes();
    return Availability::no(QStringLiteral("No formation is flying: go to formation first (%1).").arg(stateSummary()));
}

Availability FlightPreconditions::land() const
{
    if (!m_running)
        return Availability::no(kStopped);
    if (any(canLand))
        return Availability::yes();
    if (any([](S s) { return s == S::Landing; }))
        return Availability::no(QStringLiteral("Landing already (%1).").arg(stateSummary()));
    return Availability::no(QStringLiteral("Nothing is flying (%1).").arg(stateSummary()));
}

} // namespace swarm::ui

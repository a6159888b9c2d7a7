#include "main/FlightPreconditions.h"

#include "main/FlightStateStyle.h"

#include <map>

namespace swarm::ui {

namespace {

using S = engine::FlightState;

bool canConnect(S s) { return engine::isCommandTransition(s, S::Connecting); }
/// Its link is closed (Idle: the engine sends it nothing), or a connect is how it comes back
/// from a stop, a crash or a loss. A landed drone's link is up: connecting it again does nothing.
bool needsConnect(S s) { return s == S::Idle || s == S::Emergency || s == S::Crashed || s == S::Lost; }
/// The engine's DisconnectCommand closes its link: down and not idle.
bool canDisconnect(S s) { return s != S::Idle && s != S::Lost && !engine::isAirborne(s); }
bool airborneOrLost(S s) { return engine::isAirborne(s) || s == S::Lost; }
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
    if (any(needsConnect))
        return Availability::yes();
    if (any([](S s) { return s == S::Connecting; }))
        return Availability::no(QStringLiteral("Connecting already (%1).").arg(stateSummary()));
    return Availability::no(QStringLiteral("Every drone is connected, its link up (%1); Disconnect closes the links.").arg(stateSummary()));
}

Availability FlightPreconditions::disconnect() const
{
    if (!m_running)
        return Availability::no(kStopped);
    if (any(airborneOrLost))
        return Availability::no(QStringLiteral("A drone is in the air or lost: land them first, links close on the ground only (%1).").arg(stateSummary()));
    if (any(canDisconnect))
        return Availability::yes();
    return Availability::no(QStringLiteral("No link is open (%1).").arg(stateSummary()));
}

const engine::DroneReadiness *FlightPreconditions::readiness(std::size_t drone) const
{
    return drone < m_snapshot.readiness.size() ? &m_snapshot.readiness[drone] : nullptr;
}

std::vector<int> FlightPreconditions::authoriseCandidates() const
{
    std::vector<int> drones;
    for (std::size_t i = 0; i < m_snapshot.drones.size(); ++i) {
        const engine::DroneReadiness *r = readiness(i);
        if (enabled(i) && canTakeOff(m_snapshot.drones[i].state) && r && r->preflight.passed() && !r->authorised)
            drones.push_back(static_cast<int>(i));
    }
    return drones;
}

std::vector<int> FlightPreconditions::takeOffCandidates() const
{
    std::vector<int> drones;
    for (std::size_t i = 0; i < m_snapshot.drones.size(); ++i) {
        const engine::DroneSample &d = m_snapshot.drones[i];
        const engine::DroneReadiness *r = readiness(i);
        if (enabled(i) && canTakeOff(d.state) && d.tracked && r && r->authorised)
            drones.push_back(static_cast<int>(i));
    }
    return drones;
}

std::vector<int> FlightPreconditions::restartCandidates() const
{
    std::vector<int> drones;
    for (std::size_t i = 0; i < m_snapshot.drones.size(); ++i) {
        if (canRestart(m_snapshot.drones[i].state))
            drones.push_back(static_cast<int>(i));
    }
    return drones;
}

QString FlightPreconditions::checklistFailures() const
{
    QStringList failures;
    for (std::size_t i = 0; i < m_snapshot.drones.size(); ++i) {
        const engine::DroneReadiness *r = readiness(i);
        if (enabled(i) && canTakeOff(m_snapshot.drones[i].state) && r && !r->preflight.items.empty() && !r->preflight.passed())
            failures << QStringLiteral("%1: %2").arg(m_names.value(static_cast<qsizetype>(i)), r->preflight.failures());
    }
    return failures.join(QStringLiteral("; "));
}

Availability FlightPreconditions::authorise() const
{
    if (!m_running)
        return Availability::no(kStopped);
    if (!authoriseCandidates().empty())
        return Availability::yes();
    bool onGround = false, authorised = false;
    for (std::size_t i = 0; i < m_snapshot.drones.size(); ++i) {
        if (!enabled(i) || !canTakeOff(m_snapshot.drones[i].state))
            continue;
        onGround = true;
        const engine::DroneReadiness *r = readiness(i);
        authorised = authorised || (r && r->authorised);
    }
    if (!onGround)
        return Availability::no(any(canConnect) && !any(engine::isAirborne)
                ? QStringLiteral("Connect first (%1).").arg(stateSummary())
                : QStringLiteral("No enabled drone is on the ground and connected (%1).").arg(stateSummary()));
    const QString failures = checklistFailures();
    if (authorised)
        return Availability::no(failures.isEmpty() ? QStringLiteral("Every drone that passed is authorised: take off.")
                                                   : QStringLiteral("The drones that passed are authorised; the others failed: %1.").arg(failures));
    return Availability::no(failures.isEmpty() ? QStringLiteral("The pre-flight check is still running.")
                                               : QStringLiteral("Pre-flight failed: %1.").arg(failures));
}

Availability FlightPreconditions::takeOff() const
{
    if (!m_running)
        return Availability::no(kStopped);
    if (!takeOffCandidates().empty())
        return Availability::yes();
    QStringList enabledNames, untracked;
    bool enabledConnected = false, authorised = false;
    for (std::size_t i = 0; i < m_snapshot.drones.size(); ++i) {
        if (!enabled(i))
            continue;
        enabledNames << m_names.value(static_cast<qsizetype>(i));
        if (canTakeOff(m_snapshot.drones[i].state)) {
            enabledConnected = true;
            const engine::DroneReadiness *r = readiness(i);
            authorised = authorised || (r && r->authorised);
            if (!m_snapshot.drones[i].tracked)
                untracked << m_names.value(static_cast<qsizetype>(i));
        }
    }
    if (enabledNames.isEmpty())
        return Availability::no(QStringLiteral("No drone is enabled: tick \"Fly\" in the swarm table."));
    if (enabledConnected && !authorised) {
        const QString failures = checklistFailures();
        return Availability::no(failures.isEmpty() ? QStringLiteral("No drone is authorised: check the pre-flight checklist, then Authorise.")
                                                   : QStringLiteral("No drone is authorised; pre-flight failed: %1.").arg(failures));
    }
    if (enabledConnected)
        return Availability::no(QStringLiteral("Not tracked by motion capture: %1.").arg(untracked.join(QStringLiteral(", "))));
    if (any(canConnect) && !any(engine::isAirborne))
        return Availability::no(QStringLiteral("Connect first (%1).").arg(stateSummary()));
    return Availability::no(QStringLiteral("No enabled drone is on the ground and connected (%1).").arg(stateSummary()));
}

Availability FlightPreconditions::whenAny(bool (*test)(engine::FlightState), const QString &whyNot) const
{
    if (!m_running)
        return Availability::no(kStopped);
    if (any(test))
        return Availability::yes();
    return Availability::no(whyNot.arg(stateSummary()));
}

Availability FlightPreconditions::goToFormation() const
{
    if (m_running && !any(hovering) && any(inFormation))
        return Availability::no(QStringLiteral("The swarm is in formation already (%1).").arg(stateSummary()));
    return whenAny(hovering, QStringLiteral("No drone is hovering: take off first (%1)."));
}

Availability FlightPreconditions::moveFormation() const
{
    return whenAny(inFormation, QStringLiteral("No formation is flying: go to formation first (%1)."));
}

Availability FlightPreconditions::land() const
{
    if (m_running && !any(canLand) && any([](S s) { return s == S::Landing; }))
        return Availability::no(QStringLiteral("Landing already (%1).").arg(stateSummary()));
    return whenAny(canLand, QStringLiteral("Nothing is flying (%1)."));
}

Availability FlightPreconditions::hold() const
{
    return whenAny(canHold, QStringLiteral("Nothing to hold: no drone is taking off or in formation (%1)."));
}

Availability FlightPreconditions::stop() const
{
    return whenAny(canStop, QStringLiteral("Nothing is flying (%1)."));
}

Availability FlightPreconditions::restart() const
{
    return whenAny(canRestart, QStringLiteral("No drone is down and connected: land or stop it first, or connect it (%1)."));
}

std::vector<int> FlightPreconditions::armCandidates(bool arm) const
{
    std::vector<int> drones;
    for (std::size_t i = 0; i < m_snapshot.drones.size(); ++i) {
        if (canArm(m_snapshot.drones[i].state) && (!arm || enabled(i)))
            drones.push_back(static_cast<int>(i));
    }
    return drones;
}

Availability FlightPreconditions::arm(bool arm) const
{
    if (!m_running)
        return Availability::no(kStopped);
    if (!armCandidates(arm).empty())
        return Availability::yes();
    if (arm && any(canArm))
        return Availability::no(QStringLiteral("No drone on the ground is enabled: tick \"Fly\" in the swarm table (%1).").arg(stateSummary()));
    return Availability::no(QStringLiteral("No drone is on the ground and connected: %1 only there (%2).")
                                .arg(arm ? QStringLiteral("arming") : QStringLiteral("disarming"), stateSummary()));
}

} // namespace swarm::ui

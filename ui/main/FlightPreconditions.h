#pragma once

#include "engine/EngineSnapshot.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace swarm::ui {

/// Whether an operator command can do anything now, and if not, why (the tooltip of a disabled
/// button: issue 5 asks every control to say why it is off).
struct Availability
{
    bool available = false;
    QString reason; ///< why not, in the operator's words; empty when available

    static Availability yes() { return {true, {}}; }
    static Availability no(QString why) { return {false, std::move(why)}; }
};

/// Whether take-off / land applies to a drone in this state (the engine's own test).
inline bool canTakeOff(engine::FlightState s) { return engine::isCommandTransition(s, engine::FlightState::TakingOff); }
inline bool canLand(engine::FlightState s) { return engine::isCommandTransition(s, engine::FlightState::Landing); }
/// The engine's HoldCommand freezes a drone taking off or in formation; a landing goes on.
inline bool canHold(engine::FlightState s) { return s == engine::FlightState::TakingOff || s == engine::FlightState::InFormation; }
/// Stop (motors off): a drone in the air, or lost there.
inline bool canStop(engine::FlightState s) { return engine::isAirborne(s) || s == engine::FlightState::Lost; }
/// Arm and disarm (engine::ArmCommand): a connected drone on the ground.
inline bool canArm(engine::FlightState s) { return s == engine::FlightState::Ready || s == engine::FlightState::Landed; }
/// A restart over the radio: a connected drone that is down (on the ground, stopped, crashed).
inline bool canRestart(engine::FlightState s)
{
    using S = engine::FlightState;
    return s == S::Ready || s == S::Landed || s == S::Emergency || s == S::Crashed;
}

/// The swarm-level commands' preconditions, from the flight states of the latest snapshot and
/// the drones the operator enabled. They mirror the engine's own checks (SwarmEngineCommands.cpp,
/// isCommandTransition), so a button is on exactly when its command would not be refused
/// everywhere; the engine stays the authority and refuses what slips through.
class FlightPreconditions
{
public:
    /// `running`: the session's engine ticks. `enabled[i]`: drone i takes part in take-offs.
    FlightPreconditions(const engine::EngineSnapshot &snapshot, std::vector<bool> enabled, QStringList names, bool running);

    /// Connect: a drone's link is closed (idle), or it is stopped, crashed or lost (a connect
    /// brings it back). Not for drones whose link is up (ready, landed).
    Availability connect() const;
    /// Disconnect: every drone is on the ground (none in the air or lost) and a link is open.
    Availability disconnect() const;
    /// Authorise: an enabled drone on the ground whose checklist passed is not authorised yet.
    Availability authorise() const;
    /// Take off: an enabled, tracked drone on the ground is authorised.
    Availability takeOff() const;
    Availability goToFormation() const;
    /// Hold, the move pad and the trajectories: a formation must be flying.
    Availability moveFormation() const;
    Availability land() const;
    /// Hold all: a drone is taking off or in formation.
    Availability hold() const;
    /// Stop all: a drone is in the air.
    Availability stop() const;
    /// Restart: a drone is down (on the ground, stopped, crashed).
    Availability restart() const;
    /// Arm all: an enabled drone is on the ground. Disarm all (`arm` false): any drone is.
    Availability arm(bool arm) const;

    /// The enabled drones on the ground whose checklist passed and that are not authorised yet.
    std::vector<int> authoriseCandidates() const;
    /// The enabled drones a take-off would lift (ready or landed, tracked, authorised).
    std::vector<int> takeOffCandidates() const;
    /// The drones Arm all arms (enabled, on the ground) or Disarm all disarms (every drone on
    /// the ground: one left out of the flight must not stay armed either).
    std::vector<int> armCandidates(bool arm) const;
    /// The drones a restart of all reboots (canRestart); the others are left alone.
    std::vector<int> restartCandidates() const;
    /// "cf1: supervisor: locked: restart the drone; cf2: battery: ..." for the drones on the
    /// ground whose checklist failed, enabled ones only.
    QString checklistFailures() const;
    /// "4 ready" or "2 hovering, 2 in formation": the swarm's states, counted.
    QString stateSummary() const;

private:
    bool any(bool (*test)(engine::FlightState)) const;
    /// Off while stopped; on when a drone passes `test`; else `whyNot` with the state summary as %1.
    Availability whenAny(bool (*test)(engine::FlightState), const QString &whyNot) const;
    bool enabled(std::size_t drone) const { return drone < m_enabled.size() && m_enabled[drone]; }
    /// Nullptr before the engine's first readiness report.
    const engine::DroneReadiness *readiness(std::size_t drone) const;

    const engine::EngineSnapshot &m_snapshot;
    std::vector<bool> m_enabled;
    QStringList m_names;
    bool m_running;
};

} // namespace swarm::ui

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

/// The swarm-level commands' preconditions, from the flight states of the latest snapshot and
/// the drones the operator enabled. They mirror the engine's own checks (SwarmEngineCommands.cpp,
/// isCommandTransition), so a button is on exactly when its command would not be refused
/// everywhere; the engine stays the authority and refuses what slips through.
class FlightPreconditions
{
public:
    /// `running`: the session's engine ticks. `enabled[i]`: drone i takes part in take-offs.
    FlightPreconditions(const engine::EngineSnapshot &snapshot, std::vector<bool> enabled, QStringList names, bool running);

    Availability connect() const;
    Availability takeOff() const;
    Availability goToFormation() const;
    /// Hold, the move pad and the trajectories: a formation must be flying.
    Availability moveFormation() const;
    Availability land() const;

    /// The enabled drones a take-off would lift (ready or landed, tracked).
    std::vector<int> takeOffCandidates() const;
    /// "4 ready" or "2 hovering, 2 in formation": the swarm's states, counted.
    QString stateSummary() const;

private:
    bool any(bool (*test)(engine::FlightState)) const;

    const engine::EngineSnapshot &m_snapshot;
    std::vector<bool> m_enabled;
    QStringList m_names;
    bool m_running;
};

} // namespace swarm::ui

#pragma once

#include "engine/SwarmEngine.h"
#include "mission/Mission.h"
#include "session/TakeOffGate.h"

#include <QString>

#include <memory>

namespace swarm::session {

/// Plays a mission's phases (docs/missions.md) as engine commands, the way an operator would:
/// connect every drone, take off once all are ready, then one phase after the other. A phase
/// that waits for the swarm (connect, take off, land) ends when the swarm got there, or fails
/// after its duration plus a grace period: then every airborne drone lands and the script ends.
/// Each phase start is an event "mission.phase" with the phase name.
///
/// With a TakeOffGate the operator decides between connecting and the first take-off: once
/// every drone is ready (or has given up connecting: connect timeout), the script posts every
/// drone's pre-flight checklist to the gate and keeps the swarm on the ground until the answer;
/// then it authorises the chosen drones (AuthoriseCommand) and only those the engine authorised
/// take off, if there are preflight.minDrones of them.
class MissionScript
{
public:
    explicit MissionScript(const mission::Mission &mission, std::shared_ptr<TakeOffGate> gate = {});

    /// Called after each engine tick; issues the commands due at t.
    void update(double t, engine::SwarmEngine &engine);

    bool finished() const { return m_finished; }
    bool failed() const { return !m_failure.isEmpty(); }
    const QString &failure() const { return m_failure; }
    /// Every drone came down (safety rules: low battery, geofence, ...) before the last phase, so
    /// the script stopped early without failing: finished() and !failed(), yet not flown as planned.
    bool endedEarly() const { return m_endedEarly; }
    /// Index of the current phase (-1: connecting; phases().size(): done).
    int phaseIndex() const { return m_phase; }
    /// Planned length of the mission [s], waiting phases counted at their duration.
    double plannedDuration() const;

    static constexpr double kGrace = 10.0; ///< s a waiting phase may overrun its duration
    /// s the swarm rests on the ground once every drone is ready, before the first take-off: a
    /// pre-flight look at the tracking, and the at-rest samples the report's mocap noise
    /// characterisation (thesis §6.4) is computed from.
    static constexpr double kPreflight = 1.0;

private:
    /// Where the script stands at the operator's gate (Passed from the start without a gate).
    enum class Gate { Shut, Asking, Authorising, Passed };

    /// At the gate: the answer read, the authorisation sent, the take-off started or refused.
    void passGate(double t, engine::SwarmEngine &engine);
    void start(int phase, double t, engine::SwarmEngine &engine);
    bool phaseDone(double t, const engine::SwarmEngine &engine);
    void fail(double t, engine::SwarmEngine &engine, const QString &why);
    void phaseEvent(double t, engine::SwarmEngine &engine, const QString &what);

    mission::Mission m_mission;
    int m_phase = -2; ///< -2: not started
    double m_phaseStart = 0.0;
    double m_readySince = -1.0; ///< s when every drone was ready (connect phase)
    bool m_finished = false;
    bool m_endedEarly = false;
    QString m_failure;
    std::shared_ptr<TakeOffGate> m_gate;
    Gate m_gateStage = Gate::Passed;
    engine::DroneSelection m_flyers; ///< who takes off (empty: every drone)
};

} // namespace swarm::session

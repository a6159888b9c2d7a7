#pragma once

#include "engine/SwarmEngine.h"
#include "mission/Mission.h"

#include <QString>

namespace swarm::session {

/// Plays a mission's phases (docs/missions.md) as engine commands, the way an operator would:
/// connect every drone, take off once all are ready, then one phase after the other. A phase
/// that waits for the swarm (connect, take off, land) ends when the swarm got there, or fails
/// after its duration plus a grace period: then every airborne drone lands and the script ends.
/// Each phase start is an event "mission.phase" with the phase name.
class MissionScript
{
public:
    explicit MissionScript(const mission::Mission &mission);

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
};

} // namespace swarm::session

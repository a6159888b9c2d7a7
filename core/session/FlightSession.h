#pragma once

#include "engine/SwarmEngine.h"
#include "log/RunStore.h"
#include "session/SessionResult.h"

#include <QString>

namespace swarm::session {

/**
 * A mission being flown interactively, whatever flies it: the simulated world
 * (SimulatedSession) or Crazyflies over Crazyradios under NatNet motion capture
 * (HardwareSession). The GUI's session controller drives only this interface.
 *
 * Threading: start(), finish() and markAborted() belong to the thread that owns the session;
 * engine().commands() and engine().requestEmergencyStop() may be used from any thread; the rest
 * of engine() belongs to the engine thread while running() (observers go in before start()).
 */
class FlightSession
{
public:
    virtual ~FlightSession() = default;

    /// Starts the engine thread on real time and returns. With `playScript` the mission's phases
    /// run; without, the swarm waits for commands (engine().commands()).
    virtual void start(bool playScript) = 0;
    /// Stops the engine thread (bounded), finishes the run in the store and reports. Once.
    virtual SessionResult finish() = 0;
    /// True while the engine thread runs (it may also end by itself when the script is over).
    virtual bool running() const = 0;
    /// The operator cut the mission short: the run is stored aborted with `reason` as its last
    /// event, however the script ends. Before finish().
    virtual void markAborted(const QString &reason) = 0;

    virtual engine::SwarmEngine &engine() = 0;
    virtual log::RunStore &store() = 0;
    /// The run being recorded (kept after finish()); 0 when nothing is recorded.
    virtual qint64 runId() const = 0;
};

} // namespace swarm::session

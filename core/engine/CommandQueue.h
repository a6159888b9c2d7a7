#pragma once

#include "engine/EngineCommand.h"

#include <deque>
#include <mutex>

namespace swarm::engine {

/// Commands from the GUI or the CLI to the engine thread. push() may be called from any thread;
/// the engine drains the queue once per tick. Commands are rare (operator speed), so a mutex is
/// the right tool; the engine's hot path only pays for it when the queue is non-empty.
class CommandQueue
{
public:
    void push(EngineCommand command);
    /// Moves every queued command into `out` (cleared first), in order.
    void drain(std::deque<EngineCommand> &out);
    bool empty() const;

private:
    mutable std::mutex m_mutex;
    std::deque<EngineCommand> m_commands;
};

} // namespace swarm::engine

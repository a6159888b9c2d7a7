#pragma once

// Ctrl-C during a flight (simulate, fly). The operator's abort levels (docs/engine.md,
// "Commands": hold, land, stop): the first SIGINT lands every drone, the second
// stops the motors, a third kills the program (the default action is restored). The handler only
// counts, with a lock-free atomic; the command's own loop turns the count into engine commands.

#include <csignal>

namespace swarm::cli {

/// SIGINTs since the current InterruptGuard was installed.
int interruptCount();

/// Installs the counting handler for a flight and puts the previous one back afterwards.
class InterruptGuard
{
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard &) = delete;
    InterruptGuard &operator=(const InterruptGuard &) = delete;

private:
    struct sigaction m_previous = {};
};

} // namespace swarm::cli

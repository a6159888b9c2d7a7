#include "Interrupts.h"

#include <atomic>

namespace swarm::cli {

namespace {

std::atomic<int> g_interrupts{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free counter");

void onInterrupt(int)
{
    if (g_interrupts.fetch_add(1, std::memory_order_acq_rel) + 1 >= 2) {
        struct sigaction action = {};
        action.sa_handler = SIG_DFL;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, nullptr); // async-signal-safe (POSIX)
    }
}

} // namespace

int interruptCount()
{
    return g_interrupts.load(std::memory_order_acquire);
}

InterruptGuard::InterruptGuard()
{
    g_interrupts.store(0);
    struct sigaction action = {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART; // the logger's writes and the pacer's sleeps just go on
    sigaction(SIGINT, &action, &m_previous);
}

InterruptGuard::~InterruptGuard()
{
    sigaction(SIGINT, &m_previous, nullptr);
}

} // namespace swarm::cli

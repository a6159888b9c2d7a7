#include "vehicle/Supervisor.h"

#include <cmath>

namespace swarm::vehicle {

const char *toString(SupervisorState state)
{
    // supervisor_state_machine.c stateNames.
    switch (state) {
    case SupervisorState::NotInitialized:
        return "not initialized";
    case SupervisorState::PreFlChecksNotPassed:
        return "pre-flight checks not passed";
    case SupervisorState::PreFlChecksPassed:
        return "pre-flight checks passed";
    case SupervisorState::ReadyToFly:
        return "ready to fly";
    case SupervisorState::Flying:
        return "flying";
    case SupervisorState::Landed:
        return "landed";
    case SupervisorState::Reset:
        return "reset";
    case SupervisorState::WarningLevelOut:
        return "warning: level out";
    case SupervisorState::ExceptFreeFall:
        return "exception: free fall";
    case SupervisorState::Locked:
        return "locked";
    case SupervisorState::Crashed:
        return "crashed";
    }
    return "?";
}

Supervisor::Supervisor(const FirmwareTraits &traits, bool armingRequired)
    : m_traits(traits), m_armingRequired(armingRequired && traits.timeoutLocks)
{
}

bool Supervisor::requestArming(bool arm)
{
    if (legacy())
        return false; // no arming before 2023.06: platformservice.c had no such command
    if (arm == m_armed)
        return true;
    if (arm && !canArm())
        return false;
    m_armed = arm;
    return true;
}

bool Supervisor::requestCrashRecovery()
{
    if (!m_crashed)
        return true;
    if (m_tumbled)
        return false;
    m_crashed = false;
    return true;
}

bool Supervisor::motorsAllowed() const
{
    if (legacy())
        return !m_legacyStopped;
    switch (m_state) {
    case SupervisorState::ReadyToFly:
    case SupervisorState::Flying:
    case SupervisorState::WarningLevelOut:
        return true;
    case SupervisorState::Landed:
        return m_traits.landingTimeout > 0.0; // 2024.10+ lets the landed motors idle
    default:
        return false;
    }
}

AttitudeSetpoint Supervisor::overrideSetpoint(const AttitudeSetpoint &setpoint) const
{
    if (legacy())
        return m_legacyStopped ? AttitudeSetpoint{} : setpoint;
    switch (m_state) {
    case SupervisorState::ReadyToFly:
    case SupervisorState::Flying:
        return setpoint;
    case SupervisorState::Landed:
        return motorsAllowed() ? setpoint : AttitudeSetpoint{};
    case SupervisorState::WarningLevelOut:
        // Level attitude, zero yaw rate, "keep Z as it is": the thrust stays.
        return {0.0, 0.0, 0.0, setpoint.thrust};
    default:
        return {};
    }
}

// isTumbledCheck: free fall is a valid flight mode and restarts the clock; tilted beyond 60 deg
// (acc z < 0.5 g) for 1 s, or upside down (acc z < -0.2 g) for 100 ms, is a tumble.
bool Supervisor::tumbleCheck(const SupervisorInputs &in)
{
    const bool freeFalling = std::fabs(in.accX) < kFreeFallAcc && std::fabs(in.accY) < kFreeFallAcc
        && std::fabs(in.accZ) < kFreeFallAcc;
    if (freeFalling)
        m_tumbleSince = -1.0;
    if (in.accZ < kTiltAccZ) {
        if (m_tumbleSince < 0.0)
            m_tumbleSince = in.t;
        const double tumbling = in.t - m_tumbleSince;
        if (in.accZ < kUpsideDownAccZ && tumbling > kUpsideDownTime + 1e-9)
            return true;
        return tumbling > kTiltTime + 1e-9;
    }
    m_tumbleSince = -1.0;
    return false;
}

void Supervisor::update(const SupervisorInputs &in)
{
    if (in.motorsOverIdle)
        m_lastThrustTime = in.t;
    const bool isFlying = m_lastThrustTime >= 0.0 && in.t - m_lastThrustTime < kFlyingHysteresis - 1e-9;
    m_tumbled = tumbleCheck(in);

    if (legacy()) {
        // Before 2023.06 the stabilizer stopped the motors on an emergency stop (latched until
        // reboot) and on nothing else; the flags were logged as sys.canfly/isFlying/isTumbled.
        m_legacyStopped = m_legacyStopped || in.emergencyStop;
        m_state = m_legacyStopped ? SupervisorState::Locked
                                  : (isFlying ? SupervisorState::Flying : SupervisorState::ReadyToFly);
        m_info = 0;
        if (!m_legacyStopped)
            m_info |= supervisor_info::kCanFly;
        if (isFlying)
            m_info |= supervisor_info::kFlying;
        if (m_tumbled)
            m_info |= supervisor_info::kTumbled;
        m_info &= m_traits.supervisorInfoMask;
        return;
    }

    const bool wdtWarning = in.setpointAge > kLevelOutTimeout + 1e-9;
    const bool wdtTimeout = in.setpointAge > kShutdownTimeout + 1e-9;
    const bool preflightTimeout = m_traits.preflightTimeout > 0.0 && m_state == SupervisorState::ReadyToFly
        && in.t - m_armingTime > m_traits.preflightTimeout + 1e-9;
    const bool landingTimeout = m_landingTime >= 0.0 && in.t - m_landingTime > m_traits.landingTimeout + 1e-9;

    const SupervisorState next = nextState(isFlying, wdtWarning, wdtTimeout, in.emergencyStop, preflightTimeout,
        landingTimeout);
    if (next != m_state)
        enter(next, in.t);
    updateInfo();
}

// supervisor_state_machine.c transition lists, first match wins. The conditions "armed",
// "tumbled" and "crashed" are the members as they were at the start of the tick.
SupervisorState Supervisor::nextState(bool isFlying, bool wdtWarning, bool wdtTimeout, bool emergencyStop,
    bool preflightTimeout, bool landingTimeout) const
{
    using S = SupervisorState;
    const bool since2024 = m_traits.hasCrashedState; // the 2024.10 rework (crashed, landing timeout)
    switch (m_state) {
    case S::NotInitialized:
        return S::PreFlChecksNotPassed;
    case S::PreFlChecksNotPassed:
        if (emergencyStop)
            return S::ExceptFreeFall;
        return m_tumbled ? m_state : S::PreFlChecksPassed;
    case S::PreFlChecksPassed:
        if (emergencyStop)
            return S::ExceptFreeFall;
        if (m_tumbled)
            return S::PreFlChecksNotPassed;
        return m_armed ? S::ReadyToFly : m_state;
    case S::ReadyToFly:
        if (emergencyStop)
            return S::ExceptFreeFall;
        if (m_tumbled || preflightTimeout || !m_armed)
            return S::PreFlChecksNotPassed;
        return isFlying ? S::Flying : m_state;
    case S::Flying:
        if (wdtTimeout || emergencyStop || (!since2024 && (m_tumbled || !m_armed)))
            return S::ExceptFreeFall;
        if (m_tumbled)
            return S::Crashed;
        if (!m_armed)
            return S::Reset;
        if (wdtWarning)
            return S::WarningLevelOut;
        return isFlying ? m_state : S::Landed;
    case S::Landed:
        if (!since2024 || landingTimeout || !m_armed)
            return S::Reset;
        return isFlying ? S::Flying : m_state;
    case S::Reset:
        return S::PreFlChecksNotPassed;
    case S::WarningLevelOut:
        if (wdtTimeout || m_tumbled || emergencyStop || (!since2024 && !m_armed))
            return S::ExceptFreeFall;
        return wdtWarning ? m_state : S::Flying;
    case S::ExceptFreeFall:
        return S::Locked;
    case S::Locked:
        return m_state; // until reboot
    case S::Crashed:
        if (!m_crashed && !m_tumbled)
            return S::PreFlChecksNotPassed;
        return emergencyStop ? S::Locked : m_state;
    }
    return m_state;
}

// supervisor.c postTransitionActions.
void Supervisor::enter(SupervisorState next, double t)
{
    using S = SupervisorState;
    m_state = next;
    if (next == S::ReadyToFly)
        m_armingTime = t;
    if (next == S::Landed)
        m_landingTime = t;
    if (next == S::Crashed)
        m_crashed = true;
    if (next != S::ReadyToFly && next != S::Flying && next != S::WarningLevelOut && next != S::Landed)
        m_armed = false;
    if (!m_armingRequired && next == S::PreFlChecksPassed)
        m_armed = true; // AUTO_ARMING
}

// supervisor.c updateLogData, masked to the bits this release had.
void Supervisor::updateInfo()
{
    namespace bit = supervisor_info;
    std::uint16_t info = 0;
    if (canArm())
        info |= bit::kCanBeArmed;
    if (m_armed)
        info |= bit::kArmed;
    if (!m_armingRequired)
        info |= bit::kAutoArm;
    if (motorsAllowed())
        info |= bit::kCanFly;
    if (m_state == SupervisorState::Flying || m_state == SupervisorState::WarningLevelOut)
        info |= bit::kFlying;
    if (m_tumbled)
        info |= bit::kTumbled;
    if (locked())
        info |= bit::kLocked;
    if (m_crashed)
        info |= bit::kCrashed;
    // The high-level planner is never used here: state IDLE (bits 8 and 10 clear) and no
    // trajectory, which plan_is_finished() reports as finished.
    info |= bit::kHighLevelFinished;
    m_info = info & m_traits.supervisorInfoMask;
}

} // namespace swarm::vehicle

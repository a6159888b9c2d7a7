// SwarmEngine: the drones' firmware supervisor (supervisor.info), arming, authorisation and
// restarts (docs/engine.md, "The firmware supervisor" and "Pre-flight and authorisation").

#include "engine/SwarmEngine.h"

namespace swarm::engine {

namespace {

using radio::SupervisorFlag;

QString hex(std::uint16_t value)
{
    return QStringLiteral("0x%1").arg(value, 4, 16, QLatin1Char('0'));
}

bool onTheGround(FlightState state)
{
    return state == FlightState::Ready || state == FlightState::Landed;
}

QString notOnTheGround(FlightState state)
{
    return QStringLiteral("drone is %1, expected ready or landed").arg(QLatin1String(toString(state)));
}

} // namespace

void SwarmEngine::readSupervisor(std::size_t drone, double t)
{
    Drone &d = m_drones[drone];
    const radio::Telemetry &onboard = d.telemetryClient.telemetry();
    const radio::SupervisorInfo now(onboard.supervisorState, onboard.supervisorBits, d.supervisorMask);
    if (now.value() == d.supervisor.value() && now.knownBits() == d.supervisor.knownBits())
        return;
    const radio::SupervisorInfo before = d.supervisor;
    d.supervisor = now;
    const int index = static_cast<int>(drone);
    raise(t, index, QStringLiteral("supervisor.changed"), QStringLiteral("%1 -> %2 (supervisor.info %3 -> %4)")
        .arg(before.summaryText(), now.summaryText(), hex(before.value()), hex(now.value())));
    // A lock the engine's own emergency stop caused is expected; any other lock, tumble or crash
    // is a safety event, whichever rule brought the drone down first.
    const auto newly = [&](SupervisorFlag f) { return now.isSet(f) && !before.isSet(f); };
    const bool ownStop = d.flight.state() == FlightState::Emergency && !d.stoppedByOperator;
    const bool locked = newly(SupervisorFlag::Locked) && !ownStop;
    const bool down = !locked && (newly(SupervisorFlag::Crashed) || newly(SupervisorFlag::Tumbled));
    if (locked) {
        raise(t, index, QStringLiteral("supervisor.locked"),
            QStringLiteral("its firmware locked the supervisor (supervisor.info bit 6): motors off, restart the drone"));
    } else if (down) {
        const bool crashed = now.isSet(SupervisorFlag::Crashed);
        raise(t, index, crashed ? QStringLiteral("supervisor.crashed") : QStringLiteral("supervisor.tumbled"),
            crashed ? QStringLiteral("its firmware reports a crash (supervisor.info bit 7)")
                    : QStringLiteral("its firmware reports it tumbled (supervisor.info bit 5)"));
    }
    if (!isAirborne(d.flight.state()))
        return;
    // In flight the firmware has the last word: locked means its motors are already off (an
    // emergency stop or a setpoint timeout, supervisor.c), tumbled or crashed that it is down.
    // The drone leaves the formation, which re-assigns its slots (refreshFormation).
    if (locked) {
        emergencyStop(drone, t, QStringLiteral("the firmware supervisor locked"));
    } else if (down) {
        d.pilot.off();
        transition(drone, FlightState::Crashed, t, QStringLiteral("the firmware supervisor reports %1").arg(now.summaryText()));
    }
}

bool SwarmEngine::needsArming(std::size_t drone) const
{
    const Drone &d = m_drones[drone];
    return d.supervisor.flag(SupervisorFlag::AutoArm) == false && !d.supervisor.isSet(SupervisorFlag::Armed) && !d.armConfirmed;
}

void SwarmEngine::sendNow(std::size_t drone, const crtp::Packet &packet, double t)
{
    m_radio.send(static_cast<int>(drone), packet);
    if (m_settings.recordPackets) {
        for (EngineObserver *o : m_observers)
            o->packetExchanged(t, static_cast<int>(drone), true, packet);
    }
}

void SwarmEngine::sendArmingRequest(std::size_t drone, bool arm, double t)
{
    sendNow(drone, crtp::encode(crtp::UplinkMessage{crtp::ArmingRequest{arm, m_drones[drone].legacySupervisorPort}}), t);
}

void SwarmEngine::handleArmingReply(std::size_t drone, const crtp::ArmingReply &reply, double t)
{
    Drone &d = m_drones[drone];
    const int index = static_cast<int>(drone);
    if (!reply.success) {
        // supervisorRequestArming refuses unless its own pre-flight checks passed.
        raise(t, index, QStringLiteral("supervisor.arming_refused"),
            QStringLiteral("its firmware refused the arming request (supervisor: %1)").arg(d.supervisor.summaryText()));
        if (d.flight.awaitingArming()) {
            d.flight.endArmingWait();
            raise(t, index, QStringLiteral("command.refused"), QStringLiteral("take_off: the drone refused to arm; it stays on the ground"));
        }
        return;
    }
    d.armConfirmed = !reply.armedKnown || reply.armed;
    raise(t, index, d.armConfirmed ? QStringLiteral("supervisor.armed") : QStringLiteral("supervisor.disarmed"),
        d.armConfirmed ? QStringLiteral("its firmware armed the motors") : QStringLiteral("its firmware disarmed the motors"));
}

void SwarmEngine::startArmedTakeOffs(double t)
{
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        Drone &d = m_drones[i];
        // A take-off waits only on the ground: any transition ends the wait (DroneFlight::enter).
        if (!d.flight.awaitingArming())
            continue;
        if (!needsArming(i)) {
            startTakeOff(i, t);
        } else if (d.flight.armingTimedOut(t)) {
            d.flight.endArmingWait();
            raise(t, static_cast<int>(i), QStringLiteral("command.refused"),
                QStringLiteral("take_off: the drone did not confirm its arming within %1 s (supervisor: %2); it stays on the ground")
                    .arg(m_settings.armTimeout).arg(d.supervisor.summaryText()));
        }
    }
}

void SwarmEngine::handle(const AuthoriseCommand &c, const EngineCommand &command, double t)
{
    raise(t, -1, QStringLiteral("command.authorise"), selectionText(c.drones));
    for (std::size_t i : selected(c.drones)) {
        Drone &d = m_drones[i];
        const int index = static_cast<int>(i);
        if (!onTheGround(d.flight.state())) {
            refuse(t, index, command, notOnTheGround(d.flight.state()));
            continue;
        }
        const PreflightReport report = preflight(i, t);
        if (!report.passed()) {
            raise(t, index, QStringLiteral("preflight.failed"), report.summary());
            refuse(t, index, command, QStringLiteral("pre-flight failed: %1").arg(report.failures()));
            continue;
        }
        d.authorised = true;
        raise(t, index, QStringLiteral("preflight.authorised"), report.summary());
        if (needsArming(i))
            sendArmingRequest(i, true, t);
    }
}

void SwarmEngine::handle(const ArmCommand &c, const EngineCommand &command, double t)
{
    raise(t, -1, c.arm ? QStringLiteral("command.arm") : QStringLiteral("command.disarm"),
        selectionText(c.drones));
    for (std::size_t i : selected(c.drones)) {
        Drone &d = m_drones[i];
        const int index = static_cast<int>(i);
        if (!onTheGround(d.flight.state())) {
            refuse(t, index, command, notOnTheGround(d.flight.state()));
            continue;
        }
        if (c.arm && d.supervisor.flag(SupervisorFlag::CanBeArmed) == false && !d.supervisor.isSet(SupervisorFlag::Armed)) {
            refuse(t, index, command, QStringLiteral("its supervisor cannot arm now: %1").arg(d.supervisor.summaryText()));
            continue;
        }
        if (!c.arm) {
            d.authorised = false;
            d.armConfirmed = false;
            d.flight.endArmingWait();
        }
        sendArmingRequest(i, c.arm, t);
    }
}

void SwarmEngine::handle(const RestartCommand &c, const EngineCommand &command, double t)
{
    raise(t, -1, QStringLiteral("command.restart"), selectionText(c.drones));
    for (std::size_t i : selected(c.drones)) {
        if (refusedInTheAir(t, i, command))
            continue;
        Drone &d = m_drones[i];
        // cflib utils/power_switch.py reboot_to_fw: reset-init, then reset into the firmware.
        sendNow(i, crtp::encode(crtp::UplinkMessage{crtp::NrfBootloaderCommand{crtp::NrfCommand::ResetInit}}), t);
        sendNow(i, crtp::encode(crtp::UplinkMessage{crtp::NrfBootloaderCommand{crtp::NrfCommand::Reset, true}}), t);
        d.pilot.off();
        d.supervisor = radio::SupervisorInfo(); // a new boot reports afresh
        transition(i, FlightState::Idle, t, QStringLiteral("restarting over the radio; connects again in %1 s").arg(m_settings.restartTime));
        d.flight.scheduleReconnect(t);
    }
}

void SwarmEngine::reconnectRestarted(double t)
{
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        if (m_drones[i].flight.reconnectDue(t))
            connect(i, t, QStringLiteral("restarted"));
    }
}

void SwarmEngine::watchLanding(std::size_t drone, double t)
{
    Drone &d = m_drones[drone];
    const double expected = std::max(0.0, d.landingFromZ) / m_settings.landingSpeed + m_settings.landingMargin;
    if (d.landingOverdue || t - d.flight.since() <= expected)
        return;
    d.landingOverdue = true;
    raise(t, static_cast<int>(drone), QStringLiteral("safety.landing_overdue"),
          QStringLiteral("landing for %1 s from %2 m, expected on the floor within %3 s; now at %4 m")
              .arg(t - d.flight.since(), 0, 'f', 1)
              .arg(d.landingFromZ, 0, 'f', 2)
              .arg(expected, 0, 'f', 1)
              .arg(m_tracker.estimate(drone).position.z(), 0, 'f', 2));
}

void SwarmEngine::publishReadiness(double t)
{
    if (m_lastReadiness >= 0.0 && t - m_lastReadiness < m_settings.readinessPeriod - 1e-9)
        return;
    m_lastReadiness = t;
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        const Drone &d = m_drones[i];
        DroneReadiness &r = m_readiness[i];
        r.supervisor = d.supervisor;
        r.authorised = d.authorised;
        r.preflight = onTheGround(d.flight.state()) ? preflight(i, t) : PreflightReport{};
    }
    for (EngineObserver *o : m_observers)
        o->readinessUpdated(t, m_readiness);
}

} // namespace swarm::engine

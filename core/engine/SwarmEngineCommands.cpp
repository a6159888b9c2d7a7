// SwarmEngine: what each operator command does (the command half of the flight state machine;
// docs/engine.md has the diagram).

#include "engine/SwarmEngine.h"

#include <QStringList>

namespace swarm::engine {

void SwarmEngine::refuse(double t, int drone, const EngineCommand &command, const QString &why)
{
    raise(t, drone, QStringLiteral("command.refused"),
          QStringLiteral("%1: %2").arg(QLatin1String(commandName(command)), why));
}

bool SwarmEngine::refusedInTheAir(double t, std::size_t i, const EngineCommand &command)
{
    const FlightState state = m_drones[i].flight.state();
    if (!isAirborne(state) && state != FlightState::Lost)
        return false;
    refuse(t, static_cast<int>(i), command,
           QStringLiteral("drone is %1: land or stop it first").arg(QLatin1String(toString(state))));
    return true;
}

void SwarmEngine::apply(const EngineCommand &command, double t)
{
    std::visit([&](const auto &c) { handle(c, command, t); }, command);
}

void SwarmEngine::handle(const ConnectCommand &c, const EngineCommand &command, double t)
{
    raise(t, -1, QStringLiteral("command.connect"), selectionText(c.drones));
    for (std::size_t i : selected(c.drones)) {
        const FlightState state = m_drones[i].flight.state();
        if (!isCommandTransition(state, FlightState::Connecting)) {
            if (state != FlightState::Ready)
                refuse(t, static_cast<int>(i), command,
                       QStringLiteral("drone is %1").arg(QLatin1String(toString(state))));
            continue;
        }
        connect(i, t, QStringLiteral("connect"));
    }
}

void SwarmEngine::handle(const DisconnectCommand &c, const EngineCommand &command, double t)
{
    raise(t, -1, QStringLiteral("command.disconnect"), selectionText(c.drones));
    for (std::size_t i : selected(c.drones)) {
        if (refusedInTheAir(t, i, command))
            continue;
        Drone &d = m_drones[i];
        if (d.flight.state() == FlightState::Idle)
            continue;
        // Disarmed first, while the link still carries it: the next connect starts from a
        // disarmed drone, as after a landing.
        if (d.armConfirmed)
            sendArmingRequest(i, false, t);
        d.pilot.off();
        d.armConfirmed = false;
        transition(i, FlightState::Idle, t, QStringLiteral("disconnected by the operator")); // unauthorised too
    }
}

void SwarmEngine::connect(std::size_t drone, double t, const QString &reason)
{
    Drone &d = m_drones[drone];
    d.telemetryClient.restart();
    d.stoppedByOperator = false;
    d.armConfirmed = false;
    d.lastAck = t; // the radio timeout counts from the first packet
    transition(drone, FlightState::Connecting, t, reason);
}

void SwarmEngine::handle(const TakeOffCommand &c, const EngineCommand &command, double t)
{
    raise(t, -1, QStringLiteral("command.take_off"),
          QStringLiteral("%1 to %2 m").arg(selectionText(c.drones)).arg(c.height));
    const double ceiling = m_settings.safety.geofence.max().z() - 0.1;
    if (!(c.height >= 0.2 && c.height <= ceiling)) {
        refuse(t, -1, command,
               QStringLiteral("height %1 m outside 0.2 m .. %2 m (geofence top - 0.1 m)").arg(c.height).arg(ceiling));
        return;
    }
    // The pre-flight check of every drone asked to fly: those that fail stay on the ground with
    // the reasons; the others take off if there are enough of them (preflight.minDrones).
    std::vector<std::size_t> cleared;
    const std::vector<std::size_t> asked = selected(c.drones);
    for (std::size_t i : asked) {
        const Drone &d = m_drones[i];
        if (!isCommandTransition(d.flight.state(), FlightState::TakingOff)) {
            refuse(
                t, static_cast<int>(i), command,
                QStringLiteral("drone is %1, expected ready or landed").arg(QLatin1String(toString(d.flight.state()))));
            continue;
        }
        if (d.flight.awaitingArming())
            continue; // already taking off, waiting for its arming
        const PreflightReport report = preflight(i, t);
        if (!report.passed()) {
            raise(t, static_cast<int>(i), QStringLiteral("preflight.failed"), report.summary());
            refuse(t, static_cast<int>(i), command, QStringLiteral("pre-flight failed: %1").arg(report.failures()));
            continue;
        }
        raise(t, static_cast<int>(i), QStringLiteral("preflight.passed"), report.summary());
        cleared.push_back(i);
    }
    const int needed = std::max(1, m_settings.preflight.minDrones);
    if (static_cast<int>(cleared.size()) < needed) {
        if (!cleared.empty())
            refuse(t, -1, command,
                   QStringLiteral("only %1 of %2 drones passed the pre-flight check, %3 needed (preflight.minDrones)")
                       .arg(cleared.size())
                       .arg(asked.size())
                       .arg(needed));
        return;
    }
    for (std::size_t i : cleared) {
        Drone &d = m_drones[i];
        d.takeOffHeight = c.height;
        d.authorised = true;
        if (!needsArming(i)) {
            startTakeOff(i, t);
            continue;
        }
        // Its firmware spins no motor before it is armed: arm, and climb once it says so.
        sendArmingRequest(i, true, t);
        d.flight.awaitArming(t);
        raise(t, static_cast<int>(i), QStringLiteral("command.take_off"),
              QStringLiteral("arming first: its firmware does not arm by itself"));
    }
}

void SwarmEngine::startTakeOff(std::size_t drone, double t)
{
    Drone &d = m_drones[drone];
    d.takeOffFromZ = m_tracker.estimate(drone).position.z();
    d.hoverThrust.reset(); // a new flight: another battery, perhaps another payload
    d.pilot.climb(m_tracker.estimate(drone), d.takeOffHeight, m_settings.takeOffSpeed, t);
    transition(drone, FlightState::TakingOff, t, QStringLiteral("take off to %1 m").arg(d.takeOffHeight));
}

void SwarmEngine::handle(const GoToFormationCommand &, const EngineCommand &, double t)
{
    raise(t, -1, QStringLiteral("command.go_to_formation"), QStringLiteral("every hovering drone"));
    joinFormation(t);
}

void SwarmEngine::handle(const MoveFormationCommand &c, const EngineCommand &command, double t)
{
    if (!m_formation.flying()) {
        refuse(t, -1, command, QStringLiteral("no formation is flying"));
        return;
    }
    FormationMotion &motion = m_formation.motion();
    switch (c.kind) {
    case MoveFormationCommand::Kind::Waypoints:
        // The formation's reference point never heads out of the geofence on purpose (the
        // supervisor would land the drones that follow it there).
        for (const Eigen::Vector3d &w : c.waypoints) {
            if (m_settings.safety.geofenceEnabled && !m_settings.safety.geofence.contains(w)) {
                refuse(
                    t, -1, command,
                    QStringLiteral("waypoint (%1, %2, %3) m is outside the geofence").arg(w.x()).arg(w.y()).arg(w.z()));
                return;
            }
        }
        raise(t, -1, QStringLiteral("command.move_formation"),
              QStringLiteral("%1 waypoints at %2 m/s").arg(c.waypoints.size()).arg(c.speed));
        motion.throughWaypoints(c.waypoints, c.speed, t);
        break;
    case MoveFormationCommand::Kind::Velocity:
        raise(t, -1, QStringLiteral("command.move_formation"),
              QStringLiteral("velocity (%1, %2, %3) m/s for %4 s")
                  .arg(c.velocity.x())
                  .arg(c.velocity.y())
                  .arg(c.velocity.z())
                  .arg(c.duration));
        motion.atVelocity(c.velocity, c.duration, t);
        break;
    case MoveFormationCommand::Kind::Trajectory:
        raise(t, -1, QStringLiteral("command.move_formation"), QStringLiteral("trajectory for %1 s").arg(c.duration));
        motion.follow(c.trajectory, c.duration, t);
        break;
    case MoveFormationCommand::Kind::Step:
    case MoveFormationCommand::Kind::Held: {
        const bool held = c.kind == MoveFormationCommand::Kind::Held;
        const Eigen::Vector3d target = held ? motion.heldTarget(c.step, t) : motion.stepTarget(c.step, t);
        if (m_settings.safety.geofenceEnabled && !m_settings.safety.geofence.contains(target)) {
            refuse(t, -1, command,
                   QStringLiteral("jog target (%1, %2, %3) m is outside the geofence")
                       .arg(target.x())
                       .arg(target.y())
                       .arg(target.z()));
            return;
        }
        // A held key repeats some 30 times a second: its event is raised once, when it starts.
        if (!held || !motion.jogHeld())
            raise(t, -1, QStringLiteral("command.move_formation"),
                  QStringLiteral("%1 (%2, %3, %4) m")
                      .arg(held ? QStringLiteral("jog held") : QStringLiteral("step"))
                      .arg(c.step.x())
                      .arg(c.step.y())
                      .arg(c.step.z()));
        motion.jogTo(target, held, t);
        break;
    }
    case MoveFormationCommand::Kind::Released:
        if (motion.jogHeld())
            raise(t, -1, QStringLiteral("command.move_formation"), QStringLiteral("jog released"));
        motion.endJog(t);
        break;
    }
}

void SwarmEngine::handle(const ChangeFormationCommand &c, const EngineCommand &command, double t)
{
    raise(t, -1, QStringLiteral("command.change_formation"),
          QStringLiteral("%1 shape, spacing %2 m")
              .arg(formation::shapeKindName(c.formation.shape.kind))
              .arg(c.formation.shape.spacing));
    const formation::FormationSpec previous = m_formation.spec();
    m_formation.setSpec(c.formation);
    if (!m_formation.flying())
        return;
    if (Status assigned = m_formation.assign(m_formation.members(), m_tracker.estimates(), t); !assigned) {
        m_formation.setSpec(previous);
        refuse(t, -1, command, assigned.error().toString());
    }
}

namespace {

/// The set_controller event's text: the kind and the settings it flies with.
QString controllerSummary(const FormationLoop::Settings &s)
{
    const control::CgmresSettings &solver = s.solver;
    const control::FormationProblemSettings &p = s.problem;
    switch (s.kind) {
    case control::ControllerKind::CentralizedMpc:
        return QStringLiteral("centralized MPC: N %1, T_f %2 s, alpha %3, zeta %4, R_r %5 m, speed reference %6")
            .arg(solver.horizonSteps)
            .arg(solver.finalHorizon)
            .arg(solver.horizonGrowthRate)
            .arg(solver.zeta)
            .arg(p.collisionRadius)
            .arg(p.speedReference ? QStringLiteral("on") : QStringLiteral("off"));
    case control::ControllerKind::HoverPid: return QStringLiteral("per-drone PID to the slot references");
    case control::ControllerKind::DecentralizedMpc:
        return QStringLiteral(
                   "decentralized MPC: N %1, T_f %2 s, R_r %3 m, sensing radius %4 m, share delay %5, share loss %6")
            .arg(solver.horizonSteps)
            .arg(solver.finalHorizon)
            .arg(p.collisionRadius)
            .arg(s.decentralized.sensingRadius)
            .arg(s.decentralized.shareDelay)
            .arg(s.decentralized.shareLoss);
    case control::ControllerKind::PotentialField:
        return QStringLiteral("potential field: d1 %1 m, d2 %2 m, alpha %3 /s, repulsion within %4 m, alpha_max %5 rad")
            .arg(s.potentialField.deadZone)
            .arg(s.potentialField.linearZone)
            .arg(s.potentialField.attractionGain)
            .arg(p.collisionRadius + s.potentialField.repulsionMargin)
            .arg(p.maxTilt);
    case control::ControllerKind::Consensus:
        return QStringLiteral("consensus (%1): k_p %2, k_v %3, reference weight %4")
            .arg(control::consensusFormName(s.consensus.form))
            .arg(s.consensus.positionGain)
            .arg(s.consensus.velocityGain)
            .arg(s.consensus.referenceWeight);
    }
    return control::controllerKindName(s.kind);
}

} // namespace

void SwarmEngine::handle(const SetControllerCommand &c, const EngineCommand &command, double t)
{
    const QString summary = controllerSummary(c.settings);
    const FormationLoop::Settings previous = m_formation.settings();
    m_formation.setSettings(c.settings);
    if (!m_formation.flying()) {
        raise(t, -1, QStringLiteral("command.set_controller"),
              summary + QStringLiteral("; from the next go-to-formation"));
        return;
    }
    // Live: the same rebuild as a change of membership, from where the drones are now.
    if (Status rebuilt = m_formation.assign(m_formation.members(), m_tracker.estimates(), t); !rebuilt) {
        m_formation.setSettings(previous);
        refuse(t, -1, command, rebuilt.error().toString());
        return;
    }
    raise(t, -1, QStringLiteral("command.set_controller"),
          summary + QStringLiteral("; live, the formation controller restarted"));
}

void SwarmEngine::handle(const HoldCommand &c, const EngineCommand &, double t)
{
    const bool everyone = c.drones.empty();
    raise(t, -1, QStringLiteral("command.hold"),
          everyone ? QStringLiteral("the formation holds where it is")
                   : QStringLiteral("%1 hover where they are").arg(selectionText(c.drones)));
    if (everyone && m_formation.flying())
        m_formation.motion().hold(t);
    for (std::size_t i : selected(c.drones)) {
        Drone &d = m_drones[i];
        // With everyone, the formation's drones hold as a formation; the drones taking off (and
        // the drones named) freeze where they are under the hover controller. A landing goes on:
        // the abort levels only escalate (Hold < Land < Stop), and a safety rule may have begun it.
        const FlightState state = d.flight.state();
        const bool freeze = state == FlightState::TakingOff || (!everyone && state == FlightState::InFormation);
        if (!freeze)
            continue;
        d.pilot.hold(m_tracker.estimate(i).position);
        transition(i, FlightState::Hovering, t, QStringLiteral("hold where it is"));
    }
}

void SwarmEngine::handle(const LandCommand &c, const EngineCommand &, double t)
{
    raise(t, -1, QStringLiteral("command.land"), selectionText(c.drones));
    for (std::size_t i : selected(c.drones)) {
        if (isCommandTransition(m_drones[i].flight.state(), FlightState::Landing))
            land(i, t, QStringLiteral("land"));
    }
}

void SwarmEngine::handle(const StopCommand &c, const EngineCommand &, double t)
{
    raise(t, -1, QStringLiteral("command.stop"), selectionText(c.drones));
    for (std::size_t i : selected(c.drones)) {
        Drone &d = m_drones[i];
        const FlightState state = d.flight.state();
        if (!isAirborne(state) && state != FlightState::Lost && !d.flight.awaitingArming())
            continue;
        emergencyStop(i, t, QStringLiteral("stopped by the operator: motors off, the supervisor not locked"));
        d.stoppedByOperator = true;
    }
}

void SwarmEngine::handle(const EmergencyStopCommand &c, const EngineCommand &, double t)
{
    raise(t, -1, QStringLiteral("command.emergency_stop"), selectionText(c.drones));
    for (std::size_t i : selected(c.drones))
        emergencyStop(i, t, QStringLiteral("emergency stop"));
}

} // namespace swarm::engine

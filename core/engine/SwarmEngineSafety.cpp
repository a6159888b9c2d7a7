// SwarmEngine: the safety half of the flight state machine (docs/engine.md, "Safety supervisor"
// and "Faults"): the supervisor's rules and their responses, lost drones until it is known how
// their loss ended, and drones whose motion contradicts their commands.

#include "engine/SwarmEngine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace swarm::engine {

namespace {

/// On the floor, as mocap sees it: below this height and nearly still.
constexpr double kOnTheFloor = 0.1;    ///< m
constexpr double kStill = 0.2;         ///< m/s

double verticalForce(const crtp::RpytSetpoint &s, const vehicle::ThrustMap &map)
{
    constexpr double kDegree = std::numbers::pi / 180.0;
    if (s.thrust == 0)
        return 0.0;
    return 4.0 * map.thrustForCommand(s.thrust) * std::cos(s.roll * kDegree) * std::cos(s.pitch * kDegree);
}

} // namespace

double SwarmEngine::hoverForce(std::size_t drone) const
{
    // Before it has hovered (lost during its take-off) the vehicle's nominal hover less 10 %: a
    // nominal thrust map can be several per cent strong for a given drone and battery.
    const Drone &d = m_drones[drone];
    return d.hoverThrust.hoverForce().value_or(0.9 * d.pilot.nominalHoverForce());
}

void SwarmEngine::learnHoverThrust(double dt)
{
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        Drone &d = m_drones[i];
        const DroneSample &s = m_samples[i];
        const FlightState state = d.flight.state();
        if ((state == FlightState::Hovering || state == FlightState::InFormation) && s.tracked)
            d.hoverThrust.observe(s.setpoint, s.estimate, d.thrustMap, dt);
    }
}

void SwarmEngine::compensateBattery()
{
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        Drone &d = m_drones[i];
        crtp::RpytSetpoint &s = m_samples[i].setpoint;
        d.intendedThrust = s.thrust;
        const double command = d.thrustMap.commandAtSupply(s.thrust, d.telemetry.batteryVoltage);
        s.thrust = static_cast<std::uint16_t>(std::clamp(std::lround(command), 0L, 65535L));
    }
}

void SwarmEngine::applySafety(double t)
{
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        const Drone &d = m_drones[i];
        DroneSafetyInput &in = m_safetyInputs[i];
        in.state = d.flight.state();
        in.position = m_tracker.estimate(i).position;
        in.velocity = m_tracker.estimate(i).velocity;
        in.mocapAge = m_tracker.age(i, t);
        in.ackAge = t - d.lastAck;
        const radio::Telemetry &onboard = d.telemetryClient.telemetry();
        in.batteryVoltage = onboard.valid ? d.telemetry.batteryVoltage : std::numeric_limits<double>::quiet_NaN();
        in.batteryUnreadable = onboard.valid && !onboard.batteryVoltageKnown();
    }
    m_actions.clear();
    m_supervisor.evaluate(t, m_safetyInputs, m_formation.flying() ? m_formation.consecutiveRejections() : 0, m_actions);
    for (const SafetyAction &a : m_actions) {
        raise(t, a.drone, QLatin1String(eventKind(a.rule)), a.reason);
        respond(a, t);
    }
    superviseLost(t);
    checkFailures(t);
}

void SwarmEngine::respond(const SafetyAction &a, double t)
{
    const auto drone = static_cast<std::size_t>(a.drone);
    switch (a.rule) {
    case SafetyRule::MocapLost: {
        Drone &d = m_drones[drone];
        const DroneEstimate &e = m_tracker.estimate(drone);
        const bool learned = d.hoverThrust.hoverForce().has_value();
        const double hover = hoverForce(drone);
        d.pilot.blindDescent(e, hover, m_settings.safety.blindDescentThrustRatio, t);
        transition(drone, FlightState::Lost, t,
                   QStringLiteral("%1; from z = %2 m at %3 % of its %4 hover thrust (%5 N)")
                       .arg(a.reason)
                       .arg(e.position.z(), 0, 'f', 2)
                       .arg(100.0 * m_settings.safety.blindDescentThrustRatio, 0, 'f', 0)
                       .arg(learned ? QStringLiteral("learned") : QStringLiteral("nominal (less 10 %)"))
                       .arg(hover, 0, 'f', 3));
        d.flight.recordLoss(LostCause::Mocap, e.position.z(), d.lastAck);
        return;
    }
    case SafetyRule::RadioLost: {
        // Nothing reaches it now. Its firmware levels it after 0.5 s and stops the motors after
        // 2 s without setpoints; until then the engine keeps flying it (hover where it is, as
        // mocap sees it), so the first setpoint through a link that comes back is a sane one.
        Drone &d = m_drones[drone];
        const DroneEstimate &e = m_tracker.estimate(drone);
        d.pilot.hold(e.position);
        transition(drone, FlightState::Lost, t, a.reason);
        d.flight.recordLoss(LostCause::Radio, e.position.z(), d.lastAck);
        return;
    }
    default:
        break;
    }
    switch (a.response) {
    case SafetyResponse::Land:
        land(drone, t, a.reason);
        break;
    case SafetyResponse::LandAll:
        for (std::size_t i = 0; i < m_drones.size(); ++i)
            land(i, t, a.reason);
        break;
    case SafetyResponse::Stop:
        emergencyStop(drone, t, a.reason);
        break;
    case SafetyResponse::StopAll:
        for (std::size_t i = 0; i < m_drones.size(); ++i)
            emergencyStop(i, t, a.reason);
        break;
    }
}

void SwarmEngine::superviseLost(double t)
{
    const SafetySettings &s = m_settings.safety;
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        Drone &d = m_drones[i];
        if (d.flight.state() != FlightState::Lost)
            continue;
        const DroneFlight::Loss &loss = d.flight.loss();
        const DroneEstimate &e = m_tracker.estimate(i);
        const bool fresh = m_tracker.age(i, t) <= SwarmTracker::kFreshPose;
        if (loss.cause == LostCause::Mocap) {
            if (d.pilot.motorsOff()) {
                transition(i, FlightState::Crashed, t,
                           QStringLiteral("blind descent ended at the dead-reckoned floor after %1 s; motors off (not "
                                          "a controlled landing)")
                               .arg(t - loss.at, 0, 'f', 2));
                continue;
            }
            // A glimpse of the drone above where it was lost: the descent is not descending
            // (a hover thrust learned wrong, a gust, a payload dropped). Nothing can fly it blind.
            if (fresh && e.position.z() > loss.height + s.blindClimbTolerance) {
                const QString why =
                    QStringLiteral("seen at z = %1 m while blind, %2 m above its height at the loss; motors stopped")
                        .arg(e.position.z(), 0, 'f', 2)
                        .arg(e.position.z() - loss.height, 0, 'f', 2);
                raise(t, static_cast<int>(i), QStringLiteral("safety.blind_climb"), why);
                emergencyStop(i, t, why);
                continue;
            }
            if (d.flight.trackedAgain(t, fresh))
                recoverLost(
                    i, t,
                    QStringLiteral("tracking returned after %1 s blind").arg(loss.freshSince - loss.at, 0, 'f', 2));
            continue;
        }
        // Radio lost: its acks are back before its firmware cut the motors, or they are not.
        if (d.flight.radioBackInTime(d.lastAck)) {
            const double silence = d.lastAck - loss.silentSince;
            d.releaseThrustLock = d.gapRearmsThrustLock && silence > DroneFlight::kFirmwareLevelTimeout;
            recoverLost(i, t,
                        QStringLiteral("the radio answered again after %1 s, before the firmware's %2 s watchdog")
                            .arg(silence, 0, 'f', 2)
                            .arg(DroneFlight::kFirmwareStopTimeout));
            continue;
        }
        if (d.flight.firmwareStoppedMotors(t) && !d.pilot.motorsOff())
            d.pilot.off(); // its firmware has stopped (or is stopping) the motors: nothing to resume
        const bool seenDown = fresh && e.position.z() < kOnTheFloor && e.velocity.norm() < kStill;
        if (d.pilot.motorsOff() && (seenDown || d.flight.mustBeDown(t))) {
            transition(i, FlightState::Crashed, t,
                       QStringLiteral("radio silent for %1 s: its firmware's watchdog stopped the motors; %2")
                           .arg(t - loss.silentSince, 0, 'f', 2)
                           .arg(seenDown ? QStringLiteral("on the floor at z = %1 m").arg(e.position.z(), 0, 'f', 2)
                                         : QStringLiteral("it must have reached the floor")));
        }
    }
}

void SwarmEngine::recoverLost(std::size_t drone, double t, const QString &why)
{
    m_drones[drone].pilot.hold(m_tracker.estimate(drone).position);
    const QString next = m_settings.safety.mocapRecovery == MocapRecovery::Land ? QStringLiteral("then it lands")
                                                                               : QStringLiteral("then it rejoins the formation");
    transition(drone, FlightState::Hovering, t, QStringLiteral("%1; hovering where it is, %2").arg(why, next));
}

void SwarmEngine::finishRecoveries(double t)
{
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        if (!m_drones[i].flight.recoveryHoverEnded(t))
            continue; // no recovery, still hovering to recover, or the operator or a rule has decided already
        if (m_settings.safety.mocapRecovery == MocapRecovery::Land) {
            land(i, t, QStringLiteral("recovered after a loss; landing (safety.mocapRecovery)"));
        } else if (m_formation.flying()) {
            transition(i, FlightState::InFormation, t, QStringLiteral("recovered after a loss; rejoins the formation"));
            m_formationDirty = true;
        }
    }
}

void SwarmEngine::checkFailures(double t)
{
    if (!m_settings.safety.droneFailureEnabled)
        return;
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        Drone &d = m_drones[i];
        if (!isAirborne(d.flight.state()))
            continue;
        if (m_tracker.age(i, t) > SwarmTracker::kFreshPose) {
            d.failures.reset(); // nothing measured: the mocap rule judges an untracked drone
            continue;
        }
        const DroneEstimate &e = m_tracker.estimate(i);
        FlightCheckInput in;
        in.state = d.flight.state();
        in.stateSince = d.flight.since();
        in.position = e.position;
        in.velocity = e.velocity;
        in.tilt = e.tilt;
        in.referenceHeight = m_samples[i].referencePosition.z();
        in.takeOffHeight = d.takeOffFromZ;
        crtp::RpytSetpoint intended = m_samples[i].setpoint;
        intended.thrust = d.intendedThrust;
        in.commandedForce = verticalForce(intended, d.thrustMap);
        in.hoverForce = hoverForce(i);
        const std::optional<FlightFailure> failure = d.failures.check(t, in);
        if (!failure)
            continue;
        raise(t, static_cast<int>(i), QLatin1String(eventKind(failure->kind)), failure->reason);
        if (failure->kind == FlightFailure::Kind::TakeOffFailed) {
            emergencyStop(i, t, QStringLiteral("take-off failed: %1").arg(failure->reason));
        } else {
            d.pilot.off();
            transition(i, FlightState::Crashed, t, QStringLiteral("failed: %1; motors stopped").arg(failure->reason));
        }
    }
}

} // namespace swarm::engine

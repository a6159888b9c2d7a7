#include "engine/SwarmEngine.h"

#include "engine/ControlStep.h"

#include <QLoggingCategory>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace swarm::engine {

Q_LOGGING_CATEGORY(lcEngine, "swarm.engine")

namespace {

const crtp::Packet kEmptyAck; ///< the null packet 0xFF

std::vector<int> rigidBodiesOf(const EngineSettings &settings)
{
    std::vector<int> ids;
    for (const EngineDrone &d : settings.drones)
        ids.push_back(d.rigidBodyId);
    return ids;
}

radio::TelemetrySettings telemetrySettingsOf(const EngineSettings &settings)
{
    radio::TelemetrySettings t;
    t.periodMs = static_cast<std::uint16_t>(std::lround(settings.telemetryPeriod * 1000.0));
    // The per-user log TOC cache (docs/radio.md): a swarm of one firmware downloads its TOC once.
    t.tocCacheDirectory = radio::TocCache::defaultDirectory();
    return t;
}

FlightTimeouts flightTimeoutsOf(const EngineSettings &settings)
{
    FlightTimeouts f;
    f.connect = settings.connectTimeout;
    f.disarm = settings.disarmTime;
    f.arm = settings.armTimeout;
    f.restart = settings.restartTime;
    f.recovery = settings.safety.recoveryTime;
    return f;
}

} // namespace

Result<std::unique_ptr<SwarmEngine>> SwarmEngine::create(EngineSettings settings, radio::RadioLink &radio,
                                                         mocap::MocapSource &mocap)
{
    if (Status valid = settings.validate(); !valid)
        return valid.error();
    if (radio.droneCount() != settings.drones.size())
        return makeError(QStringLiteral("engine.drones"),
                         QStringLiteral("the radio link serves %1 drones, the engine was given %2")
                             .arg(radio.droneCount())
                             .arg(settings.drones.size()));
    if (Status shape = settings.formation.shape.check(static_cast<int>(settings.drones.size())); !shape)
        return shape.error();
    return std::unique_ptr<SwarmEngine>(new SwarmEngine(std::move(settings), radio, mocap));
}

SwarmEngine::SwarmEngine(EngineSettings settings, radio::RadioLink &radio, mocap::MocapSource &mocap)
    : m_settings(std::move(settings)), m_radio(radio), m_mocap(mocap), m_tracker(rigidBodiesOf(m_settings)),
      m_formation(m_settings.controller, m_settings.drones.front().vehicle, m_settings.drones.front().firmware,
                  rigidBodiesOf(m_settings)),
      m_supervisor(m_settings.safety, m_settings.drones.size()), m_preflight(m_settings.preflight, m_settings.safety),
      m_samples(m_settings.drones.size()), m_safetyInputs(m_settings.drones.size())
{
    m_formation.setSpec(m_settings.formation);
    m_obstacles.reserve(m_settings.drones.size());
    m_drones.reserve(m_settings.drones.size());
    const radio::TelemetrySettings telemetry = telemetrySettingsOf(m_settings);
    const FlightTimeouts timeouts = flightTimeoutsOf(m_settings);
    for (std::size_t i = 0; i < m_settings.drones.size(); ++i) {
        m_drones.emplace_back(m_settings.drones[i], m_settings.hoverMaxTilt, static_cast<int>(i), telemetry,
                              m_settings.safety, timeouts);
        const vehicle::FirmwareTraits traits = vehicle::traitsOf(m_settings.drones[i].firmware);
        m_drones.back().legacySupervisorPort = !traits.hasSupervisorPort;
        m_drones.back().supervisorMask = traits.supervisorInfoMask;
        m_drones.back().gapRearmsThrustLock = traits.timeoutRearmsThrustLock;
        m_drones.back().telemetry.batteryVoltage = std::numeric_limits<double>::quiet_NaN();
        m_samples[i].drone = static_cast<int>(i);
    }
    m_actions.reserve(4 * m_drones.size());
    m_readiness.resize(m_drones.size());
}

bool SwarmEngine::allDown() const
{
    for (const Drone &d : m_drones) {
        if (isAirborne(d.flight.state()) || d.flight.state() == FlightState::Lost)
            return false;
    }
    return true;
}

void SwarmEngine::tick(double t)
{
    const auto wallStart = std::chrono::steady_clock::now();
    m_timing.loopPeriod = m_lastTick < 0.0 ? 0.0 : t - m_lastTick;
    const double controlDt = controlStep(m_lastTick, t, m_settings.controlPeriod);
    m_lastTick = t;
    if (m_timing.loopPeriod > kLoopStall * m_settings.controlPeriod && !allDown()) {
        raise(t, -1, QStringLiteral("engine.loop_stall"),
              QStringLiteral("no control tick for %1 ms (period %2 ms) while drones fly")
                  .arg(1000.0 * m_timing.loopPeriod, 0, 'f', 0)
                  .arg(1000.0 * m_settings.controlPeriod, 0, 'f', 0));
    }

    m_tracker.refresh(m_mocap);
    watchGround(t);
    pollRadio(t);
    handleCommands(t);
    applySafety(t);
    advanceStates(t);
    startArmedTakeOffs(t);
    reconnectRestarted(t);
    computeSetpoints(t, controlDt);
    learnHoverThrust(controlDt);
    compensateBattery();
    if (m_emergencyRequested.exchange(false, std::memory_order_acq_rel)) {
        for (std::size_t i = 0; i < m_drones.size(); ++i)
            emergencyStop(i, t, QStringLiteral("emergency stop requested"));
    }
    send(t);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    m_timing.latency = m_tracker.hasFrame() ? t + elapsed - m_tracker.lastFrame().arrivalTime : 0.0;
    publish(t);
    publishReadiness(t);
}

void SwarmEngine::pollRadio(double t)
{
    while (m_radio.poll(m_reply)) {
        if (m_reply.drone < 0 || static_cast<std::size_t>(m_reply.drone) >= m_drones.size())
            continue;
        Drone &d = m_drones[static_cast<std::size_t>(m_reply.drone)];
        if (!m_reply.acked)
            continue;
        d.lastAck = std::max(d.lastAck, m_reply.receivedAt);
        // Every acknowledgement is a 'down' packet: the report's radio delay (thesis §6.3) pairs
        // each setpoint with the ack that answered it. An ack without payload is the drone's
        // "nothing to say", the null packet (crtp.h).
        if (m_settings.recordPackets) {
            const crtp::Packet &down = m_reply.hasPayload ? m_reply.payload : kEmptyAck;
            for (EngineObserver *o : m_observers)
                o->packetExchanged(m_reply.receivedAt, m_reply.drone, false, down);
        }
        if (!m_reply.hasPayload)
            continue;
        const auto port = m_reply.payload.port();
        if (port == crtp::Port::Supervisor || port == crtp::Port::Platform) {
            if (Result<crtp::DownlinkMessage> message = crtp::decodeDownlink(m_reply.payload)) {
                if (const auto *arming = std::get_if<crtp::ArmingReply>(&message.value()))
                    handleArmingReply(static_cast<std::size_t>(m_reply.drone), *arming, t);
            }
        }
        d.telemetryClient.handleReply(m_reply.payload, t);
    }
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        Drone &d = m_drones[i];
        const radio::Telemetry &onboard = d.telemetryClient.telemetry();
        if (onboard.valid) {
            d.telemetry.batteryVoltage = onboard.batteryVoltage;
            d.telemetry.supervisorState = onboard.supervisorBits != 0 ? int{onboard.supervisorState} : -1;
            readSupervisor(i, t);
            d.telemetry.supervisorKnown = d.supervisor.knownBits();
        }
        if (onboard.rejectedSamples > d.rejectedTelemetry) {
            // A value the firmware sent that cannot be used (radio::TelemetryBlock checks type,
            // range and finiteness); the rule it feeds falls back safe.
            raise(t, static_cast<int>(i), QStringLiteral("telemetry.rejected"), onboard.problem);
        }
        d.rejectedTelemetry = onboard.rejectedSamples; // a new connect counts from 0 again
        const radio::LinkStatistics &link = m_radio.statistics(static_cast<int>(i));
        d.telemetry.linkQuality = link.linkQuality();
        d.telemetry.ackRate = link.ackRate();
        d.telemetry.meanRetries = link.meanRetries();
        d.telemetry.packetsSent = link.acked() + link.lost();
        d.telemetry.packetsLost = link.lost();
        if (d.flight.state() != FlightState::Idle && t - d.lastTelemetryRecord >= m_settings.telemetryPeriod - 1e-9) {
            d.lastTelemetryRecord = t;
            for (EngineObserver *o : m_observers)
                o->telemetryReceived(t, static_cast<int>(i), d.telemetry);
        }
    }
}

void SwarmEngine::handleCommands(double t)
{
    if (m_commands.empty())
        return;
    m_commands.drain(m_pending);
    for (const EngineCommand &command : m_pending)
        apply(command, t);
}

std::vector<std::size_t> SwarmEngine::selected(const DroneSelection &selection) const
{
    std::vector<std::size_t> out;
    if (selection.empty()) {
        for (std::size_t i = 0; i < m_drones.size(); ++i)
            out.push_back(i);
        return out;
    }
    for (int d : selection) {
        if (d >= 0 && static_cast<std::size_t>(d) < m_drones.size())
            out.push_back(static_cast<std::size_t>(d));
    }
    return out;
}

void SwarmEngine::raise(double t, int drone, const QString &kind, const QString &message)
{
    const EngineEvent event{t, drone, kind, message};
    qCDebug(lcEngine) << t << drone << kind << message;
    for (EngineObserver *o : m_observers)
        o->eventRaised(event);
}

void SwarmEngine::transition(std::size_t drone, FlightState to, double t, const QString &reason)
{
    Drone &d = m_drones[drone];
    const FlightState from = d.flight.state();
    if (from == to)
        return;
    if (Status moved = d.flight.enter(to, t); !moved) {
        raise(t, static_cast<int>(drone), QStringLiteral("engine.transition_refused"),
              QStringLiteral("%1 (%2)").arg(moved.error().what, reason));
        return;
    }
    if (from == FlightState::InFormation)
        m_formationDirty = true;
    // An authorisation is for one sortie, from the ground to the ground.
    if (to != FlightState::Ready && !isAirborne(to))
        d.authorised = false;
    m_anyFlew = m_anyFlew || isAirborne(to);
    if (!isAirborne(to))
        d.failures.reset();
    raise(t, static_cast<int>(drone), QStringLiteral("state.%1").arg(QLatin1String(toString(to))),
          QStringLiteral("%1 -> %2: %3").arg(QLatin1String(toString(from)), QLatin1String(toString(to)), reason));
}

void SwarmEngine::emergencyStop(std::size_t drone, double t, const QString &reason)
{
    Drone &d = m_drones[drone];
    d.pilot.off();
    d.stoppedByOperator = false;
    d.cutThrustFirst = true;
    transition(drone, FlightState::Emergency, t, reason);
}

void SwarmEngine::land(std::size_t drone, double t, const QString &reason)
{
    Drone &d = m_drones[drone];
    if (!isAirborne(d.flight.state()) || d.flight.state() == FlightState::Landing)
        return;
    d.pilot.descend(m_tracker.estimate(drone), m_settings.landingSpeed, t);
    d.landingFromZ = m_tracker.estimate(drone).position.z();
    d.landingOverdue = false;
    transition(drone, FlightState::Landing, t, reason);
}

void SwarmEngine::advanceStates(double t)
{
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        Drone &d = m_drones[i];
        const DroneEstimate &e = m_tracker.estimate(i);
        const bool tracked = m_tracker.age(i, t) <= m_settings.safety.mocapTimeout;
        switch (d.flight.state()) {
        case FlightState::Connecting:
            if (d.telemetryClient.isStreaming() && tracked && trackedLongEnough(i, t)) {
                transition(i, FlightState::Ready, t, QStringLiteral("link up, telemetry streaming, tracked by mocap"));
            } else if (d.telemetryClient.isFailed()) {
                transition(i, FlightState::Idle, t,
                           QStringLiteral("connect failed: %1").arg(d.telemetryClient.lastError().toString()));
            } else if (d.flight.connectTimedOut(t)) {
                transition(i, FlightState::Idle, t,
                           QStringLiteral("connect timed out after %1 s (telemetry %2, %3)")
                               .arg(m_settings.connectTimeout)
                               .arg(QLatin1String(radio::toString(d.telemetryClient.state())),
                                    tracked ? QStringLiteral("tracked") : QStringLiteral("not tracked by mocap")));
            }
            break;
        case FlightState::TakingOff:
            if (d.pilot.climbFinished(e, m_settings.arrivalTolerance)) {
                d.pilot.hold(Eigen::Vector3d(d.pilot.target().x(), d.pilot.target().y(), d.pilot.target().z()));
                transition(i, FlightState::Hovering, t,
                           QStringLiteral("reached %1 m").arg(d.pilot.target().z(), 0, 'f', 2));
            }
            break;
        case FlightState::Landing:
            watchLanding(i, t);
            if (d.pilot.motorsOff() && d.flight.touchdownStreamed(t))
                transition(i, FlightState::Landed, t, QStringLiteral("touched down, motors off"));
            break;
        default: break;
        }
    }
    finishRecoveries(t);
    if (m_formationDirty)
        refreshFormation(t, QStringLiteral("the formation's drones changed"));
}

void SwarmEngine::joinFormation(double t)
{
    std::vector<int> members;
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        const FlightState state = m_drones[i].flight.state();
        if (state == FlightState::Hovering || state == FlightState::InFormation)
            members.push_back(static_cast<int>(i));
    }
    if (members.empty()) {
        raise(t, -1, QStringLiteral("command.refused"), QStringLiteral("go_to_formation: no drone is hovering"));
        return;
    }
    if (Status assigned =
            m_formation.assign(members, m_tracker.estimates(), t, m_settings.safety.leaderLoss == LeaderLoss::Promote);
        !assigned) {
        raise(t, -1, QStringLiteral("command.refused"),
              QStringLiteral("go_to_formation: %1").arg(assigned.error().toString()));
        return;
    }
    for (int drone : members)
        transition(static_cast<std::size_t>(drone), FlightState::InFormation, t, QStringLiteral("go to formation"));
    m_formationDirty = false;
}

void SwarmEngine::refreshFormation(double t, const QString &why)
{
    m_formationDirty = false;
    std::vector<int> members;
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        if (m_drones[i].flight.state() == FlightState::InFormation)
            members.push_back(static_cast<int>(i));
    }
    if (members == m_formation.members())
        return;
    if (members.empty()) {
        m_formation.clear();
        return;
    }
    const int leaderBefore = m_formation.leaderDrone();
    const bool promote = m_settings.safety.leaderLoss == LeaderLoss::Promote;
    if (Status assigned = m_formation.assign(members, m_tracker.estimates(), t, promote); !assigned) {
        // The remaining drones cannot fly this formation: without their leader they land (the
        // mission's safety.leaderLoss); else (too few for the shape) they hold and the operator decides.
        m_formation.clear();
        const bool leaderless = !promote && assigned.error().where.startsWith(QStringLiteral("formation.leader"));
        for (int drone : members) {
            const auto i = static_cast<std::size_t>(drone);
            const QString reason =
                QStringLiteral("%1; the formation cannot be re-assigned: %2").arg(why, assigned.error().toString());
            m_drones[i].pilot.hold(m_tracker.estimate(i).position);
            transition(i, FlightState::Hovering, t, reason);
            if (leaderless)
                land(i, t, reason);
        }
        return;
    }
    raise(t, -1, QStringLiteral("formation.reassigned"),
          QStringLiteral("%1; %2 drones re-assigned to the slots").arg(why).arg(members.size()));
    if (leaderBefore >= 0 && m_formation.leaderDrone() != leaderBefore)
        raise(t, m_formation.leaderDrone(), QStringLiteral("formation.leader_promoted"),
              QStringLiteral("drone %1 left the formation; drone %2 leads it now")
                  .arg(leaderBefore)
                  .arg(m_formation.leaderDrone()));
}

void SwarmEngine::collectObstacles()
{
    // The formation's safety filter steers only the members; the rest of the swarm in the air
    // (taking off, hovering, landing, or lost and still coming down) it keeps them clear of, at
    // the last estimate (docs/controller.md, "Collision safety").
    m_obstacles.clear();
    const std::vector<int> &members = m_formation.members();
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        const FlightState state = m_drones[i].flight.state();
        const DroneEstimate &e = m_tracker.estimate(i);
        if ((!isAirborne(state) && state != FlightState::Lost) || !e.valid
            || std::find(members.begin(), members.end(), static_cast<int>(i)) != members.end())
            continue;
        m_obstacles.push_back({e.position, e.velocity});
    }
}

void SwarmEngine::computeSetpoints(double t, double dt)
{
    m_timing.controllerTime = 0.0;
    m_timing.residual = 0.0;
    m_timing.solverStatus = "idle";
    m_timing.shareMessages = 0;
    m_timing.sharesLost = 0;
    if (m_formation.flying()) {
        collectObstacles();
        const FormationTick &tick = m_formation.step(t, dt, m_tracker.estimates(), m_obstacles);
        m_timing.controllerTime = tick.solveMicroseconds * 1e-6;
        m_timing.residual = tick.report.optimalityResidual;
        m_timing.shareMessages = tick.shareMessages;
        m_timing.sharesLost = tick.sharesLost;
        m_timing.solverStatus = tick.fallback ? "rejected" : control::toString(tick.report.status);
        if (m_formation.settings().kind == control::ControllerKind::HoverPid)
            m_timing.solverStatus = "pid";
        const std::vector<int> &members = m_formation.members();
        for (std::size_t k = 0; k < members.size(); ++k) {
            DroneSample &s = m_samples[static_cast<std::size_t>(members[k])];
            s.setpoint = m_formation.setpoint(k);
            s.referencePosition = m_formation.reference(k).position;
            s.referenceVelocity = m_formation.reference(k).velocity;
        }
    }
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        Drone &d = m_drones[i];
        DroneSample &s = m_samples[i];
        s.estimate = m_tracker.estimate(i);
        s.state = d.flight.state();
        s.tracked = m_tracker.age(i, t) <= m_settings.safety.mocapTimeout;
        if (s.state == FlightState::InFormation)
            continue;
        s.setpoint = d.pilot.update(t, dt, s.estimate);
        const bool piloted = isAirborne(s.state) || s.state == FlightState::Lost;
        s.referencePosition = piloted ? d.pilot.target() : s.estimate.position;
        s.referenceVelocity = piloted ? d.pilot.targetVelocity() : Eigen::Vector3d::Zero();
    }
}

void SwarmEngine::send(double t)
{
    for (std::size_t i = 0; i < m_drones.size(); ++i) {
        Drone &d = m_drones[i];
        const int index = static_cast<int>(i);
        crtp::Packet packet;
        switch (d.flight.state()) {
        case FlightState::Idle: continue;
        case FlightState::Connecting:
        case FlightState::Ready:
        case FlightState::Landed:
            // Something must go out every tick so the drone's replies can ride on the acks. On
            // the ground that is a zero-thrust setpoint: it also releases the RPYT thrust lock
            // before a take-off, and keeps old firmware from re-arming it after a gap.
            if (std::optional<crtp::Packet> request = d.telemetryClient.nextRequest(t))
                packet = *request;
            else if (d.flight.state() != FlightState::Connecting)
                packet = crtp::encode(crtp::UplinkMessage{crtp::RpytSetpoint{}});
            break;
        case FlightState::Emergency:
        case FlightState::Crashed:
            // Whatever brought it down, its motors stay stopped until it is connected again: by
            // the stop setpoint after the operator's Stop, else by the emergency stop, which
            // also locks the supervisor.
            if (d.cutThrustFirst || d.stoppedByOperator) {
                const crtp::Packet stop = crtp::encode(crtp::UplinkMessage{crtp::StopSetpoint{}});
                if (d.stoppedByOperator) {
                    packet = stop;
                    break;
                }
                sendNow(i, stop, t);
            }
            d.cutThrustFirst = false;
            packet = crtp::encode(crtp::UplinkMessage{crtp::EmergencyStop{d.legacySupervisorPort}});
            break;
        case FlightState::TakingOff:
        case FlightState::Hovering:
        case FlightState::InFormation:
        case FlightState::Landing:
        case FlightState::Lost:
            if (d.releaseThrustLock) {
                // One tick (10 ms) without thrust costs the drone about half a millimetre.
                packet = crtp::encode(crtp::UplinkMessage{crtp::RpytSetpoint{}});
                d.releaseThrustLock = false;
                break;
            }
            packet = crtp::encode(crtp::UplinkMessage{m_samples[i].setpoint});
            break;
        }
        m_radio.send(index, packet);
        if (m_settings.recordPackets) {
            for (EngineObserver *o : m_observers)
                o->packetExchanged(t, index, true, packet);
        }
    }
}

void SwarmEngine::publish(double t)
{
    m_timing.tick = m_tickCount++;
    m_timing.t = t;
    for (EngineObserver *o : m_observers)
        o->tickCompleted(m_timing, m_samples);
}

} // namespace swarm::engine

#include "session/MissionScript.h"

#include "mission/MissionNames.h"

namespace swarm::session {

namespace {

using engine::FlightState;
using Kind = mission::Phase::Kind;

bool every(const engine::SwarmEngine &engine, bool (*test)(FlightState))
{
    for (std::size_t i = 0; i < engine.droneCount(); ++i) {
        if (!test(engine.state(i)))
            return false;
    }
    return true;
}

bool readyOrGone(FlightState s)
{
    return s == FlightState::Ready || s == FlightState::Emergency || s == FlightState::Lost || s == FlightState::Crashed;
}
bool upOrGone(FlightState s) { return s == FlightState::Hovering || s == FlightState::InFormation || !engine::isAirborne(s); }
bool anyAirborne(const engine::SwarmEngine &engine) { return !every(engine, [](FlightState s) { return !engine::isAirborne(s); }); }

} // namespace

MissionScript::MissionScript(const mission::Mission &mission, std::shared_ptr<TakeOffGate> gate)
    : m_mission(mission), m_gate(std::move(gate)), m_gateStage(m_gate ? Gate::Shut : Gate::Passed)
{
}

double MissionScript::plannedDuration() const
{
    double total = 0.0;
    for (const mission::Phase &p : m_mission.phases)
        total += p.duration;
    return total;
}

void MissionScript::phaseEvent(double t, engine::SwarmEngine &engine, const QString &what)
{
    engine.recordEvent(t, -1, QStringLiteral("mission.phase"), what);
}

void MissionScript::fail(double t, engine::SwarmEngine &engine, const QString &why)
{
    m_failure = why;
    engine.recordEvent(t, -1, QStringLiteral("mission.failed"), why);
    engine.commands().push(engine::LandCommand{});
    m_phase = static_cast<int>(m_mission.phases.size());
}

void MissionScript::start(int phase, double t, engine::SwarmEngine &engine)
{
    m_phase = phase;
    m_phaseStart = t;
    if (phase >= static_cast<int>(m_mission.phases.size())) {
        phaseEvent(t, engine, QStringLiteral("done"));
        return;
    }
    const mission::Phase &p = m_mission.phases[static_cast<std::size_t>(phase)];
    phaseEvent(t, engine, QStringLiteral("%1 (phase %2, %3 s)").arg(mission::phaseKindName(p.kind)).arg(phase).arg(p.duration));
    switch (p.kind) {
    case Kind::TakeOff:
        engine.commands().push(engine::TakeOffCommand{m_flyers, p.height});
        break;
    case Kind::GoToFormation:
        engine.commands().push(engine::GoToFormationCommand{});
        break;
    case Kind::Trajectory: {
        engine::MoveFormationCommand move;
        move.kind = engine::MoveFormationCommand::Kind::Trajectory;
        move.trajectory = p.trajectory;
        move.duration = p.duration;
        engine.commands().push(move);
        break;
    }
    case Kind::ChangeFormation:
        engine.commands().push(engine::ChangeFormationCommand{p.formation});
        break;
    case Kind::Hold:
        engine.commands().push(engine::HoldCommand{});
        break;
    case Kind::Land:
        engine.commands().push(engine::LandCommand{});
        break;
    }
}

bool MissionScript::phaseDone(double t, const engine::SwarmEngine &engine)
{
    const double elapsed = t - m_phaseStart;
    if (m_phase == -1) {
        // Before the operator's gate a drone that never got ready is not waited for beyond the
        // connect timeout: it is on the checklist with the checks it fails.
        if (m_gate && elapsed >= engine.settings().connectTimeout + kPreflight)
            return true;
        if (!every(engine, readyOrGone)) {
            m_readySince = -1.0;
            return false;
        }
        if (m_readySince < 0.0)
            m_readySince = t;
        return t - m_readySince >= kPreflight;
    }
    const mission::Phase &p = m_mission.phases[static_cast<std::size_t>(m_phase)];
    switch (p.kind) {
    case Kind::TakeOff:
        return elapsed >= p.duration && every(engine, upOrGone);
    case Kind::Land:
        return engine.allDown() && every(engine, [](FlightState s) { return s != FlightState::Landing; });
    default:
        return elapsed >= p.duration;
    }
}

void MissionScript::passGate(double t, engine::SwarmEngine &engine)
{
    if (m_gateStage == Gate::Asking) {
        const std::optional<engine::DroneSelection> answer = m_gate->answer();
        if (!answer)
            return; // the swarm waits on the ground, streaming its zero-thrust setpoints
        if (answer->empty()) {
            m_gateStage = Gate::Passed;
            fail(t, engine, QStringLiteral("the operator authorised no drone"));
            return;
        }
        // The engine runs the checks again on the command: a drone that failed since the
        // checklist (a dongle unplugged, Motive gone) is refused with its reason.
        engine.commands().push(engine::AuthoriseCommand{*answer});
        m_gateStage = Gate::Authorising;
        return;
    }
    // The command was applied in the tick before this update.
    m_gateStage = Gate::Passed;
    for (std::size_t i = 0; i < engine.droneCount(); ++i) {
        if (engine.authorised(i))
            m_flyers.push_back(static_cast<int>(i));
    }
    const int needed = std::max(1, m_mission.preflight.minDrones);
    if (static_cast<int>(m_flyers.size()) < needed) {
        fail(t, engine, QStringLiteral("%1 of %2 drones authorised, %3 needed (preflight.minDrones)")
                            .arg(m_flyers.size()).arg(engine.droneCount()).arg(needed));
        return;
    }
    start(0, t, engine);
}

void MissionScript::update(double t, engine::SwarmEngine &engine)
{
    if (m_finished)
        return;
    if (m_phase == -2) {
        phaseEvent(t, engine, QStringLiteral("connect"));
        engine.commands().push(engine::ConnectCommand{});
        m_phase = -1;
        m_phaseStart = t;
        return;
    }
    const int phases = static_cast<int>(m_mission.phases.size());
    if (m_phase >= phases) {
        // Done (or failed): over once nothing flies and the landed drones are disarmed.
        m_finished = engine.allDown() && every(engine, [](FlightState s) { return s != FlightState::Landing; });
        return;
    }
    if (m_gateStage == Gate::Asking || m_gateStage == Gate::Authorising) {
        passGate(t, engine);
        return;
    }
    if (phaseDone(t, engine)) {
        if (m_phase == -1 && m_gateStage == Gate::Shut) {
            std::vector<DroneCheck> checks;
            phaseEvent(t, engine, QStringLiteral("pre-flight checklist to the operator"));
            for (std::size_t i = 0; i < engine.droneCount(); ++i) {
                checks.push_back({engine.state(i), engine.preflight(i, t)});
                const engine::PreflightReport &report = checks.back().report;
                // The checklist the operator decided on, in the run's events.
                engine.recordEvent(t, static_cast<int>(i), report.passed() ? QStringLiteral("preflight.passed") : QStringLiteral("preflight.failed"),
                                   report.summary());
            }
            m_gate->post(std::move(checks));
            m_gateStage = Gate::Asking;
            return;
        }
        if (m_phase == -1 && every(engine, [](FlightState s) { return s != FlightState::Ready; })) {
            fail(t, engine, QStringLiteral("no drone connected"));
            return;
        }
        start(m_phase + 1, t, engine);
        return;
    }
    const double allowed = m_phase == -1 ? m_mission.phases.empty() ? 0.0 : kGrace
                                         : m_mission.phases[static_cast<std::size_t>(m_phase)].duration + kGrace;
    if (t - m_phaseStart > allowed) {
        fail(t, engine, QStringLiteral("%1 did not finish within %2 s")
                            .arg(m_phase == -1 ? QStringLiteral("connect") : mission::phaseKindName(m_mission.phases[static_cast<std::size_t>(m_phase)].kind))
                            .arg(allowed));
        return;
    }
    // Everything came down before the script ended (safety rules): nothing left to fly, and the
    // mission did not play to its end.
    if (m_phase >= 0 && m_mission.phases[static_cast<std::size_t>(m_phase)].kind != Kind::TakeOff && !anyAirborne(engine)
        && engine.allDown()) {
        const QString phase = mission::phaseKindName(m_mission.phases[static_cast<std::size_t>(m_phase)].kind);
        m_failure = QStringLiteral("ended early at %1 s, in phase %2 (%3) of %4: no drone is flying any more")
                        .arg(t, 0, 'f', 1).arg(m_phase).arg(phase).arg(phases);
        engine.recordEvent(t, -1, QStringLiteral("mission.ended_early"), m_failure);
        m_endedEarly = true;
        m_phase = phases;
    }
}

} // namespace swarm::session

#include "session/SimulatedSession.h"

#include "session/EngineConfiguration.h"
#include "session/WorldSetup.h"

#include <chrono>

namespace swarm::session {

SimulatedSession::SimulatedSession(const mission::Mission &mission, const SessionOptions &options)
    : m_mission(mission), m_options(options), m_script(mission, options.takeOffGate)
{
}

SimulatedSession::~SimulatedSession()
{
    if (m_runner)
        m_runner->stop();
}

Result<std::unique_ptr<SimulatedSession>> SimulatedSession::create(const mission::Mission &asked, const SessionOptions &options)
{
    // The mission as flown: the options' overrides are part of what the run store records.
    mission::Mission mission = asked;
    if (options.seed)
        mission.simulation.seed = *options.seed;
    if (options.safety)
        mission.safety = *options.safety;
    if (Status valid = mission.validate(mission.name); !valid)
        return valid.error();
    std::unique_ptr<SimulatedSession> s(new SimulatedSession(mission, options));
    const sim::SimulationSettings world = simulationSettings(mission.simulation);
    s->m_world = std::make_unique<sim::SimulatedWorld>(droneSetups(mission), world);
    for (std::size_t i = 0; i < mission.faults.size(); ++i) {
        if (Status scheduled = s->m_world->schedule(simulatedFault(mission.faults[i])); !scheduled)
            return Error{QStringLiteral("%1: faults[%2]").arg(mission.name).arg(i), scheduled.error().toString()};
    }
    engine::EngineSettings settings = engineSettingsFor(mission);
    settings.recordPackets = options.recordPackets;
    Result<std::unique_ptr<engine::SwarmEngine>> engine =
        engine::SwarmEngine::create(std::move(settings), s->m_world->radio(), s->m_world->mocap());
    if (!engine)
        return engine.error();
    s->m_engine = std::move(engine).value();

    if (options.store)
        s->m_record.shareStore(options.store);
    if (!options.databasePath.isEmpty() || options.store) {
        const QJsonObject simulation{{QStringLiteral("seed"), static_cast<double>(world.seed)}};
        if (Status recording = s->m_record.begin(options.databasePath, mission, *s->m_engine, QStringLiteral("simulation"),
                                                 options.realTime, simulation);
            !recording)
            return recording.error();
    }
    sim::SimulatedWorld *w = s->m_world.get();
    s->m_runner = std::make_unique<engine::EngineRunner>(*s->m_engine, [w](double t) { w->advanceTo(t); });
    return s;
}

bool SimulatedSession::afterTick(double t, const std::function<void(double)> &progress)
{
    if (m_options.injectedRejections > 0 && !m_rejectionsInjected && t >= m_options.rejectAt) {
        m_rejectionsInjected = true;
        m_engine->injectControllerRejections(m_options.injectedRejections);
        m_engine->recordEvent(t, -1, QStringLiteral("fault.controller"),
            QStringLiteral("fault drill: the next %1 controller steps are rejected").arg(m_options.injectedRejections));
    }
    if (m_playScript)
        m_script.update(t, *m_engine);
    if (progress && t - m_lastProgress >= 0.1) {
        m_lastProgress = t;
        progress(std::min(1.0, t / std::max(1.0, m_script.plannedDuration() + 2.0)));
    }
    return m_playScript && m_script.finished();
}

SessionResult SimulatedSession::run(const std::function<void(double)> &progress)
{
    m_started = std::chrono::steady_clock::now();
    const double limit = m_script.plannedDuration() + 3.0 * MissionScript::kGrace + m_engine->settings().connectTimeout;
    const auto after = [this, progress](double t) { return afterTick(t, progress); };
    if (m_options.realTime) {
        m_runner->startRealTime([after, limit](double t) { return after(t) || t > limit; });
        while (!m_runner->waitFinished(std::chrono::milliseconds(200))) {
        }
        m_runner->stop();
    } else {
        m_runner->runVirtual(limit, after);
    }
    if (progress)
        progress(1.0);
    SessionResult r = finish();
    if (!m_script.finished())
        r.failure = QStringLiteral("the mission did not end within %1 s").arg(limit);
    return r;
}

void SimulatedSession::start(bool playScript)
{
    m_playScript = playScript;
    m_started = std::chrono::steady_clock::now();
    m_runner->startRealTime([this](double t) { return afterTick(t, {}); });
}

SessionResult SimulatedSession::finish()
{
    m_runner->stop();
    SessionResult r;
    r.runId = m_record.runId();
    r.completed = m_script.finished() && !m_script.failed();
    r.failure = m_script.failure();
    r.endedEarly = m_script.endedEarly();
    r.runSeconds = m_runner->time();
    m_record.conclude(*m_engine, r.runSeconds, m_abortReason, m_playScript, r);
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_started).count();
    return r;
}

} // namespace swarm::session

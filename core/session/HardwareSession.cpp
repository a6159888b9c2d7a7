#include "session/HardwareSession.h"

#include "radio/CrazyradioScanner.h"
#include "session/EngineConfiguration.h"

#include <set>

namespace swarm::session {

HardwareSession::HardwareSession(const mission::Mission &mission, const HardwareOptions &options)
    : m_mission(mission), m_options(options), m_epoch(std::chrono::steady_clock::now()), m_script(mission, options.takeOffGate)
{
}

HardwareSession::~HardwareSession()
{
    stopAll();
}

Result<std::unique_ptr<radio::CrazyradioLink>> HardwareSession::openRadio(const mission::Mission &mission,
                                                                          const HardwareOptions &options,
                                                                          std::shared_ptr<const Clock> clock)
{
    std::vector<radio::RadioUri> uris;
    for (const mission::DroneEntry &d : mission.drones)
        uris.push_back(d.uri);
    if (options.transports) {
        auto link = radio::CrazyradioLink::create(uris, options.transports, options.radio, std::move(clock));
        if (link)
            link.value()->start();
        return link;
    }
    // Before libusb opens anything: a missing dongle is the most common mistake, so name the drone
    // whose URI asks for it and how many there are (dongle indices count the radios that are not
    // in their bootloader, as CrazyradioLink::open does).
    Result<radio::CrazyradioScan> scan = radio::scanCrazyradiosWithNote();
    if (!scan)
        return scan.error();
    int usable = 0;
    for (const radio::CrazyradioInfo &info : scan.value().radios)
        usable += info.bootloader ? 0 : 1;
    std::set<int> reported;
    for (const radio::RadioUri &uri : uris) {
        if (uri.dongleIndex < usable || !reported.insert(uri.dongleIndex).second)
            continue;
        const QString found = usable == 0 ? QStringLiteral("found none") : QStringLiteral("found %1").arg(usable);
        const QString note = scan.value().note.isEmpty() ? QString() : QStringLiteral(", %1").arg(scan.value().note);
        return makeError(uri.toString(), QStringLiteral("no Crazyradio with index %1 (%2%3); run swarmstation-cli radios")
                                             .arg(uri.dongleIndex).arg(found, note));
    }
    return radio::CrazyradioLink::open(uris, options.radio, std::move(clock));
}

Result<std::unique_ptr<HardwareSession>> HardwareSession::create(const mission::Mission &asked, const HardwareOptions &options)
{
    mission::Mission mission = asked;
    if (options.safety)
        mission.safety = *options.safety;
    if (Status valid = mission.validate(mission.name); !valid)
        return valid.error();
    // Scheduled faults are drills of the simulated world (a motor that loses thrust, a mocap
    // blackout): on hardware they cannot be injected, and ignoring them would fly a different
    // mission than the file says. The "simulation" section (physics rate, mocap noise, seed) is
    // ignored without a word: it describes the simulated world and nothing of it applies here.
    if (!mission.faults.empty())
        return makeError(QStringLiteral("%1: faults").arg(mission.name),
                         QStringLiteral("%1 scheduled fault(s): faults exist only in simulation; remove \"faults\" to "
                                        "fly this mission on hardware")
                             .arg(mission.faults.size()));

    std::unique_ptr<HardwareSession> s(new HardwareSession(mission, options));
    const auto clock = std::make_shared<const SteadyClock>(s->m_epoch);

    auto link = openRadio(mission, options, clock);
    if (!link)
        return link.error();
    s->m_radio = std::move(link).value();

    s->m_mocap = std::make_unique<mocap::NatNetClient>(options.mocap, clock);
    if (Status started = s->m_mocap->start(); !started)
        return started.error();

    engine::EngineSettings settings = engineSettingsFor(mission);
    settings.recordPackets = options.recordPackets;
    auto engine = engine::SwarmEngine::create(std::move(settings), *s->m_radio, *s->m_mocap);
    if (!engine)
        return engine.error();
    s->m_engine = std::move(engine).value();

    if (!options.databasePath.isEmpty()) {
        if (Status recording = s->m_record.begin(options.databasePath, mission, *s->m_engine, QStringLiteral("hardware"), true);
            !recording)
            return recording.error();
    }
    // The world moves by itself: nothing to catch up before a tick.
    s->m_runner = std::make_unique<engine::EngineRunner>(*s->m_engine, engine::EngineRunner::CatchUp{});
    return s;
}

void HardwareSession::start(bool playScript)
{
    m_playScript = playScript;
    m_started = std::chrono::steady_clock::now();
    m_runner->startRealTime(
        [this](double t) {
            if (m_playScript)
                m_script.update(t, *m_engine);
            return m_playScript && m_script.finished();
        },
        m_epoch);
}

void HardwareSession::stopAll()
{
    // The engine first (it sends through the link and reads the client), then the producers.
    if (m_runner)
        (void)m_runner->stop();
    if (m_mocap)
        m_mocap->stop();
    if (m_radio)
        (void)m_radio->stop(m_options.radioStopTimeout);
}

SessionResult HardwareSession::finish()
{
    stopAll();
    SessionResult r;
    r.runId = m_record.runId();
    r.completed = m_script.finished() && !m_script.failed();
    r.endedEarly = m_script.endedEarly();
    r.failure = m_script.failure();
    r.runSeconds = m_runner->time();
    m_record.conclude(*m_engine, r.runSeconds, m_abortReason, m_playScript, r);
    const auto since = m_started == std::chrono::steady_clock::time_point{} ? m_epoch : m_started;
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
    return r;
}

} // namespace swarm::session

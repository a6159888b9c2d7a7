#include "session/RecordedRun.h"

#include <QJsonDocument>

namespace swarm::session {

RecordedRun::~RecordedRun()
{
    m_store.close();
}

Status RecordedRun::begin(const QString &databasePath, const mission::Mission &mission, engine::SwarmEngine &engine,
                          const QString &backend, bool realTime, QJsonObject parameters)
{
    Q_ASSERT(!m_store.isOpen());
    if (Status opened = m_store.open(databasePath); !opened)
        return opened.error();
    const QJsonObject missionJson = mission.toJsonObject();
    parameters.insert(QStringLiteral("controller"), missionJson.value(QStringLiteral("controller")));
    parameters.insert(QStringLiteral("safety"), missionJson.value(QStringLiteral("safety")));
    parameters.insert(QStringLiteral("control_period_s"), engine.settings().controlPeriod);
    parameters.insert(QStringLiteral("real_time"), realTime);
    parameters.insert(QStringLiteral("backend"), backend);
    log::RunInfo info;
    info.missionName = mission.name;
    info.missionJson = QString::fromUtf8(mission.toJson());
    info.controller = mission.controller.kind == mission::ControllerKind::CentralizedMpc ? QStringLiteral("cgmres-mpc")
                                                                                         : QStringLiteral("hover-pid");
    info.parametersJson = QString::fromUtf8(QJsonDocument(parameters).toJson(QJsonDocument::Compact));
    info.softwareVersion = QStringLiteral(SWARM_VERSION);
    std::vector<log::DroneInfo> drones;
    for (std::size_t i = 0; i < mission.drones.size(); ++i) {
        const mission::DroneEntry &d = mission.drones[i];
        drones.push_back({static_cast<int>(i), d.name, d.uri.toString(), d.rigidBodyId});
    }
    Result<qint64> run = m_store.startRun(info, drones);
    if (!run)
        return run.error();
    m_runId = run.value();
    m_recorder = std::make_unique<RunRecorder>(m_store);
    engine.addObserver(m_recorder.get());
    return Done{};
}

std::optional<QString> RecordedRun::abortReason(const QString &operatorReason, bool playScript, const SessionResult &result)
{
    // A mission cut short (Ctrl-C) or whose script did not play to its end (a phase that
    // overran) leaves an aborted run, with the reason as its last event.
    if (!operatorReason.isEmpty())
        return operatorReason;
    if (playScript && !result.completed)
        return result.failure.isEmpty() ? QStringLiteral("stopped before the mission's script ended") : result.failure;
    return std::nullopt;
}

void RecordedRun::end(engine::SwarmEngine &engine, double t, const std::optional<QString> &abortedBecause, SessionResult &result)
{
    if (!m_store.isOpen() || m_ended)
        return;
    m_ended = true;
    if (abortedBecause)
        engine.recordEvent(t, -1, QStringLiteral("run.aborted"), *abortedBecause);
    (void)m_store.finishRun(abortedBecause ? log::RunStatus::Aborted : log::RunStatus::Finished);
    result.storeStats = m_store.stats();
}

} // namespace swarm::session

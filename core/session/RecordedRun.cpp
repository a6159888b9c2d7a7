#include "session/RecordedRun.h"

#include <QJsonDocument>

namespace swarm::session {

namespace {

/// The runs table's `controller` (docs/run-store.md): the two controllers older stores hold keep
/// their names ('cgmres-mpc', 'hover-pid'), the others are named as in mission files.
QString recordedControllerName(control::ControllerKind kind)
{
    switch (kind) {
    case control::ControllerKind::CentralizedMpc: return QStringLiteral("cgmres-mpc");
    case control::ControllerKind::HoverPid: return QStringLiteral("hover-pid");
    case control::ControllerKind::DecentralizedMpc:
    case control::ControllerKind::PotentialField:
    case control::ControllerKind::Consensus: break;
    }
    return control::controllerKindName(kind);
}

} // namespace

RecordedRun::~RecordedRun()
{
    m_store.close();
}

Status RecordedRun::begin(const QString &databasePath, const mission::Mission &mission, engine::SwarmEngine &engine,
                          const QString &backend, bool realTime, QJsonObject parameters)
{
    Q_ASSERT(!m_store.isOpen());
    m_droneNames.clear();
    for (const mission::DroneEntry &d : mission.drones)
        m_droneNames << d.name;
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
    info.controller = recordedControllerName(mission.controller.kind);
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

std::optional<QString> RecordedRun::abortReason(const QString &operatorReason, bool playScript, const SessionResult &result) const
{
    // A mission cut short (Ctrl-C), whose script did not play to its end (a phase that overran,
    // every drone down early), or a drone that did not land leaves an aborted run, with the
    // reasons as its last event.
    QStringList reasons;
    if (!operatorReason.isEmpty())
        reasons << operatorReason;
    if (playScript && !result.completed)
        reasons << (result.failure.isEmpty() ? QStringLiteral("stopped before the mission's script ended") : result.failure);
    QStringList notLanded;
    for (std::size_t i = 0; i < result.finalStates.size(); ++i) {
        if (!engine::endedWell(result.finalStates[i])) {
            const QString name = static_cast<qsizetype>(i) < m_droneNames.size() ? m_droneNames[static_cast<qsizetype>(i)]
                                                                                 : QStringLiteral("drone %1").arg(i);
            notLanded << name + QLatin1Char(' ') + QLatin1String(engine::toString(result.finalStates[i]));
        }
    }
    if (!notLanded.isEmpty())
        reasons << QStringLiteral("not every drone landed: %1").arg(notLanded.join(QStringLiteral(", ")));
    if (reasons.isEmpty())
        return std::nullopt;
    return reasons.join(QStringLiteral("; "));
}

void RecordedRun::conclude(engine::SwarmEngine &engine, double t, const QString &operatorReason, bool playScript, SessionResult &result)
{
    result.finalStates.clear();
    result.allLanded = true;
    for (std::size_t i = 0; i < engine.droneCount(); ++i) {
        result.finalStates.push_back(engine.state(i));
        result.allLanded = result.allLanded && engine::endedWell(engine.state(i));
    }
    result.flew = engine.anyFlew();
    const std::optional<QString> aborted = abortReason(operatorReason, playScript, result);
    result.finished = !aborted;
    result.abortReason = aborted.value_or(QString());
    end(engine, t, aborted, result);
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

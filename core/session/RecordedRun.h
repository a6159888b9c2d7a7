#pragma once

#include "engine/SwarmEngine.h"
#include "log/RunStore.h"
#include "mission/Mission.h"
#include "session/RunRecorder.h"
#include "session/SessionResult.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>

namespace swarm::session {

/// The run store side of a flight session, the same for the simulated world and hardware: the
/// store, the run with its mission, drones and parameters (docs/run-store.md, runs.parameters),
/// the recorder on the engine, and the run's end (finished or aborted with the reason).
class RecordedRun
{
public:
    RecordedRun() = default;
    ~RecordedRun();
    RecordedRun(const RecordedRun &) = delete;
    RecordedRun &operator=(const RecordedRun &) = delete;

    /// Opens the store at `databasePath`, starts the run of `mission` flown by `engine` and
    /// records the engine from then on. `parameters` gets what every run stores (controller,
    /// safety, control period, real_time, backend: "simulation" or "hardware") on top of what the
    /// backend adds (the simulation's seed).
    Status begin(const QString &databasePath, const mission::Mission &mission, engine::SwarmEngine &engine,
                 const QString &backend, bool realTime, QJsonObject parameters = {});
    /// Records into `store`, already open, instead of opening databasePath in begin(); the store
    /// stays open after the run. A study's worker records its cells one after the other into one
    /// store it opened before any cell flew: RunStore::open marks every run then 'running' in the
    /// file as aborted, so a cell must not open the file while another cell's run is live.
    void shareStore(std::shared_ptr<log::RunStore> store);
    bool recording() const { return m_store->isOpen(); }
    log::RunStore &store() { return *m_store; }
    qint64 runId() const { return m_runId; }

    /// The outcome of a flight at its end, into `result` (whose completed and failure the session
    /// set): the final states, allLanded, flew, finished and abortReason; then ends the run.
    /// A run is finished only when the script (if one played) completed and every drone's flight
    /// ended well; otherwise it is aborted with, as its last event, the operator's reason
    /// (markAborted), the script's failure, or the drones that did not land.
    void conclude(engine::SwarmEngine &engine, double t, const QString &operatorReason, bool playScript, SessionResult &result);

private:
    std::optional<QString> abortReason(const QString &operatorReason, bool playScript, const SessionResult &result) const;
    /// Ends the run once (later calls do nothing): an aborted run gets `abortedBecause` as its last
    /// event, "run.aborted" at run time t, before the status is written. Fills result.storeStats.
    void end(engine::SwarmEngine &engine, double t, const std::optional<QString> &abortedBecause, SessionResult &result);

    std::shared_ptr<log::RunStore> m_store = std::make_shared<log::RunStore>();
    bool m_shared = false;
    log::RunStoreStats m_statsAtBegin; ///< a shared store's counts before this run
    std::unique_ptr<RunRecorder> m_recorder;
    qint64 m_runId = 0;
    QStringList m_droneNames;
    bool m_ended = false;
};

} // namespace swarm::session

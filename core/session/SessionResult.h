#pragma once

#include "engine/FlightState.h"
#include "log/RunStore.h"

#include <QJsonObject>
#include <QString>

#include <vector>

namespace swarm::session {

/// What a flown mission left behind (simulated or on hardware).
struct SessionResult
{
    qint64 runId = 0;              ///< 0 when nothing was recorded
    bool completed = false;        ///< the script ran to its end (not failed, not timed out, not cut short)
    /// Every drone's flight ended well: landed under control, or never took off
    /// (engine::endedWell; the run's metrics judge the stored states by the same rule).
    bool allLanded = false;
    bool flew = false;             ///< some drone took off
    bool finished = false;         ///< the run is stored finished: completed and every drone landed
    QString abortReason;           ///< why it is stored aborted (the run's last event), if it is
    /// The safety rules brought every drone down before the last phase (MissionScript::endedEarly);
    /// the script has failed then, with the reason in `failure`.
    bool endedEarly = false;
    QString failure;               ///< why the script failed, if it did
    double runSeconds = 0.0;       ///< run-clock seconds at the last tick: virtual in simulation, real on hardware
    double wallSeconds = 0.0;
    log::RunStoreStats storeStats;
    std::vector<engine::FlightState> finalStates;
    /// The process exit code of a flight (swarmstation-cli): 0 finished, 1 flew but did not
    /// finish, 2 nothing flew.
    int exitCode() const { return finished ? 0 : flew ? 1 : 2; }
    QJsonObject toJson() const;
};

} // namespace swarm::session

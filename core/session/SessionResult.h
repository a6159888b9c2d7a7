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
    bool completed = false;        ///< the script ran to its end (not failed, not timed out)
    bool allLanded = false;        ///< every drone ended on the ground: landed, or stopped
    /// The safety rules brought every drone down before the last phase (MissionScript::endedEarly);
    /// `completed` stays true then, since the script itself did not fail.
    bool endedEarly = false;
    QString failure;               ///< why the script failed, if it did
    double simulatedSeconds = 0.0; ///< run-clock seconds at the last tick (real seconds on hardware)
    double wallSeconds = 0.0;
    log::RunStoreStats storeStats;
    std::vector<engine::FlightState> finalStates;
    QJsonObject toJson() const;
};

} // namespace swarm::session

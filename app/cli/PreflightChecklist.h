#pragma once

// The pre-flight checklist of `fly` as the operator reads it: every drone with its URI, every
// line ok or FAILED with the measured value (docs/engine.md, "Pre-flight"), and who may fly.

#include "mission/Mission.h"
#include "session/TakeOffGate.h"

#include <QJsonArray>
#include <QTextStream>

#include <vector>

namespace swarm::cli {

/// The engine's checklist of a drone with a first line of its own, "connected": a drone that is
/// not ready (its connect failed or timed out) cannot be authorised, whatever else it passed.
std::vector<engine::PreflightItem> checklistLines(const session::DroneCheck &check);

/// The drones whose every line passed, by index.
engine::DroneSelection clearedDrones(const std::vector<session::DroneCheck> &checks);

void printChecklist(QTextStream &out, const mission::Mission &mission, const std::vector<session::DroneCheck> &checks);

/// "cf2 (radio://0/80/2M/E7E7E7E702): tracking: rigid body never streamed; cf3 (...): battery: ...",
/// every failed line of every drone that may not fly.
QString checklistFailures(const mission::Mission &mission, const std::vector<session::DroneCheck> &checks);

/// [{"drone", "uri", "state", "passed", "items": [{"check", "passed", "detail"}]}] for --json.
QJsonArray checklistJson(const mission::Mission &mission, const std::vector<session::DroneCheck> &checks);

} // namespace swarm::cli

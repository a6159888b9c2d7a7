#pragma once

#include "engine/SafetySettings.h"
#include "mission/ControllerSettings.h"
#include "mission/FaultEntry.h"
#include "mission/Phase.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace swarm::mission {

// The names used in mission files for the enumerations (docs/missions.md). Parsing is exact
// (case-sensitive): a file has one spelling per value, so the written file round-trips.

QString phaseKindName(Phase::Kind kind);
std::optional<Phase::Kind> phaseKindFromName(const QString &name);
QStringList phaseKindNames();

QString trajectoryKindName(TrajectoryKind kind);
std::optional<TrajectoryKind> trajectoryKindFromName(const QString &name);
QStringList trajectoryKindNames();

// controller.kind: the names are the control layer's (control/ControllerKind.h).
using control::controllerKindFromName;
using control::controllerKindName;
using control::controllerKindNames;

QString faultKindName(FaultEntry::Kind kind);
std::optional<FaultEntry::Kind> faultKindFromName(const QString &name);
QStringList faultKindNames();

QString safetyResponseName(engine::SafetyResponse response);
std::optional<engine::SafetyResponse> safetyResponseFromName(const QString &name);
QStringList safetyResponseNames();

QString warmStartName(control::WarmStart warmStart);
std::optional<control::WarmStart> warmStartFromName(const QString &name);
QStringList warmStartNames();

} // namespace swarm::mission

#pragma once

#include "engine/PreflightSettings.h"
#include "engine/SafetySettings.h"
#include "formation/FormationSpec.h"
#include "mission/ControllerSettings.h"
#include "mission/DroneEntry.h"
#include "mission/FaultEntry.h"
#include "mission/Phase.h"
#include "mission/SimulationEntry.h"
#include "mission/StudyScaling.h"
#include "util/Result.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace swarm::mission {

/**
 * A mission: the swarm, its formation, the controller, the script of phases, and for simulation
 * the world settings and scheduled faults. The file format is documented field by field in
 * docs/missions.md; examples live in resources/missions/.
 *
 * Loading is all-or-nothing: a bad file yields one Error whose `where` names the file and the
 * JSON path of the field ("mission.json: swarm.drones[2].uri") and whose `what` says what was
 * found and what was expected. Unknown fields are errors, so a misspelt optional field cannot
 * silently fall back to its default.
 */
struct Mission
{
    QString name;
    QString description;
    std::vector<DroneEntry> drones;     ///< "swarm.drones"
    formation::FormationSpec formation; ///< the formation of go_to_formation and trajectories
    ControllerSettings controller;
    engine::SafetySettings safety;      ///< the engine's safety rules ("safety")
    engine::PreflightSettings preflight; ///< checked before every take-off ("preflight")
    std::vector<Phase> phases;
    SimulationEntry simulation;     ///< the world asked for when simulated (core/session builds it)
    std::vector<FaultEntry> faults; ///< targets are drone indices (dongle index for blackouts)
    /// How a comparison study resizes the mission ("study"); none: it flies only at its own size.
    std::optional<StudyScaling> study;

    /// Reads and validates a mission file; Error.where starts with `path`.
    static Result<Mission> fromJsonFile(const QString &path);
    /// Reads and validates mission JSON; `sourceName` names it in errors and is the base of
    /// relative vehicle file paths (its directory).
    static Result<Mission> fromJson(const QByteArray &json, const QString &sourceName);

    /// 4 drones in a diamond, centralized MPC, take off to 1 m, go to formation, fly a
    /// figure-eight, land. Identical to resources/missions/default.json.
    static Mission builtInDefault();

    /// Every field, defaults included (the canonical form; fromJson(toJson()) is the same mission).
    QJsonObject toJsonObject() const;
    QByteArray toJson() const;

    /// The cross-checks and ranges of fromJson, for missions built or edited in code.
    /// Error.where is "<sourceName>: <field path>".
    Status validate(const QString &sourceName = QStringLiteral("mission")) const;

    std::vector<QString> droneNames() const;
};

/// Same canonical JSON (vehicle parameters compare by their reference, not their values).
bool operator==(const Mission &a, const Mission &b);

} // namespace swarm::mission

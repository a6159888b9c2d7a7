#pragma once

#include "editor/FormationDraft.h"
#include "util/Result.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace swarm::ui {

/// Formation files are the "formation" object of a mission (docs/missions.md, Formation), so a
/// saved formation can be pasted into a mission and a mission's formation can be opened.
///
/// core/mission has no public reader or writer for the formation object alone, so both go
/// through the Mission API: writing puts the spec into a mission and takes its "formation";
/// reading wraps the object into the built-in default mission (with `droneNames` as its swarm)
/// and parses that with MissionReader. Parsing only: a draft that is not valid yet (too-close
/// slots) still loads, and the editor's live validation says what is wrong with it.
class FormationFile
{
public:
    /// Drone names of the built-in mission ("cf1".."cfN"); formations refer to drones by name.
    static QStringList defaultNames(int count);

    static QJsonObject toJson(const FormationDraft &draft, const QStringList &droneNames);
    /// Either a formation object or a whole mission file (its formation and swarm size are
    /// taken). A built-in shape does not say how many drones it places: `droneCount` is used
    /// then. Errors name `source` and the field.
    static Result<FormationDraft> fromJson(const QByteArray &json, const QString &source, int droneCount,
                                           const QStringList &droneNames);

    static Status save(const QString &path, const FormationDraft &draft, const QStringList &droneNames);
    static Result<FormationDraft> load(const QString &path, int droneCount, const QStringList &droneNames);
};

} // namespace swarm::ui

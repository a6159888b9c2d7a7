#include "editor/FormationFile.h"

#include "mission/Mission.h"
#include "mission/MissionReader.h"
#include "mission/MissionWriter.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

namespace swarm::ui {

namespace {

/// The default mission with a swarm of `names`: one radio address byte and rigid body per drone
/// (only parsing needs them, they never fly).
mission::Mission wrapperMission(const QStringList &names)
{
    mission::Mission m = mission::Mission::builtInDefault();
    const mission::DroneEntry prototype = m.drones.front();
    m.drones.clear();
    for (qsizetype i = 0; i < names.size(); ++i) {
        mission::DroneEntry drone = prototype;
        drone.name = names[i];
        drone.uri.address.back() = static_cast<std::uint8_t>(i + 1);
        drone.rigidBodyId = static_cast<int>(i + 1);
        // An 8 x 8 grid 0.5 m apart around the origin: up to the 64 drones a mission allows, all
        // inside the default geofence (the mission check refuses starts outside it).
        drone.initialPosition = Eigen::Vector3d(0.5 * static_cast<double>(i % 8) - 1.75, 0.5 * static_cast<double>(i / 8) - 1.75, 0.0);
        m.drones.push_back(drone);
    }
    return m;
}

/// The names to use for `count` drones: the given ones, completed with the defaults.
QStringList namesFor(int count, const QStringList &given)
{
    QStringList names = FormationFile::defaultNames(count);
    for (int i = 0; i < count && i < given.size(); ++i)
        names[i] = given[i];
    return names;
}

/// The editor keeps a graph of droneCount nodes for every taxonomy (FormationDraft); the
/// reader leaves it empty where the taxonomy has none.
FormationDraft normalised(FormationDraft draft)
{
    if (draft.spec.graph.nodeCount() != draft.droneCount)
        draft.spec.graph = formation::InteractionGraph(draft.droneCount, true, {});
    return draft;
}

} // namespace

QStringList FormationFile::defaultNames(int count)
{
    QStringList names;
    for (int i = 0; i < count; ++i)
        names << QStringLiteral("cf%1").arg(i + 1);
    return names;
}

QJsonObject FormationFile::toJson(const FormationDraft &draft, const QStringList &droneNames)
{
    mission::Mission m = wrapperMission(namesFor(draft.droneCount, droneNames));
    m.formation = draft.spec;
    return mission::MissionWriter::write(m).value(QStringLiteral("formation")).toObject();
}

Result<FormationDraft> FormationFile::fromJson(const QByteArray &json, const QString &source, int droneCount,
                                               const QStringList &droneNames)
{
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return makeError(source + QStringLiteral(" at byte %1").arg(parseError.offset),
                         QStringLiteral("malformed JSON: ") + parseError.errorString());
    if (!document.isObject())
        return makeError(source, QStringLiteral("expected a formation object (or a mission) at the top level"));
    const QJsonObject root = document.object();

    if (root.contains(QStringLiteral("swarm"))) { // a whole mission
        Result<mission::Mission> m = mission::MissionReader::read(json, source);
        if (!m)
            return m.error();
        return normalised(FormationDraft{m.value().formation, static_cast<int>(m.value().drones.size())});
    }
    if (root.value(QStringLiteral("shape")).toString().compare(QStringLiteral("custom"), Qt::CaseInsensitive) == 0)
        droneCount = static_cast<int>(root.value(QStringLiteral("slots")).toArray().size());
    if (droneCount < 1)
        return makeError(source + QStringLiteral(": slots"), QStringLiteral("a custom formation needs at least one slot"));

    QJsonObject wrapper = mission::MissionWriter::write(wrapperMission(namesFor(droneCount, droneNames)));
    wrapper.insert(QStringLiteral("formation"), root);
    Result<mission::Mission> m = mission::MissionReader::read(QJsonDocument(wrapper).toJson(), source);
    if (!m)
        return m.error();
    return normalised(FormationDraft{m.value().formation, droneCount});
}

Status FormationFile::save(const QString &path, const FormationDraft &draft, const QStringList &droneNames)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return makeError(path, QStringLiteral("cannot write: ") + file.errorString());
    file.write(QJsonDocument(toJson(draft, droneNames)).toJson(QJsonDocument::Indented));
    if (!file.commit())
        return makeError(path, QStringLiteral("cannot write: ") + file.errorString());
    return Done{};
}

Result<FormationDraft> FormationFile::load(const QString &path, int droneCount, const QStringList &droneNames)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(path, QStringLiteral("cannot read: ") + file.errorString());
    return fromJson(file.readAll(), path, droneCount, droneNames);
}

} // namespace swarm::ui

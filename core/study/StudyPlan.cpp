#include "study/StudyPlan.h"

#include "engine/FormationControllerFactory.h"
#include "mission/MissionNames.h"
#include "session/EngineConfiguration.h"
#include "study/MissionResizer.h"
#include "study/StudyFaults.h"

#include <set>

namespace swarm::study {

namespace {

constexpr int kMaxDrones = 64; // docs/missions.md, swarm.drones

/// "a,b" "c" -> a, b, c; an empty item is an error of `option`.
Result<QStringList> splitList(const QStringList &values, const QString &option, const QString &expected)
{
    QStringList items;
    for (const QString &value : values) {
        for (const QString &item : value.split(QLatin1Char(','))) {
            if (item.trimmed().isEmpty())
                return makeError(option,
                                 QStringLiteral("expected %1 separated by commas, got \"%2\"").arg(expected, value));
            items << item.trimmed();
        }
    }
    if (items.isEmpty())
        return makeError(option, QStringLiteral("missing; expected %1 separated by commas").arg(expected));
    return items;
}

Result<std::vector<mission::Mission>> readMissions(const QStringList &files)
{
    std::vector<mission::Mission> missions;
    std::set<QString> names;
    for (const QString &file : files) {
        Result<mission::Mission> loaded = mission::Mission::fromJsonFile(file);
        if (!loaded)
            return makeError(QStringLiteral("--missions"), loaded.error().toString());
        // The study's cells name their mission by its name (log::StudyCell::mission).
        if (!names.insert(loaded.value().name).second)
            return makeError(QStringLiteral("--missions"),
                             QStringLiteral("%1: a second mission named \"%2\"; expected distinct mission names")
                                 .arg(file, loaded.value().name));
        missions.push_back(std::move(loaded).value());
    }
    return missions;
}

Result<std::vector<mission::ControllerKind>> readControllers(const QStringList &names)
{
    std::vector<mission::ControllerKind> kinds;
    for (const QString &name : names) {
        const std::optional<mission::ControllerKind> kind = mission::controllerKindFromName(name);
        if (!kind)
            return makeError(QStringLiteral("--controllers"),
                             QStringLiteral("unknown controller \"%1\"; expected one of %2")
                                 .arg(name, mission::controllerKindNames().join(QStringLiteral(", "))));
        if (std::find(kinds.begin(), kinds.end(), *kind) != kinds.end())
            return makeError(QStringLiteral("--controllers"), QStringLiteral("\"%1\" given twice").arg(name));
        kinds.push_back(*kind);
    }
    return kinds;
}

Result<std::vector<int>> readDrones(const QStringList &items)
{
    std::vector<int> counts;
    for (const QString &item : items) {
        bool ok = false;
        const int n = item.toInt(&ok);
        if (!ok || n < 1 || n > kMaxDrones)
            return makeError(QStringLiteral("--drones"),
                             QStringLiteral("expected whole numbers in [1, %1] separated by commas, got \"%2\"")
                                 .arg(kMaxDrones)
                                 .arg(item));
        if (std::find(counts.begin(), counts.end(), n) != counts.end())
            return makeError(QStringLiteral("--drones"), QStringLiteral("%1 given twice").arg(n));
        counts.push_back(n);
    }
    return counts;
}

/// Whether this build makes the mission's controller: a kind it lacks would leave the swarm
/// hovering with go_to_formation refused, a run that "finishes" without a formation.
Status controllerBuilds(const mission::Mission &m)
{
    auto made = engine::makeFormationController(session::formationLoopSettingsFor(m.controller), m.formation,
                                                static_cast<int>(m.drones.size()), m.drones.front().vehicleParameters);
    if (!made)
        return makeError(m.name, made.error().toString());
    return Done{};
}

} // namespace

Result<StudyPlan> StudyPlan::fromRequest(const StudyRequest &request)
{
    Result<QStringList> files =
        splitList(request.missions, QStringLiteral("--missions"), QStringLiteral("mission files"));
    if (!files)
        return files.error();
    Result<QStringList> controllerNames =
        splitList(request.controllers, QStringLiteral("--controllers"), QStringLiteral("controller kinds"));
    if (!controllerNames)
        return controllerNames.error();
    Result<QStringList> droneItems =
        splitList(request.drones, QStringLiteral("--drones"), QStringLiteral("drone counts"));
    if (!droneItems)
        return droneItems.error();
    bool ok = false;
    const int seeds = request.seeds.toInt(&ok);
    if (!ok || seeds < 1 || seeds > kMaxSeeds)
        return makeError(QStringLiteral("--seeds"),
                         QStringLiteral("expected the number of seeds, a whole number in [1, %1], got \"%2\"")
                             .arg(kMaxSeeds)
                             .arg(request.seeds));
    Result<std::vector<mission::Mission>> missions = readMissions(files.value());
    if (!missions)
        return missions.error();
    Result<std::vector<mission::ControllerKind>> controllers = readControllers(controllerNames.value());
    if (!controllers)
        return controllers.error();
    Result<std::vector<int>> drones = readDrones(droneItems.value());
    if (!drones)
        return drones.error();

    StudyPlan plan;
    const std::vector<bool> faultVariants = request.faults ? std::vector<bool>{false, true} : std::vector<bool>{false};
    for (std::size_t m = 0; m < missions.value().size(); ++m) {
        const mission::Mission &source = missions.value()[m];
        for (const mission::ControllerKind kind : controllers.value()) {
            for (const int n : drones.value()) {
                const ResizedMission resized = MissionResizer::resize(source, n);
                for (int seed = 1; seed <= seeds; ++seed) {
                    for (const bool faults : faultVariants) {
                        PlannedCell c;
                        c.cell = {source.name, mission::controllerKindName(kind), n, static_cast<std::uint64_t>(seed),
                                  faults};
                        c.missionFile = files.value()[static_cast<qsizetype>(m)];
                        c.skipped = resized.skipped;
                        if (resized.mission) {
                            mission::Mission flown = *resized.mission;
                            flown.controller.kind = kind;
                            flown.simulation.seed = static_cast<std::uint64_t>(seed);
                            if (faults)
                                StudyFaults::add(flown);
                            // A controller that does not fit the mission (a taxonomy it cannot fly)
                            // skips the cell with the reason rather than the whole study.
                            if (Status valid = flown.validate(source.name); !valid)
                                c.skipped = valid.error().toString();
                            else if (Status built = controllerBuilds(flown); !built)
                                c.skipped = built.error().toString();
                            else
                                c.mission = std::move(flown);
                        }
                        plan.m_cells.push_back(std::move(c));
                    }
                }
            }
        }
    }
    return plan;
}

std::size_t StudyPlan::runnableCount() const
{
    return static_cast<std::size_t>(
        std::count_if(m_cells.begin(), m_cells.end(), [](const PlannedCell &c) { return c.mission.has_value(); }));
}

} // namespace swarm::study

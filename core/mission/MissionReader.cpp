#include "mission/MissionReader.h"

#include "formation/FormationValidator.h"
#include "formation/ShapeKind.h"
#include "formation/Taxonomy.h"
#include "mission/JsonReader.h"
#include "mission/MissionNames.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QStringList>

#include <cmath>
#include <limits>
#include <span>

namespace swarm::mission {

namespace {

using formation::Taxonomy;

/// 2^53: every integer up to it is exact in a JSON double.
constexpr qint64 kMaxExactInteger = qint64{1} << 53;
constexpr qint64 kMaxInt = std::numeric_limits<int>::max();

QString quotedList(const QStringList &names)
{
    return QStringLiteral("\"") + names.join(QStringLiteral("\", \"")) + QStringLiteral("\"");
}

/// Where vehicle presets are looked for: next to the mission's folder (resources/vehicles for
/// resources/missions), then $SWARM_RESOURCE_DIR/vehicles.
QStringList vehicleSearchDirs(const QString &sourceName)
{
    QStringList dirs{QFileInfo(sourceName).absoluteDir().filePath(QStringLiteral("../vehicles"))};
    const QByteArray resources = qgetenv("SWARM_RESOURCE_DIR");
    if (!resources.isEmpty())
        dirs << QDir(QString::fromLocal8Bit(resources)).filePath(QStringLiteral("vehicles"));
    return dirs;
}

void readVehicle(const JsonObjectReader &r, DroneEntry &drone)
{
    drone.vehicle = r.string(QStringLiteral("vehicle"), {});
    if (drone.vehicle.isEmpty() || r.context().failed())
        return;
    const QString where = r.context().where(r.path(QStringLiteral("vehicle")));
    const QString source = r.context().source();
    if (drone.vehicle.endsWith(QStringLiteral(".json"))) {
        const QString path = QFileInfo(drone.vehicle).isAbsolute()
            ? drone.vehicle
            : QFileInfo(source).absoluteDir().filePath(drone.vehicle);
        Result<vehicle::VehicleParameters> loaded = vehicle::VehicleParameters::fromJsonFile(path);
        if (!loaded)
            r.context().fail(makeError(where, loaded.error().toString()));
        else
            drone.vehicleParameters = std::move(loaded).value();
        return;
    }
    if (drone.vehicle == vehicle::VehicleParameters{}.name)
        return; // the built-in defaults are the crazyflie-2.x preset
    const QStringList dirs = vehicleSearchDirs(source);
    for (const QString &dir : dirs) {
        const QString path = QDir(dir).filePath(drone.vehicle + QStringLiteral(".json"));
        if (!QFileInfo::exists(path))
            continue;
        Result<vehicle::VehicleParameters> loaded = vehicle::VehicleParameters::fromJsonFile(path);
        if (!loaded)
            r.context().fail(makeError(where, loaded.error().toString()));
        else
            drone.vehicleParameters = std::move(loaded).value();
        return;
    }
    r.context().fail(makeError(where,
        QStringLiteral("no vehicle preset '%1' (looked in %2); expected a preset name or a .json file path")
            .arg(drone.vehicle, dirs.join(QStringLiteral(", ")))));
}

DroneEntry readDrone(JsonContext &ctx, const QJsonValue &value, const QString &path)
{
    JsonObjectReader r(ctx, value, path);
    r.allowOnly({QStringLiteral("name"), QStringLiteral("uri"), QStringLiteral("rigidBodyId"),
        QStringLiteral("initialPosition"), QStringLiteral("initialYaw"), QStringLiteral("vehicle"),
        QStringLiteral("firmware")});
    DroneEntry drone;
    drone.name = r.requiredString(QStringLiteral("name"));
    const QString uri = r.requiredString(QStringLiteral("uri"));
    if (!ctx.failed()) {
        Result<radio::RadioUri> parsed = radio::RadioUri::parse(uri);
        if (!parsed)
            ctx.fail(r.path(QStringLiteral("uri")),
                parsed.error().toString() + QStringLiteral("; expected radio://<dongle>/<channel>/<250K|1M|2M>/<address>, e.g. radio://0/80/2M/E7E7E7E701"));
        else
            drone.uri = parsed.value();
    }
    if (!r.has(QStringLiteral("rigidBodyId")))
        ctx.fail(r.path(QStringLiteral("rigidBodyId")), QStringLiteral("missing required field; expected an integer >= 1"));
    drone.rigidBodyId = static_cast<int>(r.integer(QStringLiteral("rigidBodyId"), 1, 1, kMaxInt));
    drone.initialPosition = r.vector3(QStringLiteral("initialPosition"), Eigen::Vector3d::Zero(), true);
    drone.initialYaw = r.number(QStringLiteral("initialYaw"), 0.0);
    readVehicle(r, drone);
    if (r.has(QStringLiteral("firmware")) && !ctx.failed()) {
        const QString text = r.string(QStringLiteral("firmware"), {});
        Result<vehicle::FirmwareVersion> version =
            vehicle::parseFirmwareVersion(text, ctx.where(r.path(QStringLiteral("firmware"))));
        if (!version)
            ctx.fail(version.error());
        else
            drone.firmware = version.value();
    }
    return drone;
}

int resolveDrone(const JsonObjectReader &r, const QString &key, std::span<const QString> names,
                 const QString &path)
{
    const QString name = r.requiredString(key);
    if (r.context().failed())
        return 0;
    Result<int> index = formation::FormationValidator::resolveDrone(name, names, r.context().where(path));
    if (!index) {
        r.context().fail(index.error());
        return 0;
    }
    return index.value();
}

formation::InteractionGraph readGraph(JsonContext &ctx, const QJsonValue &value, const QString &path,
                                      std::span<const QString> names)
{
    JsonObjectReader r(ctx, value, path);
    r.allowOnly({QStringLiteral("directed"), QStringLiteral("edges")});
    const bool directed = r.boolean(QStringLiteral("directed"), true);
    const QJsonArray edges = r.array(QStringLiteral("edges"), true);
    std::vector<formation::GraphEdge> parsed;
    for (qsizetype k = 0; k < edges.size() && !ctx.failed(); ++k) {
        const QString edgePath = elementPath(r.path(QStringLiteral("edges")), k);
        JsonObjectReader e(ctx, edges.at(k), edgePath);
        e.allowOnly({QStringLiteral("from"), QStringLiteral("to"), QStringLiteral("weight")});
        formation::GraphEdge edge;
        edge.from = resolveDrone(e, QStringLiteral("from"), names, e.path(QStringLiteral("from")));
        edge.to = resolveDrone(e, QStringLiteral("to"), names, e.path(QStringLiteral("to")));
        edge.weight = e.number(QStringLiteral("weight"), 1.0);
        parsed.push_back(edge);
    }
    if (ctx.failed())
        return {};
    Result<formation::InteractionGraph> graph = formation::InteractionGraph::create(
        static_cast<int>(names.size()), directed, std::move(parsed), ctx.where(path));
    if (!graph) {
        ctx.fail(graph.error());
        return {};
    }
    return std::move(graph).value();
}

formation::FormationSpec readFormation(JsonContext &ctx, const QJsonValue &value, const QString &path,
                                       std::span<const QString> names)
{
    formation::FormationSpec spec;
    if (value.isUndefined()) {
        ctx.fail(path, QStringLiteral("missing required field; expected a formation object"));
        return spec;
    }
    JsonObjectReader r(ctx, value, path);
    // Decide the kind and taxonomy first: which other fields are allowed depends on them.
    const QString shapeName = r.requiredString(QStringLiteral("shape"));
    const std::optional<formation::ShapeKind> kind = formation::shapeKindFromName(shapeName);
    if (!ctx.failed() && !kind)
        ctx.fail(r.path(QStringLiteral("shape")), QStringLiteral("unknown shape '%1'; expected one of: line, column, diamond, square, wedge, v, circle, grid, custom").arg(shapeName));
    const QString taxonomyName = r.string(QStringLiteral("taxonomy"), QStringLiteral("virtual-structure"));
    const std::optional<Taxonomy> taxonomy = formation::taxonomyFromName(taxonomyName);
    if (!ctx.failed() && !taxonomy)
        ctx.fail(r.path(QStringLiteral("taxonomy")), QStringLiteral("unknown taxonomy '%1'; expected one of: leader-referenced, neighbour-referenced, formation-leader, unit-centred, virtual-structure").arg(taxonomyName));
    if (ctx.failed())
        return spec;
    spec.taxonomy = *taxonomy;
    spec.shape.kind = *kind;

    QStringList allowed{QStringLiteral("shape"),  QStringLiteral("rotation"), QStringLiteral("altitude"),
                        QStringLiteral("centre"), QStringLiteral("taxonomy"), QStringLiteral("slotAssignment")};
    allowed << (*kind == formation::ShapeKind::Custom ? QStringLiteral("slots") : QStringLiteral("spacing"));
    const bool hasLeader = spec.taxonomy == Taxonomy::LeaderReferenced || spec.taxonomy == Taxonomy::FormationLeader;
    const bool hasGraph = spec.taxonomy == Taxonomy::NeighbourReferenced || spec.taxonomy == Taxonomy::FormationLeader;
    if (hasLeader)
        allowed << QStringLiteral("leader");
    if (hasGraph)
        allowed << QStringLiteral("graph");
    if (spec.taxonomy == Taxonomy::NeighbourReferenced)
        allowed << QStringLiteral("anchors");
    if (spec.taxonomy == Taxonomy::UnitCentred)
        allowed << QStringLiteral("maxLead");
    if (r.has(QStringLiteral("collisionRadius"))) {
        ctx.fail(r.path(QStringLiteral("collisionRadius")),
            QStringLiteral("a mission has one collision radius, controller.problem.collisionRadius (R_r): the slots are "
                           "checked against it; remove this key"));
        return spec;
    }
    r.allowOnly(allowed, QStringLiteral("for shape '%1' and taxonomy '%2'").arg(shapeName, taxonomyName));

    spec.shape.spacing = r.number(QStringLiteral("spacing"), spec.shape.spacing);
    spec.shape.rotation = r.number(QStringLiteral("rotation"), 0.0);
    spec.shape.altitude = r.number(QStringLiteral("altitude"), spec.shape.altitude);
    spec.shape.centre = r.vector2(QStringLiteral("centre"), Eigen::Vector2d::Zero());
    spec.maxLead = r.number(QStringLiteral("maxLead"), spec.maxLead);
    const QString assignment =
        r.string(QStringLiteral("slotAssignment"), formation::slotAssignmentName(spec.slotAssignment));
    if (const auto parsed = formation::slotAssignmentFromName(assignment))
        spec.slotAssignment = *parsed;
    else if (!ctx.failed())
        ctx.fail(
            r.path(QStringLiteral("slotAssignment")),
            QStringLiteral("unknown slot assignment '%1'; expected \"least_travel\" or \"as_listed\"").arg(assignment));
    if (*kind == formation::ShapeKind::Custom) {
        const QJsonArray slotArray = r.array(QStringLiteral("slots"), true);
        for (qsizetype i = 0; i < slotArray.size() && !ctx.failed(); ++i) {
            const QString slotPath = elementPath(r.path(QStringLiteral("slots")), i);
            const QJsonArray xyz = slotArray.at(i).toArray();
            if (!slotArray.at(i).isArray() || xyz.size() != 3) {
                ctx.fail(slotPath, QStringLiteral("expected an array of 3 numbers [x, y, z] in metres"));
                break;
            }
            Eigen::Vector3d slot;
            for (int c = 0; c < 3; ++c) {
                if (!xyz.at(c).isDouble())
                    ctx.fail(elementPath(slotPath, c), QStringLiteral("expected a number, got %1").arg(jsonTypeName(xyz.at(c))));
                slot[c] = xyz.at(c).toDouble();
            }
            spec.shape.customSlots.push_back(slot);
        }
    }
    if (hasLeader)
        spec.leader = resolveDrone(r, QStringLiteral("leader"), names, r.path(QStringLiteral("leader")));
    if (hasGraph && !ctx.failed())
        spec.graph = readGraph(ctx, r.requiredValue(QStringLiteral("graph"), QStringLiteral("an object {\"directed\", \"edges\"}")),
            r.path(QStringLiteral("graph")), names);
    if (spec.taxonomy == Taxonomy::NeighbourReferenced && !ctx.failed()) {
        const QJsonArray anchors = r.array(QStringLiteral("anchors"), true);
        for (qsizetype i = 0; i < anchors.size() && !ctx.failed(); ++i) {
            const QString anchorPath = elementPath(r.path(QStringLiteral("anchors")), i);
            if (!anchors.at(i).isString()) {
                ctx.fail(anchorPath, QStringLiteral("expected a drone name, got %1").arg(jsonTypeName(anchors.at(i))));
                break;
            }
            Result<int> index = formation::FormationValidator::resolveDrone(anchors.at(i).toString(), names, ctx.where(anchorPath));
            if (!index)
                ctx.fail(index.error());
            else
                spec.anchors.push_back(index.value());
        }
    }
    return spec;
}

void readCgmres(JsonContext &ctx, const QJsonValue &value, const QString &path, control::CgmresSettings &s)
{
    JsonObjectReader r(ctx, value, path);
    r.allowOnly({QStringLiteral("horizonSteps"), QStringLiteral("finalHorizon"), QStringLiteral("horizonGrowthRate"),
        QStringLiteral("samplingTime"), QStringLiteral("zeta"), QStringLiteral("finiteDifferenceStep"),
        QStringLiteral("kmax"), QStringLiteral("warmStart"), QStringLiteral("maxResidual"),
        QStringLiteral("trustedResidual"), QStringLiteral("initMaxIterations"), QStringLiteral("initTolerance"),
        QStringLiteral("zeroHorizonKmax"), QStringLiteral("newtonKmax")});
    auto integer = [&](const char *key, int fallback) {
        return static_cast<int>(r.integer(QLatin1String(key), fallback, std::numeric_limits<int>::min(), kMaxInt));
    };
    s.horizonSteps = integer("horizonSteps", s.horizonSteps);
    s.finalHorizon = r.number(QStringLiteral("finalHorizon"), s.finalHorizon);
    s.horizonGrowthRate = r.number(QStringLiteral("horizonGrowthRate"), s.horizonGrowthRate);
    s.samplingTime = r.number(QStringLiteral("samplingTime"), s.samplingTime);
    s.zeta = r.number(QStringLiteral("zeta"), s.zeta);
    s.finiteDifferenceStep = r.number(QStringLiteral("finiteDifferenceStep"), s.finiteDifferenceStep);
    s.kmax = integer("kmax", s.kmax);
    s.maxResidual = r.number(QStringLiteral("maxResidual"), s.maxResidual);
    s.trustedResidual = r.number(QStringLiteral("trustedResidual"), s.trustedResidual);
    s.initMaxIterations = integer("initMaxIterations", s.initMaxIterations);
    s.initTolerance = r.number(QStringLiteral("initTolerance"), s.initTolerance);
    s.zeroHorizonKmax = integer("zeroHorizonKmax", s.zeroHorizonKmax);
    s.newtonKmax = integer("newtonKmax", s.newtonKmax);
    if (r.has(QStringLiteral("warmStart"))) {
        const QString name = r.string(QStringLiteral("warmStart"), {});
        if (const auto warm = warmStartFromName(name))
            s.warmStart = *warm;
        else
            ctx.fail(r.path(QStringLiteral("warmStart")), QStringLiteral("unknown warm start '%1'; expected one of %2").arg(name, quotedList(warmStartNames())));
    }
}

void readProblem(JsonContext &ctx, const QJsonValue &value, const QString &path, control::FormationProblemSettings &p)
{
    JsonObjectReader r(ctx, value, path);
    struct NumberField { const char *key; double *target; };
    const NumberField numbers[] = {{"mass", &p.mass}, {"gravity", &p.gravity},
        {"positionWeight", &p.positionWeight}, {"velocityWeight", &p.velocityWeight},
        {"yawWeight", &p.yawWeight}, {"accelerationWeight", &p.accelerationWeight},
        {"yawRateWeight", &p.yawRateWeight}, {"terminalPositionWeight", &p.terminalPositionWeight},
        {"terminalVelocityWeight", &p.terminalVelocityWeight}, {"terminalYawWeight", &p.terminalYawWeight},
        {"collisionRadius", &p.collisionRadius}, {"collisionWeight", &p.collisionWeight},
        {"maxTilt", &p.maxTilt}, {"tiltWeight", &p.tiltWeight}, {"maxSpeed", &p.maxSpeed},
        {"cullingHorizon", &p.cullingHorizon}, {"neighbourSlack", &p.neighbourSlack}};
    QStringList allowed{QStringLiteral("speedReference"), QStringLiteral("neighbourCulling")};
    for (const NumberField &n : numbers)
        allowed << QLatin1String(n.key);
    r.allowOnly(allowed);
    for (const NumberField &n : numbers)
        *n.target = r.number(QLatin1String(n.key), *n.target);
    p.speedReference = r.boolean(QStringLiteral("speedReference"), p.speedReference);
    p.neighbourCulling = r.boolean(QStringLiteral("neighbourCulling"), p.neighbourCulling);
}

void readSafetyFilter(JsonContext &ctx, const QJsonValue &value, const QString &path,
                      control::CollisionSafetySettings &s)
{
    JsonObjectReader r(ctx, value, path);
    r.allowOnly({QStringLiteral("enabled"), QStringLiteral("radiusFactor"), QStringLiteral("barrierRate"),
                 QStringLiteral("sideStepGain"), QStringLiteral("cullDistance")});
    s.enabled = r.boolean(QStringLiteral("enabled"), s.enabled);
    s.radiusFactor = r.number(QStringLiteral("radiusFactor"), s.radiusFactor);
    s.barrierRate = r.number(QStringLiteral("barrierRate"), s.barrierRate);
    s.sideStepGain = r.number(QStringLiteral("sideStepGain"), s.sideStepGain);
    s.cullDistance = r.number(QStringLiteral("cullDistance"), s.cullDistance);
}

void readDecentralized(JsonContext &ctx, const QJsonValue &value, const QString &path,
                       control::DecentralizedMpcSettings &d)
{
    JsonObjectReader r(ctx, value, path);
    r.allowOnly({QStringLiteral("sensingRadius"), QStringLiteral("maxNeighbours"), QStringLiteral("shareDelay"),
                 QStringLiteral("shareLoss"), QStringLiteral("shareLossSeed"), QStringLiteral("workers")});
    d.sensingRadius = r.number(QStringLiteral("sensingRadius"), d.sensingRadius);
    d.maxNeighbours = static_cast<int>(r.integer(QStringLiteral("maxNeighbours"), d.maxNeighbours, 0, 4095));
    d.shareDelay = static_cast<int>(
        r.integer(QStringLiteral("shareDelay"), d.shareDelay, 0, control::DecentralizedMpcSettings::kMaxShareDelay));
    d.shareLoss = r.number(QStringLiteral("shareLoss"), d.shareLoss);
    d.shareLossSeed = static_cast<std::uint64_t>(
        r.integer(QStringLiteral("shareLossSeed"), static_cast<qint64>(d.shareLossSeed), 0, kMaxExactInteger));
    d.workers = static_cast<int>(
        r.integer(QStringLiteral("workers"), d.workers, 0, control::DecentralizedMpcSettings::kMaxWorkers));
}

/// The number fields of an object, each read over its default; any other key is refused.
struct SettingNumber
{
    const char *key;
    double *target;
};

void readNumbers(JsonObjectReader &r, std::span<const SettingNumber> numbers, QStringList allowed = {})
{
    for (const SettingNumber &n : numbers)
        allowed << QLatin1String(n.key);
    r.allowOnly(allowed);
    for (const SettingNumber &n : numbers)
        *n.target = r.number(QLatin1String(n.key), *n.target);
}

void readPotentialField(JsonContext &ctx, const QJsonValue &value, const QString &path,
                        control::PotentialFieldSettings &p)
{
    JsonObjectReader r(ctx, value, path);
    const SettingNumber numbers[] = {{"deadZone", &p.deadZone},
                                     {"linearZone", &p.linearZone},
                                     {"attractionGain", &p.attractionGain},
                                     {"quadraticGain", &p.quadraticGain},
                                     {"maxApproachSpeed", &p.maxApproachSpeed},
                                     {"velocityGain", &p.velocityGain},
                                     {"repulsionMargin", &p.repulsionMargin},
                                     {"repulsionGain", &p.repulsionGain},
                                     {"yawGain", &p.yawGain}};
    readNumbers(r, numbers);
}

void readConsensus(JsonContext &ctx, const QJsonValue &value, const QString &path, control::ConsensusSettings &c)
{
    JsonObjectReader r(ctx, value, path);
    const SettingNumber numbers[] = {{"positionGain", &c.positionGain},
                                     {"velocityGain", &c.velocityGain},
                                     {"referenceWeight", &c.referenceWeight},
                                     {"discreteRate", &c.discreteRate},
                                     {"yawGain", &c.yawGain}};
    readNumbers(r, numbers, {QStringLiteral("form")});
    if (!r.has(QStringLiteral("form")))
        return;
    const QString name = r.string(QStringLiteral("form"), {});
    if (const auto form = control::consensusFormFromName(name))
        c.form = *form;
    else if (!ctx.failed())
        ctx.fail(r.path(QStringLiteral("form")),
                 QStringLiteral("unknown consensus form '%1'; expected one of %2")
                     .arg(name, quotedList(control::consensusFormNames())));
}

ControllerSettings readController(JsonContext &ctx, const QJsonValue &value, const QString &path)
{
    ControllerSettings c;
    JsonObjectReader r(ctx, value, path);
    r.allowOnly({QStringLiteral("kind"), QStringLiteral("cgmres"), QStringLiteral("problem"),
                 QStringLiteral("decentralized"), QStringLiteral("potentialField"), QStringLiteral("consensus"),
                 QStringLiteral("safetyFilter"), QStringLiteral("biasGain"), QStringLiteral("biasRadius")});
    const QString kind = r.string(QStringLiteral("kind"), controllerKindName(c.kind));
    if (const auto parsed = controllerKindFromName(kind))
        c.kind = *parsed;
    else if (!ctx.failed())
        ctx.fail(r.path(QStringLiteral("kind")), QStringLiteral("unknown controller '%1'; expected one of %2").arg(kind, quotedList(controllerKindNames())));
    if (r.has(QStringLiteral("cgmres")))
        readCgmres(ctx, value.toObject().value(QStringLiteral("cgmres")), r.path(QStringLiteral("cgmres")), c.cgmres);
    if (r.has(QStringLiteral("problem")))
        readProblem(ctx, value.toObject().value(QStringLiteral("problem")), r.path(QStringLiteral("problem")), c.problem);
    if (r.has(QStringLiteral("decentralized")))
        readDecentralized(ctx, value.toObject().value(QStringLiteral("decentralized")),
                          r.path(QStringLiteral("decentralized")), c.decentralized);
    if (r.has(QStringLiteral("potentialField")))
        readPotentialField(ctx, value.toObject().value(QStringLiteral("potentialField")),
                           r.path(QStringLiteral("potentialField")), c.potentialField);
    if (r.has(QStringLiteral("consensus")))
        readConsensus(ctx, value.toObject().value(QStringLiteral("consensus")), r.path(QStringLiteral("consensus")),
                      c.consensus);
    c.biasGain = r.vector3(QStringLiteral("biasGain"), c.biasGain);
    c.biasRadius = r.number(QStringLiteral("biasRadius"), c.biasRadius);
    if (r.has(QStringLiteral("safetyFilter")))
        readSafetyFilter(ctx, value.toObject().value(QStringLiteral("safetyFilter")),
                         r.path(QStringLiteral("safetyFilter")), c.safetyFilter);
    return c;
}

/// Maps a kind name through fromName; an unknown name fails at "<path>.kind" listing the known
/// ones. Nothing when the context has already failed (reading the name itself may have).
template <typename FromName>
auto parseKind(JsonContext &ctx, const JsonObjectReader &r, const QString &kind, FromName fromName,
    const QStringList &names, const char *what) -> decltype(fromName(kind))
{
    if (ctx.failed())
        return std::nullopt;
    auto parsed = fromName(kind);
    if (!parsed)
        ctx.fail(r.path(QStringLiteral("kind")), QStringLiteral("unknown %1 '%2'; expected one of %3")
                                                     .arg(QLatin1String(what), kind, quotedList(names)));
    return parsed;
}

formation::Trajectory readTrajectory(JsonContext &ctx, const QJsonValue &value, const QString &path)
{
    formation::Trajectory t;
    JsonObjectReader r(ctx, value, path);
    const QString kind = r.requiredString(QStringLiteral("kind"));
    const std::optional<TrajectoryKind> parsed = parseKind(ctx, r, kind, trajectoryKindFromName, trajectoryKindNames(), "trajectory");
    if (!parsed)
        return t;
    t.kind = *parsed;
    switch (t.kind) {
    case TrajectoryKind::Line:
        r.allowOnly({QStringLiteral("kind"), QStringLiteral("end")}, QStringLiteral("for a line"));
        t.end = r.vector3(QStringLiteral("end"), t.end, true);
        break;
    case TrajectoryKind::Circle:
        r.allowOnly({QStringLiteral("kind"), QStringLiteral("centre"), QStringLiteral("radius"), QStringLiteral("turns")}, QStringLiteral("for a circle"));
        t.centre = r.vector2(QStringLiteral("centre"), t.centre);
        t.radius = r.requiredNumber(QStringLiteral("radius"));
        t.turns = r.number(QStringLiteral("turns"), t.turns);
        break;
    case TrajectoryKind::FigureEight:
        r.allowOnly({QStringLiteral("kind"), QStringLiteral("centre"), QStringLiteral("width"), QStringLiteral("depth"), QStringLiteral("loops")}, QStringLiteral("for a figure_eight"));
        t.centre = r.vector2(QStringLiteral("centre"), t.centre);
        t.width = r.number(QStringLiteral("width"), t.width);
        t.depth = r.number(QStringLiteral("depth"), t.depth);
        t.loops = r.number(QStringLiteral("loops"), t.loops);
        break;
    }
    return t;
}

Phase readPhase(JsonContext &ctx, const QJsonValue &value, const QString &path, std::span<const QString> names)
{
    Phase phase;
    JsonObjectReader r(ctx, value, path);
    const QString kind = r.requiredString(QStringLiteral("kind"));
    const std::optional<Phase::Kind> parsed = parseKind(ctx, r, kind, phaseKindFromName, phaseKindNames(), "phase");
    if (!parsed)
        return phase;
    phase.kind = *parsed;
    const QString note = QStringLiteral("for a %1 phase").arg(kind);
    const QString duration = QStringLiteral("duration");
    switch (phase.kind) {
    case Phase::Kind::TakeOff:
        r.allowOnly({QStringLiteral("kind"), QStringLiteral("height"), duration}, note);
        phase.height = r.requiredNumber(QStringLiteral("height"));
        phase.duration = r.requiredNumber(duration);
        break;
    case Phase::Kind::GoToFormation:
        r.allowOnly({QStringLiteral("kind"), duration}, note);
        phase.duration = r.number(duration, 5.0);
        break;
    case Phase::Kind::Trajectory:
        r.allowOnly({QStringLiteral("kind"), QStringLiteral("trajectory"), duration}, note);
        phase.trajectory = readTrajectory(ctx, r.requiredValue(QStringLiteral("trajectory"), QStringLiteral("an object with \"kind\"")), r.path(QStringLiteral("trajectory")));
        phase.duration = r.requiredNumber(duration);
        break;
    case Phase::Kind::ChangeFormation:
        r.allowOnly({QStringLiteral("kind"), QStringLiteral("formation"), duration}, note);
        phase.formation = readFormation(ctx, value.toObject().value(QStringLiteral("formation")), r.path(QStringLiteral("formation")), names);
        phase.duration = r.number(duration, 5.0);
        break;
    case Phase::Kind::Hold:
    case Phase::Kind::Land:
        r.allowOnly({QStringLiteral("kind"), duration}, note);
        phase.duration = r.requiredNumber(duration);
        break;
    }
    return phase;
}

engine::SafetySettings readSafety(JsonContext &ctx, const QJsonValue &value, const QString &path)
{
    engine::SafetySettings s;
    JsonObjectReader r(ctx, value, path);
    r.allowOnly({QStringLiteral("rules"), QStringLiteral("mocapTimeout"), QStringLiteral("blindDescentThrustRatio"),
        QStringLiteral("geofence"), QStringLiteral("geofenceHardMargin"), QStringLiteral("lowBatteryVoltage"),
        QStringLiteral("lowBatteryHoldTime"), QStringLiteral("maxConsecutiveRejections"), QStringLiteral("radioTimeout"),
        QStringLiteral("minDistance"), QStringLiteral("minDistanceResponse"), QStringLiteral("mocapRecovery"),
        QStringLiteral("leaderLoss"), QStringLiteral("geofenceLookahead")});
    const QJsonObject object = value.toObject();
    JsonObjectReader rules(ctx, object.value(QStringLiteral("rules")), r.path(QStringLiteral("rules")));
    rules.allowOnly({QStringLiteral("mocapLoss"), QStringLiteral("geofence"), QStringLiteral("lowBattery"),
        QStringLiteral("controllerFailure"), QStringLiteral("radioLoss"), QStringLiteral("minDistance"), QStringLiteral("droneFailure")});
    s.mocapLossEnabled = rules.boolean(QStringLiteral("mocapLoss"), s.mocapLossEnabled);
    s.geofenceEnabled = rules.boolean(QStringLiteral("geofence"), s.geofenceEnabled);
    s.lowBatteryEnabled = rules.boolean(QStringLiteral("lowBattery"), s.lowBatteryEnabled);
    s.controllerFailureEnabled = rules.boolean(QStringLiteral("controllerFailure"), s.controllerFailureEnabled);
    s.radioLossEnabled = rules.boolean(QStringLiteral("radioLoss"), s.radioLossEnabled);
    s.minDistanceEnabled = rules.boolean(QStringLiteral("minDistance"), s.minDistanceEnabled);
    s.droneFailureEnabled = rules.boolean(QStringLiteral("droneFailure"), s.droneFailureEnabled);
    s.geofenceLookahead = r.number(QStringLiteral("geofenceLookahead"), s.geofenceLookahead);
    // Two-valued choices, read by their names (engine::toString).
    const auto choice = [&](const QString &key, auto current, std::initializer_list<decltype(current)> values) {
        if (!r.has(key))
            return current;
        const QString name = r.string(key, {});
        QStringList names;
        for (auto v : values) {
            if (name == QLatin1String(engine::toString(v)))
                return v;
            names << QLatin1String(engine::toString(v));
        }
        ctx.fail(r.path(key), QStringLiteral("unknown value '%1'; expected one of %2").arg(name, quotedList(names)));
        return current;
    };
    s.mocapRecovery = choice(QStringLiteral("mocapRecovery"), s.mocapRecovery, {engine::MocapRecovery::Rejoin, engine::MocapRecovery::Land});
    s.leaderLoss = choice(QStringLiteral("leaderLoss"), s.leaderLoss, {engine::LeaderLoss::Promote, engine::LeaderLoss::Land});
    s.mocapTimeout = r.number(QStringLiteral("mocapTimeout"), s.mocapTimeout);
    s.blindDescentThrustRatio = r.number(QStringLiteral("blindDescentThrustRatio"), s.blindDescentThrustRatio);
    JsonObjectReader fence(ctx, object.value(QStringLiteral("geofence")), r.path(QStringLiteral("geofence")));
    fence.allowOnly({QStringLiteral("min"), QStringLiteral("max")});
    s.geofence.min() = fence.vector3(QStringLiteral("min"), s.geofence.min());
    s.geofence.max() = fence.vector3(QStringLiteral("max"), s.geofence.max());
    s.geofenceHardMargin = r.number(QStringLiteral("geofenceHardMargin"), s.geofenceHardMargin);
    s.lowBatteryVoltage = r.number(QStringLiteral("lowBatteryVoltage"), s.lowBatteryVoltage);
    s.lowBatteryHoldTime = r.number(QStringLiteral("lowBatteryHoldTime"), s.lowBatteryHoldTime);
    s.maxConsecutiveRejections = static_cast<int>(r.integer(QStringLiteral("maxConsecutiveRejections"), s.maxConsecutiveRejections, 1, 100000));
    s.radioTimeout = r.number(QStringLiteral("radioTimeout"), s.radioTimeout);
    s.minDistance = r.number(QStringLiteral("minDistance"), s.minDistance);
    if (r.has(QStringLiteral("minDistanceResponse"))) {
        const QString name = r.string(QStringLiteral("minDistanceResponse"), {});
        if (const auto response = safetyResponseFromName(name))
            s.minDistanceResponse = *response;
        else
            ctx.fail(r.path(QStringLiteral("minDistanceResponse")),
                QStringLiteral("unknown response '%1'; expected one of %2").arg(name, quotedList(safetyResponseNames())));
    }
    return s;
}

engine::PreflightSettings readPreflight(JsonContext &ctx, const QJsonValue &value, const QString &path)
{
    engine::PreflightSettings s;
    JsonObjectReader r(ctx, value, path);
    r.allowOnly({QStringLiteral("minRestVoltage"), QStringLiteral("minAckRate"), QStringLiteral("maxPositionSpread"),
        QStringLiteral("steadyWindow"), QStringLiteral("maxRadioLoad"), QStringLiteral("maxYawError"), QStringLiteral("minDrones")});
    s.minRestVoltage = r.number(QStringLiteral("minRestVoltage"), s.minRestVoltage);
    s.minAckRate = r.number(QStringLiteral("minAckRate"), s.minAckRate);
    s.maxPositionSpread = r.number(QStringLiteral("maxPositionSpread"), s.maxPositionSpread);
    s.steadyWindow = r.number(QStringLiteral("steadyWindow"), s.steadyWindow);
    s.maxRadioLoad = r.number(QStringLiteral("maxRadioLoad"), s.maxRadioLoad);
    // Files speak degrees, as an operator measures a turned drone.
    s.maxYawError = r.number(QStringLiteral("maxYawError"), s.maxYawError * 180.0 / M_PI) * M_PI / 180.0;
    s.minDrones = static_cast<int>(r.integer(QStringLiteral("minDrones"), s.minDrones, 1, 10000));
    return s;
}

SimulationEntry readSimulation(JsonContext &ctx, const QJsonValue &value, const QString &path)
{
    SimulationEntry s;
    JsonObjectReader r(ctx, value, path);
    r.allowOnly({QStringLiteral("seed"), QStringLiteral("physicsRate"), QStringLiteral("mocap"),
        QStringLiteral("radio"), QStringLiteral("sensors")});
    s.seed = static_cast<std::uint64_t>(r.integer(QStringLiteral("seed"), static_cast<qint64>(s.seed), 0, kMaxExactInteger));
    s.physicsRate = r.number(QStringLiteral("physicsRate"), s.physicsRate);

    const QJsonObject object = value.toObject();
    JsonObjectReader m(ctx, object.value(QStringLiteral("mocap")), r.path(QStringLiteral("mocap")));
    m.allowOnly({QStringLiteral("rate"), QStringLiteral("latency"), QStringLiteral("positionNoise"),
        QStringLiteral("attitudeNoise"), QStringLiteral("dropoutProbability")});
    s.mocap.rate = m.number(QStringLiteral("rate"), s.mocap.rate);
    s.mocap.latency = m.number(QStringLiteral("latency"), s.mocap.latency);
    s.mocap.positionNoise = m.number(QStringLiteral("positionNoise"), s.mocap.positionNoise);
    s.mocap.attitudeNoise = m.number(QStringLiteral("attitudeNoise"), s.mocap.attitudeNoise);
    s.mocap.dropoutProbability = m.number(QStringLiteral("dropoutProbability"), s.mocap.dropoutProbability);

    JsonObjectReader rr(ctx, object.value(QStringLiteral("radio")), r.path(QStringLiteral("radio")));
    rr.allowOnly({QStringLiteral("uplinkLatency"), QStringLiteral("downlinkLatency"), QStringLiteral("lossProbability"),
        QStringLiteral("retransmissions"), QStringLiteral("retransmitDelay"), QStringLiteral("packetBudget"),
        QStringLiteral("queueCapacity")});
    s.radio.uplinkLatency = rr.number(QStringLiteral("uplinkLatency"), s.radio.uplinkLatency);
    s.radio.downlinkLatency = rr.number(QStringLiteral("downlinkLatency"), s.radio.downlinkLatency);
    s.radio.lossProbability = rr.number(QStringLiteral("lossProbability"), s.radio.lossProbability);
    s.radio.retransmissions = static_cast<int>(rr.integer(QStringLiteral("retransmissions"), s.radio.retransmissions, std::numeric_limits<int>::min(), kMaxInt));
    s.radio.retransmitDelay = rr.number(QStringLiteral("retransmitDelay"), s.radio.retransmitDelay);
    s.radio.packetBudget = rr.number(QStringLiteral("packetBudget"), s.radio.packetBudget);
    s.radio.queueCapacity = static_cast<int>(rr.integer(QStringLiteral("queueCapacity"), s.radio.queueCapacity, std::numeric_limits<int>::min(), kMaxInt));

    JsonObjectReader se(ctx, object.value(QStringLiteral("sensors")), r.path(QStringLiteral("sensors")));
    se.allowOnly({QStringLiteral("gyroNoise")});
    s.sensors.gyroNoise = se.number(QStringLiteral("gyroNoise"), s.sensors.gyroNoise);
    return s;
}

FaultEntry readFault(JsonContext &ctx, const QJsonValue &value, const QString &path, std::span<const QString> names)
{
    FaultEntry f;
    JsonObjectReader r(ctx, value, path);
    const QString kind = r.requiredString(QStringLiteral("kind"));
    const std::optional<FaultEntry::Kind> parsed =
        parseKind(ctx, r, kind, faultKindFromName, faultKindNames(), "fault");
    if (!parsed)
        return f;
    f.kind = *parsed;
    const QString note = QStringLiteral("for a %1 fault").arg(kind);
    const QString start = QStringLiteral("start");
    const QString end = QStringLiteral("end");
    const QString drone = QStringLiteral("drone");
    const QString value_ = QStringLiteral("value");
    switch (f.kind) {
    case FaultEntry::Kind::MocapLoss:
    case FaultEntry::Kind::TipOver: r.allowOnly({QStringLiteral("kind"), start, end, drone}, note); break;
    case FaultEntry::Kind::RadioBlackout:
        r.allowOnly({QStringLiteral("kind"), start, end, QStringLiteral("dongle")}, note);
        break;
    case FaultEntry::Kind::MotorFailure:
        r.allowOnly({QStringLiteral("kind"), start, drone, QStringLiteral("motor"), value_}, note);
        break;
    case FaultEntry::Kind::BatteryDrop:
    case FaultEntry::Kind::Displaced: r.allowOnly({QStringLiteral("kind"), start, drone, value_}, note); break;
    }
    f.start = r.requiredNumber(start);
    if (f.hasEnd())
        f.end = r.requiredNumber(end);
    if (f.kind == FaultEntry::Kind::RadioBlackout)
        f.target = static_cast<int>(r.integer(QStringLiteral("dongle"), -1, std::numeric_limits<int>::min(), kMaxInt));
    else
        f.target = resolveDrone(r, drone, names, r.path(drone));
    if (f.kind == FaultEntry::Kind::MotorFailure) {
        if (!r.has(QStringLiteral("motor")))
            ctx.fail(r.path(QStringLiteral("motor")), QStringLiteral("missing required field; expected 1..4 (M1..M4)"));
        // Files number the motors M1..M4 as the firmware does; Fault counts from 0.
        f.motor = static_cast<int>(r.integer(QStringLiteral("motor"), 1, std::numeric_limits<int>::min(), kMaxInt)) - 1;
    }
    if (!f.hasEnd())
        f.value = r.requiredNumber(value_);
    return f;
}

StudyScaling readStudy(JsonContext &ctx, const QJsonValue &value, const QString &path)
{
    StudyScaling study;
    JsonObjectReader r(ctx, value, path);
    r.allowOnly({QStringLiteral("start")});
    JsonObjectReader start(
        ctx,
        r.requiredValue(QStringLiteral("start"),
                        QStringLiteral("an object {\"shape\", \"spacing\", \"rotation\", \"centre\"}")),
        r.path(QStringLiteral("start")));
    start.allowOnly(
        {QStringLiteral("shape"), QStringLiteral("spacing"), QStringLiteral("rotation"), QStringLiteral("centre")});
    const QString shapeName = start.requiredString(QStringLiteral("shape"));
    const std::optional<formation::ShapeKind> kind = formation::shapeKindFromName(shapeName);
    // The start layout is made for any count, so it must be a built-in shape, not a slot list.
    if (!ctx.failed() && (!kind || *kind == formation::ShapeKind::Custom))
        ctx.fail(start.path(QStringLiteral("shape")),
                 QStringLiteral(
                     "unknown start shape '%1'; expected one of: line, column, diamond, square, wedge, v, circle, grid")
                     .arg(shapeName));
    if (ctx.failed())
        return study;
    study.start.kind = *kind;
    study.start.spacing = start.number(QStringLiteral("spacing"), study.start.spacing);
    study.start.rotation = start.number(QStringLiteral("rotation"), 0.0);
    study.start.centre = start.vector2(QStringLiteral("centre"), Eigen::Vector2d::Zero());
    study.start.altitude = 0.0; // on the floor
    return study;
}

} // namespace

Result<Mission> MissionReader::read(const QByteArray &json, const QString &sourceName)
{
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return makeError(sourceName + QStringLiteral(" at byte %1").arg(parseError.offset),
            QStringLiteral("malformed JSON: ") + parseError.errorString());
    if (!document.isObject())
        return makeError(sourceName, QStringLiteral("expected a JSON object at the top level"));

    JsonContext ctx(sourceName);
    const QJsonObject root = document.object();
    JsonObjectReader r(ctx, root, QString());
    r.allowOnly({QStringLiteral("name"), QStringLiteral("description"), QStringLiteral("swarm"),
                 QStringLiteral("formation"), QStringLiteral("controller"), QStringLiteral("phases"),
                 QStringLiteral("safety"), QStringLiteral("preflight"), QStringLiteral("simulation"),
                 QStringLiteral("faults"), QStringLiteral("study")});

    Mission mission;
    mission.name = r.requiredString(QStringLiteral("name"));
    mission.description = r.string(QStringLiteral("description"), {});

    JsonObjectReader swarm(ctx, r.requiredValue(QStringLiteral("swarm"), QStringLiteral("an object {\"drones\": [...]}")), QStringLiteral("swarm"));
    swarm.allowOnly({QStringLiteral("drones")});
    const QJsonArray drones = swarm.array(QStringLiteral("drones"), true);
    if (!ctx.failed() && drones.isEmpty())
        ctx.fail(QStringLiteral("swarm.drones"), QStringLiteral("expected at least one drone"));
    for (qsizetype i = 0; i < drones.size() && !ctx.failed(); ++i) {
        const QString path = elementPath(QStringLiteral("swarm.drones"), i);
        mission.drones.push_back(readDrone(ctx, drones.at(i), path));
    }
    if (ctx.failed())
        return ctx.error();
    const std::vector<QString> names = mission.droneNames();

    mission.formation = readFormation(ctx, root.value(QStringLiteral("formation")), QStringLiteral("formation"), names);
    mission.controller = readController(ctx, root.value(QStringLiteral("controller")), QStringLiteral("controller"));
    mission.safety = readSafety(ctx, root.value(QStringLiteral("safety")), QStringLiteral("safety"));
    mission.preflight = readPreflight(ctx, root.value(QStringLiteral("preflight")), QStringLiteral("preflight"));

    const QJsonArray phases = r.array(QStringLiteral("phases"), true);
    for (qsizetype i = 0; i < phases.size() && !ctx.failed(); ++i)
        mission.phases.push_back(readPhase(ctx, phases.at(i), elementPath(QStringLiteral("phases"), i), names));

    mission.simulation = readSimulation(ctx, root.value(QStringLiteral("simulation")), QStringLiteral("simulation"));
    const QJsonArray faults = r.array(QStringLiteral("faults"), false);
    for (qsizetype i = 0; i < faults.size() && !ctx.failed(); ++i)
        mission.faults.push_back(readFault(ctx, faults.at(i), elementPath(QStringLiteral("faults"), i), names));
    if (r.has(QStringLiteral("study")) && !ctx.failed())
        mission.study = readStudy(ctx, root.value(QStringLiteral("study")), QStringLiteral("study"));

    if (ctx.failed())
        return ctx.error();
    // One collision radius per mission (docs/missions.md): every formation's slots are checked
    // against the controller's R_r.
    mission.formation.collisionRadius = mission.controller.problem.collisionRadius;
    for (Phase &phase : mission.phases)
        phase.formation.collisionRadius = mission.controller.problem.collisionRadius;
    return mission;
}

} // namespace swarm::mission

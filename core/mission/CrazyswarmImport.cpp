#include "mission/CrazyswarmImport.h"

#include "formation/ShapeLayout.h"
#include "mission/JsonReader.h"

#include <yaml-cpp/yaml.h>

#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

// The Crazyswarm2 format as IMRCLab/crazyswarm2 defines it: the example crazyflie/config/crazyflies.yaml,
// docs2/usage.rst ("crazyflies.yaml") and docs2/howto.rst (virtual robots, connection: none), and
// how its code reads the file: crazyflie/launch/launch.py, crazyflie/src/crazyflie_server.cpp
// (robots.<name>.enabled, .type, .uri; robot_types.<type>.connection), crazyflie/scripts/chooser.py
// (robot_types.<type>.battery.voltage_warning / voltage_critical).

namespace swarm::mission {

namespace {

// The flight an import gets: Mission::builtInDefault()'s, re-centred on the swarm's start.
constexpr double kSpacing = 0.5;          // m, the default diamond's
constexpr double kAltitude = 1.0;         // m
constexpr double kEightWidth = 2.0;       // m
constexpr double kEightDepth = 1.0;       // m
constexpr double kMinGoToFormation = 8.0; // s, the default mission's go_to_formation
constexpr double kGatherSpeed = 0.5;      // m/s, slow enough for any start-to-slot leg
/// m kept between the fence and a start or the flown path: the supervisor lands a drone whose
/// position 0.3 s ahead (geofenceLookahead) is outside, so a start on the fence would never fly.
constexpr double kFenceMargin = 0.5;
/// V: Crazyswarm2 compares a battery's voltage at rest before a flight (chooser.py runs
/// `crazyflie battery` on the ground); safety.lowBatteryVoltage is compared with pm.vbat in flight,
/// which sags by about this much under hover load (engine::SafetySettings; the simulated
/// Crazyflie: 4.18 V at rest, 3.78 V hovering). Taken unchanged, a 3.75 V critical voltage landed
/// every drone of the fixture about 20 s after take-off on full batteries.
constexpr double kLoadSag = 0.3;
// MissionValidator's range for safety.lowBatteryVoltage is [2.5, 4.2] V; with kLoadSag taken off,
// a file's voltages must lie in:
constexpr double kMinVoltage = 2.8;
constexpr double kMaxVoltage = 4.2;

const QString kConnectionCrazyflie = QStringLiteral("crazyflie");
const QString kConnectionNone = QStringLiteral("none");

QString joinPath(const QString &parent, const QString &key)
{
    return parent.isEmpty() ? key : parent + QLatin1Char('.') + key;
}

QString keyText(const YAML::Node &key)
{
    return key.IsScalar() ? QString::fromStdString(key.Scalar()) : QString::fromStdString(YAML::Dump(key));
}

/// What a node is, for "expected X, got Y".
QString describe(const YAML::Node &node)
{
    if (!node.IsDefined() || node.IsNull())
        return QStringLiteral("nothing");
    if (node.IsMap())
        return QStringLiteral("a map");
    if (node.IsSequence())
        return QStringLiteral("a list");
    return QStringLiteral("'%1'").arg(QString::fromStdString(node.Scalar()));
}

bool contains(std::initializer_list<const char *> names, const QString &key)
{
    return std::any_of(names.begin(), names.end(), [&](const char *n) { return key == QLatin1String(n); });
}

/// One robot on its way to becoming a drone.
struct Robot
{
    QString name;
    QString type;
    DroneEntry drone;
};

class Importer
{
public:
    Importer(const QString &source, const CrazyswarmImport::Options &options)
        : m_source(source), m_options(options)
    {
    }

    Result<CrazyswarmImport> run(const YAML::Node &root);

private:
    Error error(const QString &path, const QString &what) const
    {
        return makeError(path.isEmpty() ? m_source : m_source + QStringLiteral(": ") + path, what);
    }

    /// Lists every key of `map` that is neither used nor a known Crazyswarm2 key SwarmStation ignores.
    void sortKeys(const YAML::Node &map, const QString &path, std::initializer_list<const char *> used,
                  std::initializer_list<const char *> unused)
    {
        for (auto it = map.begin(); it != map.end(); ++it) {
            const QString key = keyText(it->first);
            if (contains(used, key))
                continue;
            (contains(unused, key) ? m_result.unusedKeys : m_result.unknownKeys) << joinPath(path, key);
        }
    }

    Result<bool> boolean(const YAML::Node &node, const QString &path) const
    {
        bool value = false;
        if (!node.IsDefined())
            return error(path, QStringLiteral("missing; expected true or false"));
        if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
            return error(path, QStringLiteral("expected true or false, got %1").arg(describe(node)));
        return value;
    }

    Result<double> number(const YAML::Node &node, const QString &path, const QString &expected) const
    {
        double value = 0.0;
        if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
            return error(path, QStringLiteral("expected %1, got %2").arg(expected, describe(node)));
        return value;
    }

    Result<QString> string(const YAML::Node &node, const QString &path, const QString &expected) const
    {
        if (!node.IsDefined())
            return error(path, QStringLiteral("missing; expected %1").arg(expected));
        if (!node.IsScalar() || node.Scalar().empty())
            return error(path, QStringLiteral("expected %1, got %2").arg(expected, describe(node)));
        return QString::fromStdString(node.Scalar());
    }

    Result<Eigen::Vector3d> position(const YAML::Node &node, const QString &path) const
    {
        const QString expected = QStringLiteral("[x, y, z], three numbers in metres");
        if (!node.IsDefined())
            return error(path, QStringLiteral("missing; expected %1").arg(expected));
        if (!node.IsSequence() || node.size() != 3)
            return error(path, QStringLiteral("expected %1, got %2%3").arg(expected, describe(node),
                node.IsSequence() ? QStringLiteral(" of %1").arg(node.size()) : QString()));
        Eigen::Vector3d p;
        for (int i = 0; i < 3; ++i) {
            Result<double> c = number(node[static_cast<std::size_t>(i)], elementPath(path, i), QStringLiteral("a number in metres"));
            if (!c)
                return c.error();
            p[i] = c.value();
        }
        return p;
    }

    Result<int> rigidBodyId(const Robot &robot, int order, const QString &path) const;
    /// The type's connection ("crazyflie" or "none"); checks the type once.
    Result<QString> connection(const QString &type, const QString &robotPath);
    /// Checks a type a drone uses, lists its keys, and reads its critical battery voltage.
    Status useType(const QString &type);
    Result<Robot> readRobot(const QString &name, const YAML::Node &node, const QString &path);
    Status checkUnique(const std::vector<Robot> &robots, const Robot &robot, const QString &path) const;
    void buildMission(const std::vector<Robot> &robots);
    Status validate(const std::vector<Robot> &robots) const;

    const QString m_source;
    const CrazyswarmImport::Options m_options;
    /// robot_types when the file has a non-empty one. Optional rather than an undefined Node: yaml-cpp
    /// throws when a missing key's node is assigned.
    std::optional<YAML::Node> m_types;
    std::set<QString> m_usedTypes;
    std::map<QString, double> m_criticalVoltage; ///< by type
    CrazyswarmImport m_result;
};

Result<QString> Importer::connection(const QString &type, const QString &robotPath)
{
    const QString typePath = QStringLiteral("robot_types.") + type;
    if (!m_types)
        return error(robotPath + QStringLiteral(".type"),
            QStringLiteral("type '%1' is not defined: the file has no robot_types; expected a robot_types map that defines it").arg(type));
    const YAML::Node node = std::as_const(*m_types)[type.toStdString()];
    if (!node.IsDefined()) {
        QStringList names;
        for (auto it = m_types->begin(); it != m_types->end(); ++it)
            names << keyText(it->first);
        return error(robotPath + QStringLiteral(".type"), QStringLiteral("type '%1' is not in robot_types; expected one of: %2")
                                                          .arg(type, names.join(QStringLiteral(", "))));
    }
    if (!node.IsMap())
        return error(typePath, QStringLiteral("expected a map {motion_capture, big_quad, battery, ...}, got %1").arg(describe(node)));
    // crazyflie_server.cpp: a type without "connection" is a Crazyflie; "none" is a tracked object.
    if (!node["connection"].IsDefined())
        return kConnectionCrazyflie;
    Result<QString> value = string(node["connection"], typePath + QStringLiteral(".connection"), QStringLiteral("crazyflie or none"));
    if (!value)
        return value;
    if (value.value() != kConnectionCrazyflie && value.value() != kConnectionNone)
        return error(typePath + QStringLiteral(".connection"),
            QStringLiteral("unknown connection '%1'; expected crazyflie or none").arg(value.value()));
    return value;
}

Status Importer::useType(const QString &type)
{
    if (!m_usedTypes.insert(type).second)
        return Done{};
    const QString path = QStringLiteral("robot_types.") + type;
    const YAML::Node node = std::as_const(*m_types)[type.toStdString()];
    sortKeys(node, path, {"battery", "connection"},
        {"motion_capture", "big_quad", "firmware_params", "firmware_logging", "reference_frame"});
    const YAML::Node battery = node["battery"];
    if (!battery.IsDefined())
        return Done{};
    const QString batteryPath = path + QStringLiteral(".battery");
    if (!battery.IsMap())
        return error(batteryPath, QStringLiteral("expected a map {voltage_warning, voltage_critical}, got %1").arg(describe(battery)));
    sortKeys(battery, batteryPath, {"voltage_critical", "voltage_warning"}, {});
    const QString expected = QStringLiteral("a voltage in [%1, %2] V").arg(kMinVoltage).arg(kMaxVoltage);
    for (const char *key : {"voltage_warning", "voltage_critical"}) {
        if (!battery[key].IsDefined())
            continue;
        const QString keyPath = joinPath(batteryPath, QLatin1String(key));
        Result<double> v = number(battery[key], keyPath, expected);
        if (!v)
            return v.error();
        if (v.value() < kMinVoltage || v.value() > kMaxVoltage)
            return error(keyPath, QStringLiteral("expected %1, got %2").arg(expected).arg(v.value()));
        if (qstrcmp(key, "voltage_critical") == 0)
            m_criticalVoltage[type] = v.value();
        else
            m_result.unusedKeys << keyPath; // an advisory colour in chooser.py; no rule acts on it
    }
    return Done{};
}

Result<int> Importer::rigidBodyId(const Robot &robot, int order, const QString &path) const
{
    switch (m_options.rigidBodyRule) {
    case RigidBodyRule::NameNumber: {
        static const QRegularExpression trailingDigits(QStringLiteral("(\\d+)$"));
        const QRegularExpressionMatch match = trailingDigits.match(robot.name);
        bool ok = false;
        const int id = match.hasMatch() ? match.captured(1).toInt(&ok) : 0;
        if (!ok || id < 1)
            return error(path, QStringLiteral("no rigid-body id in the name '%1'; expected a name ending in a number >= 1 "
                                              "such as cf231, or the address or order rule").arg(robot.name));
        return id;
    }
    case RigidBodyRule::AddressByte: {
        const int id = robot.drone.uri.lastAddressByte();
        if (id < 1)
            return error(path + QStringLiteral(".uri"), QStringLiteral("address byte 00 is no rigid-body id; expected a last address byte "
                                                                       "of 01 to FF, or the name or order rule"));
        return id;
    }
    case RigidBodyRule::FileOrder:
        return order;
    }
    return order;
}

Result<Robot> Importer::readRobot(const QString &name, const YAML::Node &node, const QString &path)
{
    Robot robot;
    robot.name = name;
    robot.drone.name = name;
    static const QRegularExpression namePattern(QStringLiteral("^[A-Za-z0-9_.-]{1,32}$"));
    if (!namePattern.match(name).hasMatch())
        return error(path, QStringLiteral("the name '%1' is no SwarmStation drone name; expected 1-32 letters, digits, '_', '.' or '-'").arg(name));
    Result<QString> uri = string(node["uri"], path + QStringLiteral(".uri"), QStringLiteral("a radio URI such as radio://0/80/2M/E7E7E7E7E7"));
    if (!uri)
        return uri.error();
    Result<radio::RadioUri> parsed = radio::RadioUri::parse(uri.value());
    if (!parsed)
        return error(path + QStringLiteral(".uri"), parsed.error().toString()
            + QStringLiteral("; expected radio://<dongle>/<channel>/<250K|1M|2M>/<address>, e.g. radio://0/80/2M/E7E7E7E7E7"));
    robot.drone.uri = parsed.value();
    Result<Eigen::Vector3d> start = position(node["initial_position"], path + QStringLiteral(".initial_position"));
    if (!start)
        return start.error();
    robot.drone.initialPosition = start.value();
    sortKeys(node, path, {"enabled", "uri", "initial_position", "type"},
        {"firmware_params", "firmware_logging", "reference_frame", "id"});
    return robot;
}

Status Importer::checkUnique(const std::vector<Robot> &robots, const Robot &robot, const QString &path) const
{
    const radio::RadioUri &uri = robot.drone.uri;
    for (const Robot &other : robots) {
        const QString otherPath = QStringLiteral("robots.") + other.name;
        const radio::RadioUri &o = other.drone.uri;
        if (o == uri)
            return error(path + QStringLiteral(".uri"), QStringLiteral("%1 is also %2's URI; expected one URI per Crazyflie")
                                                        .arg(uri.toString(), otherPath));
        // MissionValidator's rule: broadcasts address a drone by its last address byte, per
        // dongle and channel (Crazyswarm2's server uses the same byte as the robot's id).
        if (o.dongleIndex == uri.dongleIndex && o.channel == uri.channel && o.lastAddressByte() == uri.lastAddressByte())
            return error(path + QStringLiteral(".uri"),
                QStringLiteral("address byte %1 of %2 is also %3's (%4) on dongle %5, channel %6; expected a unique last "
                               "address byte per dongle and channel")
                    .arg(uri.lastAddressByte(), 2, 16, QLatin1Char('0')).arg(uri.toString(), otherPath, o.toString())
                    .arg(uri.dongleIndex).arg(uri.channel));
        if (other.drone.rigidBodyId == robot.drone.rigidBodyId) {
            const QString rule = m_options.rigidBodyRule == RigidBodyRule::AddressByte ? QStringLiteral("the last URI address byte")
                                                                                     : QStringLiteral("the number ending the name");
            return error(m_options.rigidBodyRule == RigidBodyRule::AddressByte ? path + QStringLiteral(".uri") : path,
                QStringLiteral("rigid body %1 (%2) is also %3's; expected one rigid body per robot, or another rule (name, address, order)")
                    .arg(robot.drone.rigidBodyId).arg(rule, otherPath));
        }
    }
    return Done{};
}

void Importer::buildMission(const std::vector<Robot> &robots)
{
    Mission &m = m_result.mission;
    const Mission defaults = Mission::builtInDefault();
    const int n = static_cast<int>(robots.size());
    const QString file = QFileInfo(m_source).fileName();
    m.name = QFileInfo(m_source).completeBaseName();
    if (m.name.trimmed().isEmpty())
        m.name = QStringLiteral("crazyswarm-import");
    for (const Robot &r : robots) {
        m.drones.push_back(r.drone);
        m_result.droneTypes << r.type;
    }

    // Fly where the swarm stands: the formation and the figure-eight centre on the starts' mean.
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Robot &r : robots)
        centre += r.drone.initialPosition.head<2>();
    centre /= n;
    centre = (centre * 100.0).array().round() / 100.0; // cm, so the file reads cleanly

    // The default's diamond when the count allows one, else a grid (admits any count).
    const formation::ShapeKind kind = formation::ShapeLayout::admits(formation::ShapeKind::Diamond, n)
        ? formation::ShapeKind::Diamond : formation::ShapeKind::Grid;
    m.formation = defaults.formation;
    m.formation.shape = formation::Shape::builtIn(kind, kSpacing);
    m.formation.shape.altitude = kAltitude;
    m.formation.shape.centre = centre;
    m.controller = defaults.controller;
    m.simulation = defaults.simulation;
    m.safety = defaults.safety;

    std::vector<Eigen::Vector3d> formationSlots;
    if (auto positions = m.formation.shape.slotPositions(n))
        formationSlots = positions.value();
    double farthest = 0.0; // start to slot, an upper bound whatever the assignment
    for (const Robot &r : robots)
        for (const Eigen::Vector3d &s : formationSlots)
            farthest = std::max(farthest, (s - r.drone.initialPosition).norm());

    m.phases = defaults.phases;
    for (Phase &p : m.phases) {
        if (p.kind == Phase::Kind::GoToFormation)
            p.duration = std::max(kMinGoToFormation, std::ceil(farthest / kGatherSpeed));
        if (p.kind == Phase::Kind::Trajectory) {
            p.trajectory.kind = TrajectoryKind::FigureEight;
            p.trajectory.centre = centre;
            p.trajectory.width = kEightWidth;
            p.trajectory.depth = kEightDepth;
        }
    }
    m.description = QStringLiteral("Imported from %1 (a Crazyswarm2 swarm file): %2 Crazyflie(s) take off to %3 m, "
                                   "form a %4 and fly a figure-eight about [%5, %6], then land.")
                        .arg(file).arg(n).arg(kAltitude)
                        .arg(kind == formation::ShapeKind::Diamond ? QStringLiteral("diamond") : QStringLiteral("grid"))
                        .arg(centre.x()).arg(centre.y());

    // The battery rule is one voltage for the swarm: the highest critical voltage of the drones'
    // types, so no drone flies on below its own type's threshold, less the sag under load.
    for (const Robot &r : robots) {
        const auto it = m_criticalVoltage.find(r.type);
        if (it == m_criticalVoltage.end())
            continue;
        if (!m_result.criticalVoltage || it->second > *m_result.criticalVoltage) {
            m_result.criticalVoltage = it->second;
            m_result.lowBatterySource = QStringLiteral("robot_types.%1.battery.voltage_critical").arg(r.type);
        }
    }
    if (m_result.criticalVoltage)
        m.safety.lowBatteryVoltage = std::round((*m_result.criticalVoltage - kLoadSag) * 1000.0) / 1000.0; // mV

    // Grow the fence (never shrink it) to hold every start and the flown path with a margin.
    Eigen::AlignedBox3d needed;
    const Eigen::Vector3d margin(kFenceMargin, kFenceMargin, kFenceMargin);
    for (const Robot &r : robots) {
        const Eigen::Vector3d p = r.drone.initialPosition;
        needed.extend(Eigen::Vector3d(p.x() - kFenceMargin, p.y() - kFenceMargin, p.z() - 0.1));
        needed.extend(p + margin);
    }
    const Eigen::Vector3d eight(kEightWidth / 2.0, kEightDepth / 2.0, 0.0);
    for (const Eigen::Vector3d &s : formationSlots) {
        needed.extend(s - eight - margin);
        needed.extend(s + eight + margin);
    }
    Eigen::AlignedBox3d &fence = m.safety.geofence;
    if (!fence.contains(needed)) {
        fence.extend(needed);
        fence.min() = (fence.min() * 10.0).array().floor() / 10.0; // dm, outward
        fence.max() = (fence.max() * 10.0).array().ceil() / 10.0;
        m_result.geofenceGrown = true;
    }
}

/// Mission::validate's error, re-homed from the mission's drone paths to the YAML robots.
Status Importer::validate(const std::vector<Robot> &robots) const
{
    const Status valid = m_result.mission.validate(m_source);
    if (valid)
        return valid;
    const Error &e = valid.error();
    static const QRegularExpression dronePath(QStringLiteral("^swarm\\.drones\\[(\\d+)\\](?:\\.(\\w+))?(.*)$"));
    const QString prefix = m_source + QStringLiteral(": ");
    const QString path = e.where.startsWith(prefix) ? e.where.mid(prefix.size()) : e.where;
    const QRegularExpressionMatch match = dronePath.match(path);
    const std::size_t index = match.hasMatch() ? match.captured(1).toUInt() : robots.size();
    if (index >= robots.size())
        return error(QString(), QStringLiteral("the imported mission does not validate: %1: %2").arg(path, e.what));
    const QString field = match.captured(2);
    QString yamlPath = QStringLiteral("robots.") + robots[index].name;
    if (field == QLatin1String("uri"))
        yamlPath += QStringLiteral(".uri");
    else if (field == QLatin1String("initialPosition"))
        yamlPath += QStringLiteral(".initial_position") + match.captured(3);
    return error(yamlPath, e.what);
}

Result<CrazyswarmImport> Importer::run(const YAML::Node &root)
{
    if (!root.IsMap())
        return error(QString(), QStringLiteral("expected a YAML map with robots and robot_types at the top level, got %1").arg(describe(root)));
    sortKeys(root, QString(), {"fileversion", "robots", "robot_types", "all"}, {});
    if (const YAML::Node version = root["fileversion"]; version.IsDefined()) {
        int value = 0;
        if (!version.IsScalar() || !YAML::convert<int>::decode(version, value))
            return error(QStringLiteral("fileversion"), QStringLiteral("expected an integer, got %1").arg(describe(version)));
        m_result.fileVersion = value;
    }
    if (const YAML::Node all = root["all"]; all.IsDefined()) {
        // Firmware parameters, logging, frames and broadcast repeats for every robot: the
        // Crazyswarm2 server's business, nothing a mission says.
        if (all.IsMap())
            sortKeys(all, QStringLiteral("all"), {}, {"firmware_logging", "firmware_params", "reference_frame", "broadcasts"});
        else
            m_result.unusedKeys << QStringLiteral("all");
    }
    if (const YAML::Node types = root["robot_types"]; types.IsDefined()) {
        if (!types.IsMap())
            return error(QStringLiteral("robot_types"), QStringLiteral("expected a map of type name -> {motion_capture, big_quad, battery, ...}, got %1").arg(describe(types)));
        if (types.size() > 0)
            m_types.emplace(types);
    }

    const YAML::Node robotsNode = root["robots"];
    if (!robotsNode.IsDefined())
        return error(QStringLiteral("robots"), QStringLiteral("missing; expected a map of robot name -> {enabled, uri, initial_position, type}"));
    if (!robotsNode.IsMap())
        return error(QStringLiteral("robots"), QStringLiteral("expected a map of robot name -> {enabled, uri, initial_position, type}, got %1").arg(describe(robotsNode)));

    std::vector<Robot> robots;
    std::set<QString> names;
    for (auto it = robotsNode.begin(); it != robotsNode.end(); ++it) {
        const QString name = keyText(it->first);
        const QString path = QStringLiteral("robots.") + name;
        if (!names.insert(name).second)
            return error(path, QStringLiteral("defined twice; expected unique robot names"));
        const YAML::Node node = it->second;
        if (!node.IsMap())
            return error(path, QStringLiteral("expected a map {enabled, uri, initial_position, type}, got %1").arg(describe(node)));
        Result<bool> enabled = boolean(node["enabled"], path + QStringLiteral(".enabled"));
        if (!enabled)
            return enabled.error();
        if (!enabled.value()) {
            m_result.skipped.push_back({name, QStringLiteral("enabled: false")});
            continue;
        }
        Result<QString> type = string(node["type"], path + QStringLiteral(".type"), QStringLiteral("a type name from robot_types"));
        if (!type)
            return type.error();
        Result<QString> link = connection(type.value(), path);
        if (!link)
            return link.error();
        if (link.value() == kConnectionNone) {
            m_result.skipped.push_back({name, QStringLiteral("robot_types.%1.connection: none (a tracked object, not a Crazyflie)").arg(type.value())});
            continue;
        }
        Result<Robot> robot = readRobot(name, node, path);
        if (!robot)
            return robot.error();
        robot.value().type = type.value();
        Result<int> id = rigidBodyId(robot.value(), static_cast<int>(robots.size()) + 1, path);
        if (!id)
            return id.error();
        robot.value().drone.rigidBodyId = id.value();
        if (Status unique = checkUnique(robots, robot.value(), path); !unique)
            return unique.error();
        if (Status typeOk = useType(type.value()); !typeOk)
            return typeOk.error();
        robots.push_back(std::move(robot).value());
    }
    if (robots.empty())
        return error(QStringLiteral("robots"), QStringLiteral("no enabled Crazyflie among %1 robot(s); expected at least one with enabled: true").arg(names.size()));
    if (m_types) {
        for (auto it = m_types->begin(); it != m_types->end(); ++it)
            if (!m_usedTypes.contains(keyText(it->first)))
                m_result.unusedKeys << QStringLiteral("robot_types.") + keyText(it->first);
    }
    buildMission(robots);
    if (Status valid = validate(robots); !valid)
        return valid.error();
    return std::move(m_result);
}

} // namespace

QString rigidBodyRuleName(RigidBodyRule rule)
{
    switch (rule) {
    case RigidBodyRule::NameNumber:
        return QStringLiteral("name");
    case RigidBodyRule::AddressByte:
        return QStringLiteral("address");
    case RigidBodyRule::FileOrder:
        return QStringLiteral("order");
    }
    return {};
}

std::optional<RigidBodyRule> rigidBodyRuleFromName(const QString &name)
{
    for (RigidBodyRule rule : {RigidBodyRule::NameNumber, RigidBodyRule::AddressByte, RigidBodyRule::FileOrder})
        if (rigidBodyRuleName(rule) == name)
            return rule;
    return std::nullopt;
}

Result<CrazyswarmImport> CrazyswarmImport::fromYaml(const QByteArray &yaml, const QString &sourceName, const Options &options)
{
    YAML::Node root;
    try {
        root = YAML::Load(yaml.toStdString());
    } catch (const YAML::Exception &e) {
        // Marks count from 0; editors from 1.
        return makeError(QStringLiteral("%1:%2:%3").arg(sourceName).arg(e.mark.line + 1).arg(e.mark.column + 1),
            QStringLiteral("not YAML: ") + QString::fromStdString(e.msg));
    }
    try {
        return Importer(sourceName, options).run(root);
    } catch (const YAML::Exception &e) {
        // Node access does not throw on the checked paths; keep a reason should it ever.
        return makeError(sourceName, QStringLiteral("unreadable YAML: ") + QString::fromStdString(e.what()));
    }
}

Result<CrazyswarmImport> CrazyswarmImport::fromFile(const QString &path, const Options &options)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return makeError(path, QStringLiteral("cannot open: ") + file.errorString());
    return fromYaml(file.readAll(), path, options);
}

} // namespace swarm::mission

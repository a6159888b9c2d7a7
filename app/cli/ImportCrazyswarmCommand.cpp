#include "ImportCrazyswarmCommand.h"

#include "CliSupport.h"
#include "RunStoreArguments.h"

#include "mission/CrazyswarmImport.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QTextStream>

namespace swarm::cli {

namespace {

using mission::CrazyswarmImport;

QJsonArray vectorJson(const Eigen::Vector3d &v)
{
    return QJsonArray{v.x(), v.y(), v.z()};
}

QString vectorText(const Eigen::Vector3d &v)
{
    return QStringLiteral("[%1, %2, %3]").arg(v.x()).arg(v.y()).arg(v.z());
}

QJsonObject importJson(const QString &source, const QString &out, mission::RigidBodyRule rule, const CrazyswarmImport &r)
{
    const mission::Mission &m = r.mission;
    QJsonArray drones;
    for (std::size_t i = 0; i < m.drones.size(); ++i) {
        const mission::DroneEntry &d = m.drones[i];
        drones.append(QJsonObject{
            {QStringLiteral("name"), d.name},
            {QStringLiteral("uri"), d.uri.toString()},
            {QStringLiteral("rigid_body_id"), d.rigidBodyId},
            {QStringLiteral("initial_position"), vectorJson(d.initialPosition)},
            {QStringLiteral("type"), r.droneTypes.value(static_cast<qsizetype>(i))},
        });
    }
    QJsonArray skipped;
    for (const CrazyswarmImport::Skipped &s : r.skipped)
        skipped.append(QJsonObject{{QStringLiteral("name"), s.name}, {QStringLiteral("reason"), s.reason}});
    return QJsonObject{
        {QStringLiteral("source"), source},
        {QStringLiteral("out"), out},
        {QStringLiteral("mission_name"), m.name},
        {QStringLiteral("file_version"), r.fileVersion ? QJsonValue(*r.fileVersion) : QJsonValue()},
        {QStringLiteral("rigid_body_ids"), mission::rigidBodyRuleName(rule)},
        {QStringLiteral("drones"), drones},
        {QStringLiteral("not_imported"), skipped},
        {QStringLiteral("low_battery_voltage"), m.safety.lowBatteryVoltage},
        {QStringLiteral("low_battery_source"), r.lowBatterySource.isEmpty() ? QJsonValue() : QJsonValue(r.lowBatterySource)},
        {QStringLiteral("critical_voltage"), r.criticalVoltage ? QJsonValue(*r.criticalVoltage) : QJsonValue()},
        {QStringLiteral("geofence"), QJsonObject{{QStringLiteral("min"), vectorJson(m.safety.geofence.min())},
                                                 {QStringLiteral("max"), vectorJson(m.safety.geofence.max())},
                                                 {QStringLiteral("grown"), r.geofenceGrown}}},
        {QStringLiteral("unused_keys"), QJsonArray::fromStringList(r.unusedKeys)},
        {QStringLiteral("unknown_keys"), QJsonArray::fromStringList(r.unknownKeys)},
    };
}

void printReport(const QString &source, const QString &out, const CrazyswarmImport &r)
{
    const mission::Mission &m = r.mission;
    QTextStream text(stdout);
    text << "Imported " << m.drones.size() << " Crazyflie(s) from " << source << " into " << out << ":\n";
    for (std::size_t i = 0; i < m.drones.size(); ++i) {
        const mission::DroneEntry &d = m.drones[i];
        text << QStringLiteral("  %1  %2  rigid body %3  start %4 m  type %5\n")
                    .arg(d.name, -8).arg(d.uri.toString(), -27).arg(d.rigidBodyId, -4)
                    .arg(vectorText(d.initialPosition), r.droneTypes.value(static_cast<qsizetype>(i)));
    }
    for (const CrazyswarmImport::Skipped &s : r.skipped)
        text << "Not imported: " << s.name << " (" << s.reason << ")\n";
    text << "safety.lowBatteryVoltage: " << m.safety.lowBatteryVoltage << " V (";
    if (r.criticalVoltage)
        text << r.lowBatterySource << ' ' << *r.criticalVoltage << " V at rest, less " << *r.criticalVoltage - m.safety.lowBatteryVoltage
             << " V of sag under load";
    else
        text << "no voltage_critical in the drones' types; the mission default";
    text << ")\n";
    if (r.geofenceGrown)
        text << "safety.geofence grown to min " << vectorText(m.safety.geofence.min()) << ", max "
             << vectorText(m.safety.geofence.max()) << " m to hold the start positions and the flight\n";
    // Ignored keys are warnings: on stderr, so stdout stays the report.
    QTextStream err(stderr);
    for (const QString &key : r.unusedKeys)
        err << source << ": " << key << ": not used by SwarmStation, ignored\n";
    for (const QString &key : r.unknownKeys)
        err << source << ": " << key << ": not a Crazyswarm2 key, ignored\n";
}

} // namespace

int runImportCrazyswarm(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Turns a Crazyswarm2 swarm file (crazyflies.yaml) into a mission file: every robot with "
        "enabled: true becomes a drone (name, uri, initial_position); the rest is a default flight "
        "for that many drones (take off to 1 m, diamond or grid, figure-eight, land) centred on the "
        "starts. safety.lowBatteryVoltage is the highest voltage_critical of the drones' types less "
        "0.3 V (Crazyswarm2 measures at rest, SwarmStation in flight, under load); the "
        "geofence grows when the starts or the flight need it. Disabled robots, and keys the import "
        "does not use, are listed. Nothing is written on an error. See docs/missions.md, "
        "\"Importing a Crazyswarm2 swarm file\"."));
    const QCommandLineOption help = parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("The Crazyswarm2 crazyflies.yaml."));
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("The mission file to write (required)."), QStringLiteral("mission.json"));
    const QCommandLineOption ids(QStringLiteral("rigid-body-ids"),
        QStringLiteral("Where each drone's mocap rigidBodyId comes from: name (the number ending the robot's name, "
                       "cf231 -> 231; the default), address (the URI's last address byte) or order (1, 2, ... in file order)."),
        QStringLiteral("rule"), QStringLiteral("name"));
    const QCommandLineOption force(QStringLiteral("force"), QStringLiteral("Overwrite an existing --out file."));
    const QCommandLineOption json(QStringLiteral("json"),
        QStringLiteral("Print the report as one JSON object (ignored keys included) instead of text."));
    parser.addOptions({out, ids, force, json});
    if (auto exit = parseArguments(parser, help, arguments, 1))
        return *exit;
    if (parser.positionalArguments().isEmpty())
        return fail(QStringLiteral("missing the Crazyswarm2 file (crazyflies.yaml); try --help"));
    if (!parser.isSet(out) || parser.value(out).isEmpty())
        return fail(QStringLiteral("missing --out mission.json; try --help"));
    const QString source = parser.positionalArguments().constFirst();
    const QString target = parser.value(out);
    const std::optional<mission::RigidBodyRule> rule = mission::rigidBodyRuleFromName(parser.value(ids));
    if (!rule)
        return fail(QStringLiteral("--rigid-body-ids \"%1\": expected name, address or order").arg(parser.value(ids)));
    if (QFileInfo::exists(target) && !parser.isSet(force))
        return fail(QStringLiteral("%1: exists; use --force to overwrite").arg(target));

    CrazyswarmImport::Options options;
    options.rigidBodyRule = *rule;
    const Result<CrazyswarmImport> imported = CrazyswarmImport::fromFile(source, options);
    if (!imported)
        return fail(imported.error().toString());

    // QSaveFile: a failed write leaves no half mission behind.
    QSaveFile file(target);
    if (!file.open(QIODevice::WriteOnly) || file.write(imported.value().mission.toJson()) < 0 || !file.commit())
        return fail(QStringLiteral("%1: cannot write: %2").arg(target, file.errorString()));

    if (parser.isSet(json))
        QTextStream(stdout) << QJsonDocument(importJson(source, target, *rule, imported.value())).toJson(QJsonDocument::Compact) << '\n';
    else
        printReport(source, target, imported.value());
    return 0;
}

} // namespace swarm::cli

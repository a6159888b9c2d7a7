#pragma once

#include "mission/Mission.h"
#include "util/Result.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace swarm::mission {

/// How an imported robot gets its mission rigidBodyId. Crazyswarm2 has no such id: its mocap node
/// finds a robot by name (vendor tracking) or by marker configuration and initial position
/// (librigidbodytracker), so the id SwarmStation's NatNet client needs is derived (docs/missions.md,
/// "Importing a Crazyswarm2 swarm file").
enum class RigidBodyRule {
    NameNumber,  ///< the digits that end the robot's name: cf231 -> 231 (the Crazyswarm convention)
    AddressByte, ///< the URI's last address byte, the id Crazyswarm2's server gives the robot
    FileOrder,   ///< 1, 2, 3 ... in the order the imported robots appear in the file
};

/// "name", "address", "order" (the CLI's --rigid-body-ids values).
QString rigidBodyRuleName(RigidBodyRule rule);
std::optional<RigidBodyRule> rigidBodyRuleFromName(const QString &name);

/**
 * A Crazyswarm2 swarm file (crazyflie/config/crazyflies.yaml of IMRCLab/crazyswarm2, described in
 * its docs2/usage.rst) turned into a SwarmStation mission: each enabled Crazyflie becomes a drone,
 * the rest of the mission is a default flight sized for the drone count, and the geofence is grown
 * when the start positions or the flight need it. The only YAML code of the project lives here.
 *
 * Errors name the file and the YAML key path ("crazyflies.yaml: robots.cf231.uri: ..."). Keys the
 * import does not use never fail it; they are listed, so nothing is dropped silently.
 */
class CrazyswarmImport
{
public:
    struct Options
    {
        RigidBodyRule rigidBodyRule = RigidBodyRule::NameNumber;
    };

    /// A robot of the file that is not a mission drone, and why ("enabled: false").
    struct Skipped
    {
        QString name;
        QString reason;
    };

    Mission mission;                 ///< validates (Mission::validate)
    QStringList droneTypes;          ///< robot_types entry of each mission drone, same order
    std::optional<int> fileVersion;  ///< "fileversion", when the file has one
    std::vector<Skipped> skipped;    ///< robots in the file that are not drones, in file order
    /// Key path of the battery threshold safety.lowBatteryVoltage came from; empty when no
    /// imported robot's type has one and the mission default stayed.
    QString lowBatterySource;
    /// [V] that threshold, a voltage at rest; safety.lowBatteryVoltage is it less 0.3 V, the sag
    /// of a hovering Crazyflie's battery (docs/missions.md).
    std::optional<double> criticalVoltage;
    bool geofenceGrown = false;      ///< safety.geofence is larger than the mission default
    QStringList unusedKeys;          ///< Crazyswarm2 keys SwarmStation has no use for
    QStringList unknownKeys;         ///< keys the Crazyswarm2 format does not define (typos?)

    /// `sourceName` starts every error and names the mission (its base name).
    static Result<CrazyswarmImport> fromYaml(const QByteArray &yaml, const QString &sourceName,
                                             const Options &options);
    static Result<CrazyswarmImport> fromFile(const QString &path, const Options &options);
};

} // namespace swarm::mission

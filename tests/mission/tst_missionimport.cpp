// Crazyswarm2 swarm files into missions (core/mission/CrazyswarmImport, docs/missions.md,
// "Importing a Crazyswarm2 swarm file"): the fixture imports into a mission that validates and
// reads back with the same drones; every kind of bad input is one error naming the YAML key path;
// keys the import does not use are listed, not dropped.
#include "mission/CrazyswarmImport.h"

#include <QFile>
#include <QTest>

using swarm::mission::CrazyswarmImport;
using swarm::mission::Mission;
using swarm::mission::RigidBodyRule;

namespace {

const QString kSource = QStringLiteral("crazyflies.yaml");

QString fixturePath() { return QStringLiteral(SWARM_MISSION_TEST_DATA "/crazyflies.yaml"); }

/// One enabled robot under "robots:", in the example file's layout.
QByteArray robot(const char *name, const char *uri, const char *position = "[0.0, 0.0, 0.0]",
                 const char *type = "cf21", const char *extra = "")
{
    return QByteArray("  ") + name + ":\n    enabled: true\n    uri: " + uri + "\n    initial_position: " + position
           + "\n    type: " + type + "\n" + extra;
}

const QByteArray kTypes = "robot_types:\n  cf21:\n    big_quad: false\n    battery:\n"
                          "      voltage_warning: 3.8\n      voltage_critical: 3.7\n";

QByteArray swarmFile(const QByteArray &robots, const QByteArray &types = kTypes)
{
    return "fileversion: 3\nrobots:\n" + robots + types;
}

CrazyswarmImport::Options rule(RigidBodyRule r)
{
    CrazyswarmImport::Options options;
    options.rigidBodyRule = r;
    return options;
}

QStringList strings(std::initializer_list<const char *> list)
{
    QStringList out;
    for (const char *s : list)
        out << QString::fromUtf8(s);
    return out;
}

std::vector<QString> names(std::initializer_list<const char *> list)
{
    const QStringList s = strings(list);
    return {s.begin(), s.end()};
}

QStringList sorted(QStringList list)
{
    list.sort();
    return list;
}

} // namespace

Q_DECLARE_METATYPE(RigidBodyRule)

class TstCrazyswarmImport : public QObject
{
    Q_OBJECT

private slots:
    void importsTheFixture();
    void roundTripsThroughMissionJson();
    void rigidBodyRules_data();
    void rigidBodyRules();
    void growsTheGeofenceForFarStarts();
    void skipsTrackedObjects();
    void largeSwarmGetsAGrid();
    void rejectsBadInput_data();
    void rejectsBadInput();
};

void TstCrazyswarmImport::importsTheFixture()
{
    auto imported = CrazyswarmImport::fromFile(fixturePath(), {});
    QVERIFY2(imported.ok(), qPrintable(imported ? QString() : imported.error().toString()));
    const CrazyswarmImport &r = imported.value();
    const Mission &m = r.mission;
    QCOMPARE(m.name, QStringLiteral("crazyflies"));
    QCOMPARE(m.droneNames(), names({"cf1", "cf2", "cf3", "cf4"}));
    QCOMPARE(m.drones[0].uri.toString(), QStringLiteral("radio://0/80/2M/E7E7E7E701"));
    QCOMPARE(m.drones[3].uri.toString(), QStringLiteral("radio://0/90/2M/E7E7E7E704"));
    for (int i = 0; i < 4; ++i)
        QCOMPARE(m.drones[static_cast<std::size_t>(i)].rigidBodyId, i + 1); // the number in the name
    QCOMPARE(m.drones[2].initialPosition, Eigen::Vector3d(0.25, 0.0, 0.0));
    QCOMPARE(r.droneTypes, strings({"cf21", "cf21", "cf21_mocap_deck", "cf21_mocap_deck"}));
    QCOMPARE(r.fileVersion, std::optional<int>(3));
    QCOMPARE(r.skipped.size(), std::size_t{1});
    QCOMPARE(r.skipped[0].name, QStringLiteral("cf7"));
    QCOMPARE(r.skipped[0].reason, QStringLiteral("enabled: false"));
    // The highest voltage_critical of the drones' types (3.7 and 3.75), less 0.3 V of sag under load.
    QCOMPARE(r.criticalVoltage, std::optional<double>(3.75));
    QCOMPARE(m.safety.lowBatteryVoltage, 3.45);
    QCOMPARE(r.lowBatterySource, QStringLiteral("robot_types.cf21_mocap_deck.battery.voltage_critical"));
    QVERIFY(!r.geofenceGrown);
    QCOMPARE(m.safety.geofence.min(), Mission::builtInDefault().safety.geofence.min());
    QCOMPARE(m.formation.shape.kind, swarm::formation::ShapeKind::Diamond);
    QCOMPARE(m.formation.shape.centre, Eigen::Vector2d(0.0, 0.0));
    QCOMPARE(sorted(r.unusedKeys), sorted(strings({
        "all.firmware_logging", "all.firmware_params", "all.reference_frame", "all.broadcasts",
        "robots.cf2.firmware_params", "robots.cf3.reference_frame",
        "robot_types.cf21.motion_capture", "robot_types.cf21.big_quad", "robot_types.cf21.battery.voltage_warning",
        "robot_types.cf21_mocap_deck.motion_capture", "robot_types.cf21_mocap_deck.big_quad",
        "robot_types.cf21_mocap_deck.battery.voltage_warning", "robot_types.cf21_brushless"})));
    QCOMPARE(r.unknownKeys, strings({"robots.cf4.led_colour"}));
    const auto valid = m.validate(kSource);
    QVERIFY2(valid.ok(), qPrintable(valid ? QString() : valid.error().toString()));
}

void TstCrazyswarmImport::roundTripsThroughMissionJson()
{
    auto imported = CrazyswarmImport::fromFile(fixturePath(), {});
    QVERIFY(imported.ok());
    const Mission &m = imported.value().mission;
    auto back = Mission::fromJson(m.toJson(), QStringLiteral("mission.json"));
    QVERIFY2(back.ok(), qPrintable(back ? QString() : back.error().toString()));
    QCOMPARE(back.value().drones.size(), m.drones.size());
    for (std::size_t i = 0; i < m.drones.size(); ++i) {
        QCOMPARE(back.value().drones[i].name, m.drones[i].name);
        QCOMPARE(back.value().drones[i].uri, m.drones[i].uri);
        QCOMPARE(back.value().drones[i].rigidBodyId, m.drones[i].rigidBodyId);
        QCOMPARE(back.value().drones[i].initialPosition, m.drones[i].initialPosition);
    }
    QVERIFY(back.value() == m); // and everything else, in canonical JSON
}

void TstCrazyswarmImport::rigidBodyRules_data()
{
    QTest::addColumn<RigidBodyRule>("rule");
    QTest::addColumn<std::vector<int>>("ids");
    // The example file's names: cf231 is address E7 (231), cf5 is 05.
    QTest::newRow("name") << RigidBodyRule::NameNumber << std::vector<int>{231, 5, 12};
    QTest::newRow("address") << RigidBodyRule::AddressByte << std::vector<int>{231, 5, 0x21};
    QTest::newRow("order") << RigidBodyRule::FileOrder << std::vector<int>{1, 2, 3};
}

void TstCrazyswarmImport::rigidBodyRules()
{
    QFETCH(RigidBodyRule, rule);
    QFETCH(std::vector<int>, ids);
    const QByteArray yaml = swarmFile(robot("cf231", "radio://0/80/2M/E7E7E7E7E7", "[0.0, 0.0, 0.0]")
        + robot("cf5", "radio://0/80/2M/E7E7E7E705", "[0.0, -0.5, 0.0]")
        + robot("drone12", "radio://0/80/2M/E7E7E7E721", "[0.5, 0.0, 0.0]"));
    auto imported = CrazyswarmImport::fromYaml(yaml, kSource, ::rule(rule));
    QVERIFY2(imported.ok(), qPrintable(imported ? QString() : imported.error().toString()));
    std::vector<int> got;
    for (const auto &d : imported.value().mission.drones)
        got.push_back(d.rigidBodyId);
    QCOMPARE(got, ids);
}

void TstCrazyswarmImport::growsTheGeofenceForFarStarts()
{
    const QByteArray yaml = swarmFile(robot("cf1", "radio://0/80/2M/E7E7E7E701", "[4.5, 0.0, 0.0]")
        + robot("cf2", "radio://0/80/2M/E7E7E7E702", "[5.0, -4.0, 0.0]"));
    auto imported = CrazyswarmImport::fromYaml(yaml, kSource, {});
    QVERIFY2(imported.ok(), qPrintable(imported ? QString() : imported.error().toString()));
    const Mission &m = imported.value().mission;
    QVERIFY(imported.value().geofenceGrown);
    for (const auto &d : m.drones)
        QVERIFY(m.safety.geofence.contains(d.initialPosition));
    // Grown only: the default box is still inside.
    QVERIFY(m.safety.geofence.contains(Mission::builtInDefault().safety.geofence));
    // The flight is centred on the starts, not the origin.
    QCOMPARE(m.formation.shape.centre, Eigen::Vector2d(4.75, -2.0));
    QVERIFY(Mission::fromJson(m.toJson(), QStringLiteral("mission.json")).ok());
}

void TstCrazyswarmImport::skipsTrackedObjects()
{
    // docs2/howto.rst: a "virtual" robot of a type with connection: none is tracked, not flown.
    const QByteArray yaml = "robots:\n" + robot("cf1", "radio://0/80/2M/E7E7E7E701")
        + "  obstacle:\n    enabled: true\n    initial_position: [0, -0.5, 0]\n    type: marker\n    id: 255\n"
        + kTypes + "  marker:\n    connection: none\n    motion_capture:\n      enabled: true\n";
    auto imported = CrazyswarmImport::fromYaml(yaml, kSource, {});
    QVERIFY2(imported.ok(), qPrintable(imported ? QString() : imported.error().toString()));
    QCOMPARE(imported.value().mission.droneNames(), names({"cf1"}));
    QCOMPARE(imported.value().skipped.size(), std::size_t{1});
    QCOMPARE(imported.value().skipped[0].name, QStringLiteral("obstacle"));
    QVERIFY(imported.value().skipped[0].reason.contains(QStringLiteral("connection: none")));
    QVERIFY(!imported.value().fileVersion);
}

void TstCrazyswarmImport::largeSwarmGetsAGrid()
{
    QByteArray robots;
    for (int i = 1; i <= 7; ++i) {
        const QByteArray name = "cf" + QByteArray::number(i);
        const QByteArray uri = "radio://0/80/2M/E7E7E7E70" + QByteArray::number(i);
        const QByteArray position = "[" + QByteArray::number(0.4 * i) + ", 1.0, 0.0]";
        robots += robot(name.constData(), uri.constData(), position.constData());
    }
    auto imported = CrazyswarmImport::fromYaml(swarmFile(robots), kSource, {});
    QVERIFY2(imported.ok(), qPrintable(imported ? QString() : imported.error().toString()));
    QCOMPARE(imported.value().mission.formation.shape.kind, swarm::formation::ShapeKind::Grid);
    QCOMPARE(imported.value().mission.drones.size(), std::size_t{7});
}

void TstCrazyswarmImport::rejectsBadInput_data()
{
    QTest::addColumn<QByteArray>("yaml");
    QTest::addColumn<RigidBodyRule>("rule");
    QTest::addColumn<QString>("where");
    QTest::addColumn<QString>("what"); // a part of the reason

    const QByteArray cf1 = robot("cf1", "radio://0/80/2M/E7E7E7E701");
    const RigidBodyRule name = RigidBodyRule::NameNumber;
    QTest::newRow("not YAML") << QByteArray("robots: [cf1, cf2\n") << name
                              << "crazyflies.yaml:2:1" << "not YAML";
    QTest::newRow("not a map: list") << QByteArray("- cf1\n- cf2\n") << name << "crazyflies.yaml" << "got a list";
    QTest::newRow("not a map: text") << QByteArray("just some text\n") << name << "crazyflies.yaml" << "got 'just some text'";
    QTest::newRow("empty file") << QByteArray() << name << "crazyflies.yaml" << "got nothing";
    QTest::newRow("missing robots") << kTypes << name << "crazyflies.yaml: robots" << "missing";
    QTest::newRow("robots not a map") << QByteArray("robots: [cf1]\n") + kTypes << name << "crazyflies.yaml: robots" << "got a list";
    QTest::newRow("robot not a map") << swarmFile("  cf1: radio://0/80/2M/E7E7E7E701\n") << name << "crazyflies.yaml: robots.cf1" << "expected a map";
    QTest::newRow("no enabled robot") << swarmFile("  cf1:\n    enabled: false\n") << name
                                      << "crazyflies.yaml: robots" << "no enabled Crazyflie";
    QTest::newRow("enabled missing") << swarmFile("  cf1:\n    uri: radio://0/80/2M/E7E7E7E701\n    initial_position: [0, 0, 0]\n    type: cf21\n")
                                     << name << "crazyflies.yaml: robots.cf1.enabled" << "missing; expected true or false";
    QTest::newRow("enabled not a bool") << swarmFile("  cf1:\n    enabled: maybe\n") << name
                                        << "crazyflies.yaml: robots.cf1.enabled" << "got 'maybe'";
    QTest::newRow("robot without uri") << swarmFile("  cf1:\n    enabled: true\n    initial_position: [0, 0, 0]\n    type: cf21\n")
                                       << name << "crazyflies.yaml: robots.cf1.uri" << "missing";
    QTest::newRow("malformed uri: rate") << swarmFile(robot("cf1", "radio://0/80/3M/E7E7E7E701")) << name
                                         << "crazyflies.yaml: robots.cf1.uri" << "data rate '3M'";
    QTest::newRow("malformed uri: scheme") << swarmFile(robot("cf1", "usb://0")) << name
                                           << "crazyflies.yaml: robots.cf1.uri" << "scheme 'usb'";
    QTest::newRow("malformed uri: address") << swarmFile(robot("cf1", "radio://0/80/2M/E7E7E7E7XY")) << name
                                            << "crazyflies.yaml: robots.cf1.uri" << "address 'E7E7E7E7XY'";
    QTest::newRow("duplicate uri") << swarmFile(cf1 + robot("cf2", "radio://0/80/2M/e7e7e7e701", "[1, 0, 0]")) << name
                                   << "crazyflies.yaml: robots.cf2.uri" << "also robots.cf1's URI";
    QTest::newRow("duplicate address byte") << swarmFile(cf1 + robot("cf2", "radio://0/80/2M/E7E7E7E801", "[1, 0, 0]")) << name
                                            << "crazyflies.yaml: robots.cf2.uri" << "address byte 01";
    QTest::newRow("duplicate rigid body: name") << swarmFile(cf1 + robot("cf01", "radio://0/80/2M/E7E7E7E702", "[1, 0, 0]")) << name
                                                << "crazyflies.yaml: robots.cf01" << "rigid body 1 (the number ending the name) is also robots.cf1's";
    QTest::newRow("duplicate rigid body: address")
        << swarmFile(cf1 + robot("cf2", "radio://0/90/2M/E7E7E7E701", "[1, 0, 0]")) << RigidBodyRule::AddressByte
        << "crazyflies.yaml: robots.cf2.uri" << "rigid body 1 (the last URI address byte) is also robots.cf1's";
    QTest::newRow("no number in the name") << swarmFile(robot("leader", "radio://0/80/2M/E7E7E7E701")) << name
                                           << "crazyflies.yaml: robots.leader" << "no rigid-body id in the name 'leader'";
    QTest::newRow("address byte 00") << swarmFile(robot("cf1", "radio://0/80/2M/E7E7E7E700")) << RigidBodyRule::AddressByte
                                     << "crazyflies.yaml: robots.cf1.uri" << "address byte 00";
    QTest::newRow("name SwarmStation refuses") << swarmFile(robot("\"cf 1\"", "radio://0/80/2M/E7E7E7E701")) << name
                                               << "crazyflies.yaml: robots.cf 1" << "no SwarmStation drone name";
    QTest::newRow("undefined type") << swarmFile(robot("cf1", "radio://0/80/2M/E7E7E7E701", "[0, 0, 0]", "cf22")) << name
                                    << "crazyflies.yaml: robots.cf1.type" << "type 'cf22' is not in robot_types; expected one of: cf21";
    QTest::newRow("no robot_types") << swarmFile(cf1, QByteArray()) << name
                                    << "crazyflies.yaml: robots.cf1.type" << "the file has no robot_types";
    QTest::newRow("type missing") << swarmFile("  cf1:\n    enabled: true\n    uri: radio://0/80/2M/E7E7E7E701\n    initial_position: [0, 0, 0]\n")
                                  << name << "crazyflies.yaml: robots.cf1.type" << "missing";
    QTest::newRow("initial_position two numbers") << swarmFile(robot("cf1", "radio://0/80/2M/E7E7E7E701", "[0.0, 1.0]")) << name
                                                  << "crazyflies.yaml: robots.cf1.initial_position" << "got a list of 2";
    QTest::newRow("initial_position not a list") << swarmFile(robot("cf1", "radio://0/80/2M/E7E7E7E701", "0.5")) << name
                                                 << "crazyflies.yaml: robots.cf1.initial_position" << "three numbers";
    QTest::newRow("initial_position text") << swarmFile(robot("cf1", "radio://0/80/2M/E7E7E7E701", "[0.0, 1.0, high]")) << name
                                           << "crazyflies.yaml: robots.cf1.initial_position[2]" << "got 'high'";
    QTest::newRow("initial_position missing") << swarmFile("  cf1:\n    enabled: true\n    uri: radio://0/80/2M/E7E7E7E701\n    type: cf21\n")
                                              << name << "crazyflies.yaml: robots.cf1.initial_position" << "missing";
    QTest::newRow("start too high (validator)") << swarmFile(robot("cf1", "radio://0/80/2M/E7E7E7E701", "[0, 0, 7.5]")) << name
                                                << "crazyflies.yaml: robots.cf1.initial_position[2]" << "got 7.5";
    QTest::newRow("starts too close (validator)") << swarmFile(cf1 + robot("cf2", "radio://0/80/2M/E7E7E7E702", "[0.05, 0, 0]")) << name
                                                  << "crazyflies.yaml: robots.cf2.initial_position" << "expected at least 0.1 m";
    QTest::newRow("battery out of range")
        << swarmFile(cf1, "robot_types:\n  cf21:\n    battery:\n      voltage_critical: 37\n") << name
        << "crazyflies.yaml: robot_types.cf21.battery.voltage_critical" << "expected a voltage in [2.8, 4.2] V, got 37";
    QTest::newRow("unknown connection") << swarmFile(cf1, "robot_types:\n  cf21:\n    connection: wifi\n") << name
                                        << "crazyflies.yaml: robot_types.cf21.connection" << "unknown connection 'wifi'";
    QTest::newRow("robot defined twice") << swarmFile(cf1 + robot("cf1", "radio://0/80/2M/E7E7E7E702", "[1, 0, 0]")) << name
                                         << "crazyflies.yaml: robots.cf1" << "defined twice";
    QTest::newRow("fileversion not an integer") << QByteArray("fileversion: three\n") + swarmFile(cf1) << name
                                                << "crazyflies.yaml: fileversion" << "got 'three'";
}

void TstCrazyswarmImport::rejectsBadInput()
{
    QFETCH(QByteArray, yaml);
    QFETCH(RigidBodyRule, rule);
    QFETCH(QString, where);
    QFETCH(QString, what);
    auto imported = CrazyswarmImport::fromYaml(yaml, kSource, ::rule(rule));
    QVERIFY2(!imported.ok(), "imported a bad file");
    if (imported.error().where != where)
        qWarning("%s", qPrintable(imported.error().toString()));
    QCOMPARE(imported.error().where, where);
    QVERIFY2(imported.error().what.contains(what), qPrintable(imported.error().toString()));
}

QTEST_GUILESS_MAIN(TstCrazyswarmImport)
#include "tst_missionimport.moc"

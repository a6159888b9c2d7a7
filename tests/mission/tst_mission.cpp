// Mission files (core/mission, docs/missions.md): every kind of mistake gets one error naming the
// file and the JSON path of the field; the examples load; the canonical JSON round-trips; the
// built-in default equals resources/missions/default.json.
#include "mission/Mission.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <utility>

using swarm::mission::Mission;
using swarm::mission::Phase;

namespace {

QString resourceDir()
{
    const QByteArray dir = qgetenv("SWARM_RESOURCE_DIR");
    return dir.isEmpty() ? QStringLiteral(SWARM_TEST_RESOURCE_DIR) : QString::fromLocal8Bit(dir);
}

QString defaultPath()
{
    return QDir(resourceDir()).filePath(QStringLiteral("missions/default.json"));
}

QByteArray defaultJson()
{
    QFile file(defaultPath());
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot open %s", qPrintable(defaultPath()));
    return file.readAll();
}

/// default.json with one textual edit; `from` must occur in it, so a row cannot test nothing.
QByteArray edited(const char *from, const char *to)
{
    QByteArray json = defaultJson();
    if (!json.contains(from))
        qFatal("test fixture: '%s' not in default.json", from);
    json.replace(json.indexOf(from), qstrlen(from), to);
    return json;
}

/// default.json with several textual edits, each as edited() does it.
QByteArray editedAll(std::initializer_list<std::pair<const char *, const char *>> edits)
{
    QByteArray json = defaultJson();
    for (const auto &[from, to] : edits) {
        if (!json.contains(from))
            qFatal("test fixture: '%s' not in default.json", from);
        json.replace(json.indexOf(from), qstrlen(from), to);
    }
    return json;
}

// The controller and the formations it must fly (docs/missions.md, "Controller").
constexpr const char *kKind = "\"kind\": \"centralized_mpc\" }";
constexpr const char *kTaxonomy = "\"taxonomy\": \"virtual-structure\"";
constexpr const char *kHold = "{ \"kind\": \"hold\", \"duration\": 10.0 }";
constexpr const char *kConsensus = "\"kind\": \"consensus\" }";
constexpr const char *kLedBy1 = R"("taxonomy": "leader-referenced", "leader": "cf1")";
constexpr const char *kNeighbourChain = R"("taxonomy": "neighbour-referenced", "anchors": ["cf1"],
    "graph": {"edges": [{"from": "cf2", "to": "cf1"}, {"from": "cf3", "to": "cf2"}, {"from": "cf4", "to": "cf3"}]})";
constexpr const char *kChangeToLedLine = R"({ "kind": "change_formation", "duration": 10.0,
    "formation": { "shape": "line", "spacing": 0.5, "altitude": 1.0, "taxonomy": "leader-referenced", "leader": "cf2" } })";
constexpr const char *kChangeToWideLine = R"({ "kind": "change_formation", "duration": 10.0,
    "formation": { "shape": "line", "spacing": 0.8, "altitude": 1.0 } })";

} // namespace

class TstMission : public QObject
{
    Q_OBJECT

private slots:
    void rejectsMistakes_data();
    void rejectsMistakes();
    void rejectsNonFiniteValuesBuiltInCode_data();
    void rejectsNonFiniteValuesBuiltInCode();
    void acceptsStartsTheFenceAllows_data();
    void acceptsStartsTheFenceAllows();
    void examplesLoad_data();
    void examplesLoad();
    void roundTrips_data();
    void roundTrips();
    void decentralizedSettingsRoundTrip();
    void refusesAControllerTheFormationsDoNotFit_data();
    void refusesAControllerTheFormationsDoNotFit();
    void acceptsAControllerTheFormationsFit_data();
    void acceptsAControllerTheFormationsFit();
    void classicalControllerSettingsRoundTrip();
    void builtInDefaultEqualsDefaultFile();
    void builtInDefaultIsValid();
    void droneEntriesCarryTheSwarm();
    void missingFileNamesTheFile();
    void readsAndWritesSlotAssignment();
};

void TstMission::rejectsMistakes_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("where");

    QTest::newRow("malformed JSON: byte offset") << edited("\"swarm\": {", "\"swarm\" {") << QStringLiteral("default.json at byte");
    QTest::newRow("NaN literal is malformed JSON") << edited("\"spacing\": 0.5", "\"spacing\": NaN") << QStringLiteral("default.json at byte");
    QTest::newRow("top level not an object") << QByteArray("[1, 2]") << QStringLiteral("default.json");
    QTest::newRow("wrong type") << edited("\"rigidBodyId\": 3", "\"rigidBodyId\": \"3\"") << QStringLiteral("swarm.drones[2].rigidBodyId");
    QTest::newRow("wrong type: object expected") << edited("\"controller\": { \"kind\": \"centralized_mpc\" }", "\"controller\": 5") << QStringLiteral("default.json: controller");
    QTest::newRow("missing required field") << edited("\"uri\": \"radio://0/80/2M/E7E7E7E703\", ", "") << QStringLiteral("swarm.drones[2].uri");
    QTest::newRow("missing take_off height") << edited("\"height\": 1.0, ", "") << QStringLiteral("phases[0].height");
    QTest::newRow("unknown field (typo)") << edited("\"spacing\": 0.5", "\"spacng\": 0.5") << QStringLiteral("formation.spacng");
    QTest::newRow("unknown field in a phase") << edited("\"height\": 1.0", "\"hieght\": 1.0") << QStringLiteral("phases[0].hieght");
    QTest::newRow("unknown top-level field") << edited("\"phases\": [", "\"phase\": [], \"phases\": [") << QStringLiteral("default.json: phase");
    QTest::newRow("field of another taxonomy") << edited("\"taxonomy\": \"virtual-structure\"", "\"taxonomy\": \"virtual-structure\", \"leader\": \"cf1\"") << QStringLiteral("formation.leader");
    QTest::newRow("integer expected") << edited("\"rigidBodyId\": 3", "\"rigidBodyId\": 3.5") << QStringLiteral("swarm.drones[2].rigidBodyId");
    QTest::newRow("out of range: take-off height") << edited("\"height\": 1.0", "\"height\": 50.0") << QStringLiteral("phases[0].height");
    QTest::newRow("out of range: negative duration") << edited("\"duration\": 30.0", "\"duration\": -1") << QStringLiteral("phases[2].duration");
    QTest::newRow("number overflow is malformed JSON") << edited("\"spacing\": 0.5", "\"spacing\": 1e999") << QStringLiteral("default.json at byte");
    QTest::newRow("out of range: probability") << edited("\"phases\": [", "\"simulation\": {\"mocap\": {\"dropoutProbability\": 1.5}}, \"phases\": [") << QStringLiteral("simulation.mocap.dropoutProbability");
    QTest::newRow("out of range: radio retransmissions") << edited("\"phases\": [", "\"simulation\": {\"radio\": {\"retransmissions\": 16}}, \"phases\": [") << QStringLiteral("simulation.radio.retransmissions");
    QTest::newRow("out of range: initial z") << edited("[0.25, 0.0, 0.0]", "[0.25, 0.0, -1.0]") << QStringLiteral("swarm.drones[2].initialPosition[2]");
    QTest::newRow("controller setting rejected by CgmresSettings") << edited("{ \"kind\": \"centralized_mpc\" }", "{ \"kind\": \"centralized_mpc\", \"cgmres\": { \"zeta\": 300 } }") << QStringLiteral("controller.cgmres.zeta");
    QTest::newRow("controller setting rejected by FormationProblemSettings") << edited("{ \"kind\": \"centralized_mpc\" }", "{ \"kind\": \"centralized_mpc\", \"problem\": { \"maxTilt\": 2.0 } }") << QStringLiteral("controller.problem.maxTilt");
    QTest::newRow("decentralized: sensing radius")
        << edited("{ \"kind\": \"centralized_mpc\" }",
                  "{ \"kind\": \"decentralized_mpc\", \"decentralized\": { \"sensingRadius\": -1 } }")
        << QStringLiteral("controller.decentralized.sensingRadius");
    QTest::newRow("decentralized: share delay")
        << edited("{ \"kind\": \"centralized_mpc\" }",
                  "{ \"kind\": \"decentralized_mpc\", \"decentralized\": { \"shareDelay\": 500 } }")
        << QStringLiteral("controller.decentralized.shareDelay");
    QTest::newRow("decentralized: share loss")
        << edited("{ \"kind\": \"centralized_mpc\" }",
                  "{ \"kind\": \"decentralized_mpc\", \"decentralized\": { \"shareLoss\": 1.5 } }")
        << QStringLiteral("controller.decentralized.shareLoss");
    QTest::newRow("decentralized: seed") << edited(
        "{ \"kind\": \"centralized_mpc\" }",
        "{ \"kind\": \"decentralized_mpc\", \"decentralized\": { \"shareLossSeed\": -3 } }")
                                         << QStringLiteral("controller.decentralized.shareLossSeed");
    QTest::newRow("decentralized: workers")
        << edited("{ \"kind\": \"centralized_mpc\" }",
                  "{ \"kind\": \"decentralized_mpc\", \"decentralized\": { \"workers\": 1.5 } }")
        << QStringLiteral("controller.decentralized.workers");
    QTest::newRow("decentralized: unknown field")
        << edited("{ \"kind\": \"centralized_mpc\" }",
                  "{ \"kind\": \"decentralized_mpc\", \"decentralized\": { \"sensingRadus\": 2 } }")
        << QStringLiteral("controller.decentralized.sensingRadus");
    QTest::newRow("unknown controller") << edited("\"centralized_mpc\"", "\"decentralized\"") << QStringLiteral("controller.kind");
    QTest::newRow("potential field setting rejected by its validate()")
        << edited("{ \"kind\": \"centralized_mpc\" }",
                  "{ \"kind\": \"potential_field\", \"potentialField\": { \"linearZone\": 0.005 } }")
        << QStringLiteral("controller.potentialField.linearZone");
    QTest::newRow("unknown potential field key")
        << edited("{ \"kind\": \"centralized_mpc\" }",
                  "{ \"kind\": \"potential_field\", \"potentialField\": { \"deadzone\": 0.02 } }")
        << QStringLiteral("controller.potentialField.deadzone");
    QTest::newRow("consensus setting rejected by its validate()")
        << edited("{ \"kind\": \"centralized_mpc\" }",
                  "{ \"kind\": \"consensus\", \"consensus\": { \"discreteRate\": 0 } }")
        << QStringLiteral("controller.consensus.discreteRate");
    QTest::newRow("unknown consensus form") << edited(
        "{ \"kind\": \"centralized_mpc\" }", "{ \"kind\": \"consensus\", \"consensus\": { \"form\": \"stochastic\" } }")
                                            << QStringLiteral("controller.consensus.form");
    QTest::newRow("safety filter: unknown field") << edited(
        "{ \"kind\": \"centralized_mpc\" }", "{ \"kind\": \"centralized_mpc\", \"safetyFilter\": { \"rate\": 4 } }")
                                                  << QStringLiteral("controller.safetyFilter.rate");
    QTest::newRow("safety filter: barrier rate out of range")
        << edited("{ \"kind\": \"centralized_mpc\" }",
                  "{ \"kind\": \"centralized_mpc\", \"safetyFilter\": { \"barrierRate\": 0 } }")
        << QStringLiteral("controller.safetyFilter.barrierRate: expected a rate in (0, 50] 1/s");
    QTest::newRow("safety filter: enabled not a boolean") << edited(
        "{ \"kind\": \"centralized_mpc\" }", "{ \"kind\": \"centralized_mpc\", \"safetyFilter\": { \"enabled\": 1 } }")
                                                          << QStringLiteral("controller.safetyFilter.enabled");
    QTest::newRow("safety filter: cull inside the barrier")
        << edited("{ \"kind\": \"centralized_mpc\" }",
                  "{ \"kind\": \"centralized_mpc\", \"safetyFilter\": { \"cullDistance\": 0.2 } }")
        << QStringLiteral("controller.safetyFilter.cullDistance: 0.2 m; expected more than the barrier distance");
    QTest::newRow("unknown warm start") << edited("{ \"kind\": \"centralized_mpc\" }", "{ \"kind\": \"centralized_mpc\", \"cgmres\": { \"warmStart\": \"hot\" } }") << QStringLiteral("controller.cgmres.warmStart");
    QTest::newRow("bad URI: data rate") << edited("radio://0/80/2M/E7E7E7E703", "radio://0/80/3M/E7E7E7E703") << QStringLiteral("swarm.drones[2].uri");
    QTest::newRow("bad URI: scheme") << edited("radio://0/80/2M/E7E7E7E703", "usb://0") << QStringLiteral("swarm.drones[2].uri");
    QTest::newRow("bad firmware version") << edited("\"rigidBodyId\": 1,", "\"rigidBodyId\": 1, \"firmware\": \"1999\",") << QStringLiteral("swarm.drones[0].firmware");
    QTest::newRow("unknown vehicle preset") << edited("\"rigidBodyId\": 1,", "\"rigidBodyId\": 1, \"vehicle\": \"no-such-vehicle\",") << QStringLiteral("swarm.drones[0].vehicle");
    QTest::newRow("duplicate name") << edited("\"name\": \"cf3\"", "\"name\": \"cf1\"") << QStringLiteral("swarm.drones[2].name");
    QTest::newRow("bad name") << edited("\"name\": \"cf3\"", "\"name\": \"cf 3\"") << QStringLiteral("swarm.drones[2].name");
    QTest::newRow("duplicate address byte") << edited("E7E7E7E703", "E7E7E7AA01") << QStringLiteral("swarm.drones[2].uri");
    QTest::newRow("duplicate rigid body") << edited("\"rigidBodyId\": 3", "\"rigidBodyId\": 1") << QStringLiteral("swarm.drones[2].rigidBodyId");
    QTest::newRow("drones start on top of each other") << edited("[0.25, 0.0, 0.0]", "[-0.25, 0.0, 0.0]") << QStringLiteral("swarm.drones[2].initialPosition");
    QTest::newRow("no drones") << QByteArray(R"({"name": "x", "swarm": {"drones": []}, "phases": []})") << QStringLiteral("swarm.drones");
    QTest::newRow("unknown shape") << edited("\"shape\": \"diamond\"", "\"shape\": \"hexagon\"") << QStringLiteral("formation.shape");
    QTest::newRow("shape does not admit the count")
        << edited(",\n      { \"name\": \"cf4\", \"uri\": \"radio://0/80/2M/E7E7E7E704\", \"rigidBodyId\": 4, \"initialPosition\": [0.75, 0.0, 0.0] }", "")
        << QStringLiteral("default.json: formation");
    QTest::newRow("custom slots do not match the count") << edited("\"shape\": \"diamond\",\n    \"spacing\": 0.5,", "\"shape\": \"custom\", \"slots\": [[0, 0, 0], [1, 0, 0]],") << QStringLiteral("formation.slots");
    QTest::newRow("slots too close") << edited("\"spacing\": 0.5", "\"spacing\": 0.1") << QStringLiteral("default.json: formation.slots");
    // One collision radius per mission, the controller's R_r: the 0.5 m diamond is too close for
    // R_r = 0.6 m, and a formation may not bring a radius of its own.
    QTest::newRow("slots closer than the controller's R_r")
        << edited("\"kind\": \"centralized_mpc\" }", "\"kind\": \"centralized_mpc\", \"problem\": { \"collisionRadius\": 0.6 } }")
        << QStringLiteral("default.json: formation.slots[1]: slot 1 is 0.500 m from slot 0, closer than the collision radius 0.600 m");
    QTest::newRow("a formation's radius of its own")
        << edited("\"spacing\": 0.5", "\"spacing\": 0.5, \"collisionRadius\": 0.25")
        << QStringLiteral("formation.collisionRadius: a mission has one collision radius, controller.problem.collisionRadius");
    QTest::newRow("unknown slot assignment")
        << edited("\"taxonomy\": \"virtual-structure\"",
                  "\"taxonomy\": \"virtual-structure\", \"slotAssignment\": \"nearest\"")
        << QStringLiteral("formation.slotAssignment: unknown slot assignment 'nearest'");
    QTest::newRow("slot assignment not a string")
        << edited("\"taxonomy\": \"virtual-structure\"", "\"taxonomy\": \"virtual-structure\", \"slotAssignment\": 1")
        << QStringLiteral("formation.slotAssignment");
    QTest::newRow("unknown taxonomy") << edited("\"virtual-structure\"", "\"swarm-intelligence\"") << QStringLiteral("formation.taxonomy");
    QTest::newRow("unknown leader") << edited("\"taxonomy\": \"virtual-structure\"", "\"taxonomy\": \"leader-referenced\", \"leader\": \"cf9\"") << QStringLiteral("formation.leader");
    QTest::newRow("missing leader") << edited("\"taxonomy\": \"virtual-structure\"", "\"taxonomy\": \"leader-referenced\"") << QStringLiteral("formation.leader");
    QTest::newRow("disconnected neighbour graph")
        << edited("\"taxonomy\": \"virtual-structure\"", R"("taxonomy": "neighbour-referenced", "anchors": ["cf1"], "graph": {"directed": true, "edges": [{"from": "cf2", "to": "cf1"}, {"from": "cf4", "to": "cf3"}, {"from": "cf3", "to": "cf4"}]})")
        << QStringLiteral("formation.graph");
    QTest::newRow("graph edge names an unknown drone")
        << edited("\"taxonomy\": \"virtual-structure\"", R"("taxonomy": "neighbour-referenced", "anchors": ["cf1"], "graph": {"edges": [{"from": "cf2", "to": "cf7"}]})")
        << QStringLiteral("formation.graph.edges[0].to");
    QTest::newRow("graph self-loop")
        << edited("\"taxonomy\": \"virtual-structure\"", R"("taxonomy": "neighbour-referenced", "anchors": ["cf1"], "graph": {"edges": [{"from": "cf2", "to": "cf2"}]})")
        << QStringLiteral("formation.graph.edges[0]");
    QTest::newRow("unknown anchor")
        << edited("\"taxonomy\": \"virtual-structure\"", R"("taxonomy": "neighbour-referenced", "anchors": ["cf0"], "graph": {"edges": [{"from": "cf2", "to": "cf1"}]})")
        << QStringLiteral("formation.anchors[0]");
    QTest::newRow("bad phase order: no take_off first") << edited("\"kind\": \"take_off\", \"height\": 1.0, ", "\"kind\": \"hold\", ") << QStringLiteral("phases[0].kind");
    QTest::newRow("bad phase order: land not last") << edited("{ \"kind\": \"land\", \"duration\": 5.0 }", "{ \"kind\": \"land\", \"duration\": 5.0 }, { \"kind\": \"hold\", \"duration\": 1.0 }") << QStringLiteral("phases[4].kind");
    QTest::newRow("bad phase order: trajectory before formation") << edited("{ \"kind\": \"go_to_formation\", \"duration\": 8.0 }", "{ \"kind\": \"hold\", \"duration\": 8.0 }") << QStringLiteral("phases[2].kind");
    QTest::newRow("unknown phase kind") << edited("\"go_to_formation\"", "\"goto\"") << QStringLiteral("phases[1].kind");
    QTest::newRow("unknown trajectory kind") << edited("\"figure_eight\"", "\"spiral\"") << QStringLiteral("phases[2].trajectory.kind");
    QTest::newRow("field of another trajectory kind") << edited("\"loops\": 1.0", "\"loops\": 1.0, \"radius\": 2.0") << QStringLiteral("phases[2].trajectory.radius");
    QTest::newRow("change_formation with a bad formation")
        << edited("{ \"kind\": \"land\"", "{ \"kind\": \"change_formation\", \"formation\": { \"shape\": \"wedge\", \"spacing\": -1 } }, { \"kind\": \"land\"")
        << QStringLiteral("phases[4].formation.spacing");
    QTest::newRow("unknown safety rule") << edited("\"phases\": [", R"("safety": {"rules": {"collisions": false}}, "phases": [)") << QStringLiteral("safety.rules.collisions");
    QTest::newRow("safety rule not a boolean") << edited("\"phases\": [", R"("safety": {"rules": {"geofence": "off"}}, "phases": [)") << QStringLiteral("safety.rules.geofence");
    QTest::newRow("unknown safety response") << edited("\"phases\": [", R"("safety": {"minDistanceResponse": "panic"}, "phases": [)") << QStringLiteral("safety.minDistanceResponse");
    QTest::newRow("geofence min above max") << edited("\"phases\": [", R"("safety": {"geofence": {"min": [0, 0, 0], "max": [1, -1, 2]}}, "phases": [)") << QStringLiteral("safety.geofence");
    QTest::newRow("out of range: low battery voltage") << edited("\"phases\": [", R"("safety": {"lowBatteryVoltage": 12}, "phases": [)") << QStringLiteral("safety.lowBatteryVoltage");
    QTest::newRow("out of range: zero mocap timeout") << edited("\"phases\": [", R"("safety": {"mocapTimeout": 0}, "phases": [)") << QStringLiteral("safety.mocapTimeout");
    QTest::newRow("start outside the default geofence: names drone and fence")
        << edited("[0.75, 0.0, 0.0]", "[3.5, 0.0, 0.0]")
        << QStringLiteral("swarm.drones[3].initialPosition: drone 'cf4' starts at [3.5, 0, 0] m, outside safety.geofence (min [-3, -3, -0.1], max [3, 3, 2.5] m)");
    QTest::newRow("start outside the mission's geofence")
        << edited("\"phases\": [", R"("safety": {"geofence": {"min": [-0.5, -1, -0.1], "max": [1, 1, 2]}}, "phases": [)")
        << QStringLiteral("swarm.drones[0].initialPosition: drone 'cf1' starts at [-0.75, 0, 0] m, outside safety.geofence (min [-0.5, -1, -0.1], max [1, 1, 2] m)");
    QTest::newRow("start below the geofence floor")
        << edited("\"phases\": [", R"("safety": {"geofence": {"min": [-3, -3, 0.05], "max": [3, 3, 2]}}, "phases": [)")
        << QStringLiteral("swarm.drones[0].initialPosition: drone 'cf1'");
    QTest::newRow("bad fault target: unknown drone") << edited("\"phases\": [", R"("faults": [{"kind": "mocap_loss", "drone": "cf9", "start": 1, "end": 2}], "phases": [)") << QStringLiteral("faults[0].drone");
    QTest::newRow("bad fault target: unused dongle") << edited("\"phases\": [", R"("faults": [{"kind": "radio_blackout", "dongle": 3, "start": 1, "end": 2}], "phases": [)") << QStringLiteral("faults[0].dongle");
    QTest::newRow("bad fault motor") << edited("\"phases\": [", R"("faults": [{"kind": "motor_failure", "drone": "cf1", "motor": 5, "start": 1, "value": 0.5}], "phases": [)") << QStringLiteral("faults[0].motor");
    QTest::newRow("fault ends before it starts") << edited("\"phases\": [", R"("faults": [{"kind": "mocap_loss", "drone": "cf1", "start": 3, "end": 2}], "phases": [)") << QStringLiteral("faults[0].end");
    QTest::newRow("field of another fault kind") << edited("\"phases\": [", R"("faults": [{"kind": "battery_drop", "drone": "cf1", "start": 3, "end": 4, "value": 0.1}], "phases": [)") << QStringLiteral("faults[0].end");
    // The study block (docs/missions.md, "Study"): a start layout any count can be made from.
    QTest::newRow("study without start") << edited("\"phases\": [", R"("study": {}, "phases": [)")
                                         << QStringLiteral("study.start");
    QTest::newRow("study start custom") << edited("\"phases\": [",
                                                  R"("study": {"start": {"shape": "custom"}}, "phases": [)")
                                        << QStringLiteral("study.start.shape");
    QTest::newRow("study start spacing too small")
        << edited("\"phases\": [", R"("study": {"start": {"shape": "line", "spacing": 0.05}}, "phases": [)")
        << QStringLiteral("study.start.spacing");
    QTest::newRow("study start unknown field")
        << edited("\"phases\": [", R"("study": {"start": {"shape": "line", "altitude": 1}}, "phases": [)")
        << QStringLiteral("study.start.altitude");
    QTest::newRow("study with a custom formation")
        << edited("\"shape\": \"diamond\",\n    \"spacing\": 0.5,",
                  R"("shape": "custom", "slots": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]],)")
               .replace("\"phases\": [", R"("study": {"start": {"shape": "line"}}, "phases": [)")
        << QStringLiteral("formation.shape");
}

void TstMission::rejectsMistakes()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, where);
    const auto mission = Mission::fromJson(json, QStringLiteral("default.json"));
    QVERIFY2(!mission.ok(), "the mistake was accepted");
    const QString message = mission.error().toString();
    if (qEnvironmentVariableIsSet("SWARM_PRINT_ERRORS")) // to review the wording
        qInfo().noquote() << message;
    QVERIFY2(message.startsWith(QStringLiteral("default.json")), qPrintable(message));
    QVERIFY2(message.contains(where), qPrintable(message));
    QVERIFY2(!mission.error().what.isEmpty(), qPrintable(message));
}

void TstMission::rejectsNonFiniteValuesBuiltInCode_data()
{
    QTest::addColumn<int>("field");
    QTest::addColumn<QString>("where");
    QTest::newRow("take-off height") << 0 << QStringLiteral("phases[0].height");
    QTest::newRow("initial position") << 1 << QStringLiteral("swarm.drones[1].initialPosition");
    QTest::newRow("formation altitude") << 2 << QStringLiteral("formation.altitude");
    QTest::newRow("mocap latency") << 3 << QStringLiteral("simulation.mocap.latency");
    QTest::newRow("controller problem mass") << 4 << QStringLiteral("controller.problem.mass");
    QTest::newRow("trajectory width") << 5 << QStringLiteral("phases[2].trajectory.width");
    QTest::newRow("fault target out of range") << 6 << QStringLiteral("faults[0].drone");
}

void TstMission::rejectsNonFiniteValuesBuiltInCode()
{
    QFETCH(int, field);
    QFETCH(QString, where);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Mission m = Mission::builtInDefault();
    switch (field) {
    case 0: m.phases[0].height = nan; break;
    case 1: m.drones[1].initialPosition.x() = std::numeric_limits<double>::infinity(); break;
    case 2: m.formation.shape.altitude = nan; break;
    case 3: m.simulation.mocap.latency = nan; break;
    case 4: m.controller.problem.mass = nan; break;
    case 5: m.phases[2].trajectory.width = nan; break;
    case 6: {
        swarm::mission::FaultEntry fault;
        fault.kind = swarm::mission::FaultEntry::Kind::BatteryDrop;
        fault.target = 4;
        fault.value = 0.5;
        m.faults.push_back(fault);
        break;
    }
    default: QFAIL("unknown row");
    }
    const swarm::Status status = m.validate(QStringLiteral("edited"));
    QVERIFY2(!status.ok(), "accepted");
    QVERIFY2(status.error().toString().startsWith(QStringLiteral("edited: ") + where), qPrintable(status.error().toString()));
}

void TstMission::acceptsStartsTheFenceAllows_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::newRow("start on the fence's face (the box is closed)")
        << edited("[0.75, 0.0, 0.0]", "[3.0, 0.0, 0.0]");
    QTest::newRow("start outside, geofence rule off")
        << edited("\"phases\": [", R"("safety": {"rules": {"geofence": false}, "geofence": {"min": [-0.5, -1, -0.1], "max": [1, 1, 2]}}, "phases": [)");
}

void TstMission::acceptsStartsTheFenceAllows()
{
    QFETCH(QByteArray, json);
    const auto mission = Mission::fromJson(json, QStringLiteral("default.json"));
    QVERIFY2(mission.ok(), mission.ok() ? "" : qPrintable(mission.error().toString()));
}

void TstMission::examplesLoad_data()
{
    QTest::addColumn<QString>("path");
    const QDir dir(QDir(resourceDir()).filePath(QStringLiteral("missions")));
    const QStringList files = dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    QVERIFY(files.size() >= 3);
    for (const QString &file : files)
        QTest::newRow(qPrintable(file)) << dir.filePath(file);
}

void TstMission::examplesLoad()
{
    QFETCH(QString, path);
    const auto mission = Mission::fromJsonFile(path);
    QVERIFY2(mission.ok(), mission.ok() ? "" : qPrintable(mission.error().toString()));
    QVERIFY(!mission->drones.empty());
    QCOMPARE(mission->phases.front().kind, Phase::Kind::TakeOff);
    QCOMPARE(mission->phases.back().kind, Phase::Kind::Land);
}

void TstMission::roundTrips_data()
{
    examplesLoad_data();
}

void TstMission::roundTrips()
{
    QFETCH(QString, path);
    const auto original = Mission::fromJsonFile(path);
    QVERIFY2(original.ok(), original.ok() ? "" : qPrintable(original.error().toString()));
    const QByteArray written = original->toJson();
    // Same source, so relative vehicle references resolve the same way.
    const auto reread = Mission::fromJson(written, path);
    QVERIFY2(reread.ok(), reread.ok() ? "" : qPrintable(reread.error().toString()));
    QVERIFY(reread.value() == original.value());
    QCOMPARE(reread->toJson(), written);
    QCOMPARE(reread->drones.size(), original->drones.size());
    for (std::size_t i = 0; i < original->drones.size(); ++i) {
        QCOMPARE(reread->drones[i].uri, original->drones[i].uri);
        QCOMPARE(reread->drones[i].vehicleParameters.mass, original->drones[i].vehicleParameters.mass);
        QVERIFY(reread->drones[i].firmware == original->drones[i].firmware);
    }
    QCOMPARE(reread->faults.size(), original->faults.size());
}

void TstMission::refusesAControllerTheFormationsDoNotFit_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("where");
    const QString consensus = QStringLiteral("default.json: controller.kind: consensus needs the formation's "
                                             "interaction graph, and %1 is leader-referenced");
    const QString sensing = QStringLiteral("default.json: controller.decentralized.sensingRadius: %1 m is below the "
                                           "%2 m between the closest slots of %3");
    QTest::newRow("consensus, leader-referenced formation")
        << editedAll({{kKind, kConsensus}, {kTaxonomy, kLedBy1}}) << consensus.arg(QStringLiteral("formation"));
    QTest::newRow("consensus, leader-referenced change_formation")
        << editedAll({{kKind, kConsensus}, {kHold, kChangeToLedLine}})
        << consensus.arg(QStringLiteral("phases[3].formation"));
    QTest::newRow("decentralized, sensing radius below the slot spacing")
        << editedAll({{kKind, R"("kind": "decentralized_mpc", "decentralized": { "sensingRadius": 0.45 } })"}})
        << sensing.arg(QStringLiteral("0.45"), QStringLiteral("0.5"), QStringLiteral("formation"));
    QTest::newRow("decentralized, sensing radius below a change_formation's spacing")
        << editedAll({{kKind, R"("kind": "decentralized_mpc", "decentralized": { "sensingRadius": 0.6 } })"},
                      {kHold, kChangeToWideLine}})
        << sensing.arg(QStringLiteral("0.6"), QStringLiteral("0.8"), QStringLiteral("phases[3].formation"));
}

void TstMission::refusesAControllerTheFormationsDoNotFit()
{
    QFETCH(QByteArray, json);
    QFETCH(QString, where);
    const auto mission = Mission::fromJson(json, QStringLiteral("default.json"));
    QVERIFY2(!mission.ok(), "the controller was accepted");
    const QString message = mission.error().toString();
    QVERIFY2(message.startsWith(where), qPrintable(message));
}

void TstMission::acceptsAControllerTheFormationsFit_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::newRow("consensus, virtual structure") << editedAll({{kKind, kConsensus}});
    QTest::newRow("consensus, neighbour-referenced with its graph")
        << editedAll({{kKind, kConsensus}, {kTaxonomy, kNeighbourChain}});
    QTest::newRow("centralized MPC, leader-referenced") << editedAll({{kTaxonomy, kLedBy1}});
    QTest::newRow("decentralized, sensing radius at the slot spacing")
        << editedAll({{kKind, R"("kind": "decentralized_mpc", "decentralized": { "sensingRadius": 0.5 } })"}});
    QTest::newRow("decentralized, sensing radius covering the change_formation")
        << editedAll({{kKind, R"("kind": "decentralized_mpc", "decentralized": { "sensingRadius": 0.8 } })"},
                      {kHold, kChangeToWideLine}});
}

void TstMission::acceptsAControllerTheFormationsFit()
{
    QFETCH(QByteArray, json);
    const auto mission = Mission::fromJson(json, QStringLiteral("default.json"));
    QVERIFY2(mission.ok(), mission.ok() ? "" : qPrintable(mission.error().toString()));
}

void TstMission::decentralizedSettingsRoundTrip()
{
    const QByteArray json =
        edited("{ \"kind\": \"centralized_mpc\" }",
               "{ \"kind\": \"decentralized_mpc\", \"decentralized\": { \"sensingRadius\": 1.5, \"shareDelay\": 2, "
               "\"shareLoss\": 0.25, \"shareLossSeed\": 77, \"workers\": 2, \"maxNeighbours\": 6 } }");
    const auto mission = Mission::fromJson(json, defaultPath());
    QVERIFY2(mission.ok(), mission.ok() ? "" : qPrintable(mission.error().toString()));
    const swarm::control::DecentralizedMpcSettings &d = mission->controller.decentralized;
    QVERIFY(mission->controller.kind == swarm::mission::ControllerKind::DecentralizedMpc);
    QCOMPARE(d.sensingRadius, 1.5);
    QCOMPARE(d.shareDelay, 2);
    QCOMPARE(d.shareLoss, 0.25);
    QCOMPARE(d.shareLossSeed, std::uint64_t{77});
    QCOMPARE(d.workers, 2);
    QCOMPARE(d.maxNeighbours, 6);
    const auto reread = Mission::fromJson(mission->toJson(), defaultPath());
    QVERIFY(reread.ok());
    QCOMPARE(reread->controller.decentralized.shareLoss, 0.25);
    QCOMPARE(reread->controller.decentralized.shareLossSeed, std::uint64_t{77});
}

void TstMission::classicalControllerSettingsRoundTrip()
{
    const QByteArray json =
        edited("{ \"kind\": \"centralized_mpc\" }",
               R"({ "kind": "consensus", "potentialField": { "deadZone": 0.02, "repulsionGain": 0.5 },
             "consensus": { "form": "discrete", "positionGain": 5.0, "discreteRate": 2.5 } })");
    const auto mission = Mission::fromJson(json, QStringLiteral("default.json"));
    QVERIFY2(mission.ok(), mission.ok() ? "" : qPrintable(mission.error().toString()));
    const swarm::mission::ControllerSettings &c = mission->controller;
    QCOMPARE(c.kind, swarm::mission::ControllerKind::Consensus);
    QCOMPARE(c.potentialField.deadZone, 0.02);
    QCOMPARE(c.potentialField.repulsionGain, 0.5);
    QCOMPARE(c.potentialField.linearZone, swarm::control::PotentialFieldSettings{}.linearZone); // untouched default
    QCOMPARE(c.consensus.form, swarm::control::ConsensusForm::Discrete);
    QCOMPARE(c.consensus.positionGain, 5.0);
    QCOMPARE(c.consensus.discreteRate, 2.5);
    const auto reread = Mission::fromJson(mission->toJson(), QStringLiteral("default.json"));
    QVERIFY2(reread.ok(), reread.ok() ? "" : qPrintable(reread.error().toString()));
    QCOMPARE(reread->controller.consensus.form, swarm::control::ConsensusForm::Discrete);
    QCOMPARE(reread->controller.potentialField.deadZone, 0.02);
    QVERIFY(reread.value() == mission.value());
}

void TstMission::builtInDefaultEqualsDefaultFile()
{
    const auto file = Mission::fromJsonFile(defaultPath());
    QVERIFY2(file.ok(), file.ok() ? "" : qPrintable(file.error().toString()));
    const Mission builtIn = Mission::builtInDefault();
    if (!(file.value() == builtIn))
        qWarning().noquote() << "file:\n" << file->toJson() << "\nbuilt-in:\n" << builtIn.toJson();
    QVERIFY(file.value() == builtIn);
}

void TstMission::builtInDefaultIsValid()
{
    const Mission m = Mission::builtInDefault();
    const swarm::Status status = m.validate();
    QVERIFY2(status.ok(), status.ok() ? "" : qPrintable(status.error().toString()));
    QCOMPARE(m.drones.size(), std::size_t{4});
    QCOMPARE(m.formation.shape.kind, swarm::formation::ShapeKind::Diamond);
    QCOMPARE(m.controller.kind, swarm::mission::ControllerKind::CentralizedMpc);
    QVERIFY(m.controller.problem.speedReference); // missions default to the §6.9 variant
    QCOMPARE(m.phases.size(), std::size_t{5});
    QCOMPARE(m.phases[0].height, 1.0);
    QCOMPARE(m.phases[2].trajectory.kind, swarm::mission::TrajectoryKind::FigureEight);
    QCOMPARE(m.phases[3].kind, swarm::mission::Phase::Kind::Hold);
}

void TstMission::droneEntriesCarryTheSwarm()
{
    const auto mission = Mission::fromJsonFile(QDir(resourceDir()).filePath(QStringLiteral("missions/thesis-two-dongles-faults.json")));
    QVERIFY2(mission.ok(), mission.ok() ? "" : qPrintable(mission.error().toString()));
    const std::vector<swarm::mission::DroneEntry> &drones = mission->drones;
    QCOMPARE(drones.size(), std::size_t{4});
    QCOMPARE(drones[2].name, QStringLiteral("cf3"));
    QCOMPARE(drones[2].uri.dongleIndex, 1);
    QCOMPARE(int{drones[2].uri.lastAddressByte()}, 1);
    QCOMPARE(drones[2].rigidBodyId, 3);
    QCOMPARE(drones[2].vehicleParameters.mass, 0.027); // crazyflie-2.0-thesis preset
    QVERIFY(drones[2].firmware == swarm::vehicle::FirmwareVersion::Fw2017);
    QCOMPARE(mission->faults.size(), std::size_t{3});
    QCOMPARE(mission->faults[0].target, 2);
    QCOMPARE(mission->faults[1].target, 1);
}

void TstMission::missingFileNamesTheFile()
{
    const auto mission = Mission::fromJsonFile(QStringLiteral("/nonexistent/mission.json"));
    QVERIFY(!mission.ok());
    QVERIFY(mission.error().toString().startsWith(QStringLiteral("/nonexistent/mission.json")));
}

void TstMission::readsAndWritesSlotAssignment()
{
    // Absent: least travel. as_listed in the formation and in a change_formation phase, kept
    // through the canonical form.
    const auto byDefault = Mission::fromJson(defaultJson(), QStringLiteral("default.json"));
    QVERIFY(byDefault.ok());
    QVERIFY(byDefault->formation.slotAssignment == swarm::formation::SlotAssignment::LeastTravel);
    const auto crossing =
        Mission::fromJsonFile(QDir(resourceDir()).filePath(QStringLiteral("missions/square-diamond-crossing.json")));
    QVERIFY2(crossing.ok(), crossing.ok() ? "" : qPrintable(crossing.error().toString()));
    QVERIFY(crossing->formation.slotAssignment == swarm::formation::SlotAssignment::AsListed);
    QCOMPARE(crossing->phases[2].kind, Phase::Kind::ChangeFormation);
    QVERIFY(crossing->phases[2].formation.slotAssignment == swarm::formation::SlotAssignment::AsListed);
    const QByteArray written = crossing->toJson();
    QVERIFY(written.contains("\"slotAssignment\": \"as_listed\""));
    const auto reread = Mission::fromJson(written, QStringLiteral("written.json"));
    QVERIFY2(reread.ok(), reread.ok() ? "" : qPrintable(reread.error().toString()));
    QVERIFY(reread->phases[2].formation.slotAssignment == swarm::formation::SlotAssignment::AsListed);
}

QTEST_GUILESS_MAIN(TstMission)
#include "tst_mission.moc"

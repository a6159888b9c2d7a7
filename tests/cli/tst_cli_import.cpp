// swarmstation-cli import-crazyswarm run as a user would: the real binary through QProcess on the
// Crazyswarm2 fixture (tests/mission/data/crazyflies.yaml). Exit 0 writes a mission that loads;
// exit 2 names the reason on one stderr line and writes nothing.

#include "mission/Mission.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using swarm::mission::Mission;

namespace {

struct CliResult
{
    int exitCode = -1;
    QString out;
    QString err;
};

QString fixture() { return QStringLiteral(SWARM_MISSION_TEST_DATA "/crazyflies.yaml"); }

CliResult run(const QStringList &arguments)
{
    QProcess process;
    process.start(QStringLiteral(SWARM_CLI), arguments);
    CliResult result;
    if (!process.waitForStarted(10000) || !process.waitForFinished(60000)) {
        process.kill();
        process.waitForFinished();
        result.err = QStringLiteral("did not start or did not finish: ") + process.errorString();
        return result;
    }
    result.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    result.out = QString::fromUtf8(process.readAllStandardOutput());
    result.err = QString::fromUtf8(process.readAllStandardError());
    return result;
}

CliResult cli(const QStringList &arguments)
{
    return run(QStringList{QStringLiteral("import-crazyswarm")} + arguments);
}

} // namespace

class TstCliImport : public QObject
{
    Q_OBJECT

private slots:
    void helpNamesTheOptions();
    void writesAMissionThatLoads();
    void jsonReportListsEverything();
    void rulesAndForce();
    void importedMissionFliesToTheEnd();
    void rejectsBadInput_data();
    void rejectsBadInput();

private:
    QString path(const QString &name) const { return m_dir.filePath(name); }
    QString writeYaml(const QString &name, const QByteArray &yaml) const
    {
        QFile file(path(name));
        if (!file.open(QIODevice::WriteOnly) || file.write(yaml) != yaml.size())
            qFatal("cannot write %s", qPrintable(path(name)));
        return path(name);
    }

    QTemporaryDir m_dir;
};

void TstCliImport::helpNamesTheOptions()
{
    const CliResult r = cli({QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    for (const char *option : {"--out", "--rigid-body-ids", "--force", "--json", "voltage_critical"})
        QVERIFY2(r.out.contains(QLatin1String(option)), option);
}

void TstCliImport::writesAMissionThatLoads()
{
    const QString out = path(QStringLiteral("text.json"));
    const CliResult r = cli({fixture(), QStringLiteral("--out"), out});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY(r.out.startsWith(QStringLiteral("Imported 4 Crazyflie(s) from ")));
    QVERIFY(r.out.contains(QStringLiteral("Not imported: cf7 (enabled: false)")));
    QVERIFY(r.out.contains(QStringLiteral("safety.lowBatteryVoltage: 3.45 V (robot_types.cf21_mocap_deck.battery.voltage_critical 3.75 V at rest, less 0.3 V of sag under load)")));
    // Ignored keys are warnings on stderr, one line each.
    QVERIFY(r.err.contains(QStringLiteral("crazyflies.yaml: robots.cf4.led_colour: not a Crazyswarm2 key, ignored\n")));
    QVERIFY(r.err.contains(QStringLiteral("crazyflies.yaml: all.broadcasts: not used by SwarmStation, ignored\n")));
    auto mission = Mission::fromJsonFile(out);
    QVERIFY2(mission.ok(), qPrintable(mission ? QString() : mission.error().toString()));
    QCOMPARE(mission.value().drones.size(), std::size_t{4});
    QCOMPARE(mission.value().drones[3].name, QStringLiteral("cf4"));
    QCOMPARE(mission.value().drones[3].uri.toString(), QStringLiteral("radio://0/90/2M/E7E7E7E704"));
    QCOMPARE(mission.value().drones[3].rigidBodyId, 4);
}

void TstCliImport::jsonReportListsEverything()
{
    const QString out = path(QStringLiteral("report.json"));
    const CliResult r = cli({fixture(), QStringLiteral("--out"), out, QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err)); // in --json mode the ignored keys are in the JSON
    QJsonParseError error;
    const QJsonObject report = QJsonDocument::fromJson(r.out.toUtf8(), &error).object();
    QCOMPARE(error.error, QJsonParseError::NoError);
    QCOMPARE(report.value(QStringLiteral("out")).toString(), out);
    QCOMPARE(report.value(QStringLiteral("file_version")).toInt(), 3);
    QCOMPARE(report.value(QStringLiteral("rigid_body_ids")).toString(), QStringLiteral("name"));
    const QJsonArray drones = report.value(QStringLiteral("drones")).toArray();
    QCOMPARE(drones.size(), 4);
    QCOMPARE(drones.at(2).toObject().value(QStringLiteral("type")).toString(), QStringLiteral("cf21_mocap_deck"));
    QCOMPARE(drones.at(0).toObject().value(QStringLiteral("initial_position")).toArray(), (QJsonArray{-0.75, 0.0, 0.0}));
    const QJsonArray skipped = report.value(QStringLiteral("not_imported")).toArray();
    QCOMPARE(skipped.size(), 1);
    QCOMPARE(skipped.at(0).toObject().value(QStringLiteral("name")).toString(), QStringLiteral("cf7"));
    QCOMPARE(report.value(QStringLiteral("unknown_keys")).toArray(), QJsonArray{QStringLiteral("robots.cf4.led_colour")});
    QVERIFY(report.value(QStringLiteral("unused_keys")).toArray().contains(QStringLiteral("robots.cf2.firmware_params")));
    QCOMPARE(report.value(QStringLiteral("low_battery_voltage")).toDouble(), 3.45);
    QCOMPARE(report.value(QStringLiteral("critical_voltage")).toDouble(), 3.75);
    QCOMPARE(report.value(QStringLiteral("geofence")).toObject().value(QStringLiteral("grown")).toBool(), false);
    QVERIFY(Mission::fromJsonFile(out).ok());
}

void TstCliImport::rulesAndForce()
{
    const QString out = path(QStringLiteral("rules.json"));
    QCOMPARE(cli({fixture(), QStringLiteral("--out"), out}).exitCode, 0);
    // A second import onto the same file needs --force.
    const CliResult refused = cli({fixture(), QStringLiteral("--out"), out, QStringLiteral("--rigid-body-ids"), QStringLiteral("address")});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY(refused.err.contains(QStringLiteral("exists; use --force")));
    const CliResult forced = cli({fixture(), QStringLiteral("--out"), out, QStringLiteral("--force"),
                                  QStringLiteral("--rigid-body-ids"), QStringLiteral("order"), QStringLiteral("--json")});
    QVERIFY2(forced.exitCode == 0, qPrintable(forced.err));
    auto mission = Mission::fromJsonFile(out);
    QVERIFY(mission.ok());
    QCOMPARE(mission.value().drones[3].rigidBodyId, 4);
    QCOMPARE(QJsonDocument::fromJson(forced.out.toUtf8()).object().value(QStringLiteral("rigid_body_ids")).toString(),
             QStringLiteral("order"));
}

/// The import is a mission that flies: on full simulated batteries every drone finishes the
/// script and lands (a low-battery threshold taken from the file as a flying voltage lands them
/// early, and simulate exits 1).
void TstCliImport::importedMissionFliesToTheEnd()
{
    const QString out = path(QStringLiteral("fly.json"));
    QCOMPARE(cli({fixture(), QStringLiteral("--out"), out, QStringLiteral("--json")}).exitCode, 0);
    const CliResult flight = run({QStringLiteral("simulate"), QStringLiteral("--mission"), out, QStringLiteral("--db"),
                                  path(QStringLiteral("fly.db")), QStringLiteral("--no-packets"), QStringLiteral("--json")});
    const QJsonObject session = QJsonDocument::fromJson(flight.out.toUtf8()).object().value(QStringLiteral("session")).toObject();
    QVERIFY2(flight.exitCode == 0, qPrintable(session.value(QStringLiteral("abort_reason")).toString() + flight.err));
    QCOMPARE(session.value(QStringLiteral("status")).toString(), QStringLiteral("finished"));
}

void TstCliImport::rejectsBadInput_data()
{
    QTest::addColumn<QStringList>("arguments"); // "@bad" is the bad YAML file's path
    QTest::addColumn<QString>("reason");        // a part of the one stderr line

    QTest::newRow("no file") << QStringList{QStringLiteral("--out"), QStringLiteral("x.json")} << "missing the Crazyswarm2 file";
    QTest::newRow("no --out") << QStringList{fixture()} << "missing --out";
    QTest::newRow("two files") << QStringList{fixture(), fixture(), QStringLiteral("--out"), QStringLiteral("x.json")}
                               << "unexpected argument";
    QTest::newRow("bad rule") << QStringList{fixture(), QStringLiteral("--out"), QStringLiteral("x.json"),
                                             QStringLiteral("--rigid-body-ids"), QStringLiteral("serial")}
                              << "--rigid-body-ids \"serial\": expected name, address or order";
    QTest::newRow("no such file") << QStringList{QStringLiteral("missing.yaml"), QStringLiteral("--out"), QStringLiteral("x.json")}
                                  << "missing.yaml: cannot open";
    QTest::newRow("bad uri") << QStringList{QStringLiteral("@bad"), QStringLiteral("--out"), QStringLiteral("x.json")}
                             << "bad.yaml: robots.cf231.uri: radio URI 'radio://0/80/2M/E7E7E7E7G7'";
}

void TstCliImport::rejectsBadInput()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, reason);
    const QString bad = writeYaml(QStringLiteral("bad.yaml"),
        "robots:\n  cf231:\n    enabled: true\n    uri: radio://0/80/2M/E7E7E7E7G7\n"
        "    initial_position: [0.0, 0.0, 0.0]\n    type: cf21\n"
        "robot_types:\n  cf21:\n    big_quad: false\n");
    const QString out = path(QStringLiteral("x.json"));
    for (QString &a : arguments) {
        if (a == QLatin1String("@bad"))
            a = bad;
        else if (a == QLatin1String("x.json"))
            a = out;
    }
    const CliResult r = cli(arguments);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.startsWith(QStringLiteral("swarmstation-cli: ")), qPrintable(r.err));
    QVERIFY2(r.err.contains(reason), qPrintable(r.err));
    QCOMPARE(r.err.count(QLatin1Char('\n')), 1); // one line
    QVERIFY(r.out.isEmpty());
    QVERIFY2(!QFileInfo::exists(out), "a failed import wrote the mission");
}

QTEST_GUILESS_MAIN(TstCliImport)
#include "tst_cli_import.moc"

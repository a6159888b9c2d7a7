// swarmstation-cli simulate run as a user would: the real binary through QProcess
// (docs/architecture.md, Contracts: --help, --json, exit code 0 or non-zero with one line on stderr; a bad mission file
// names the file, the field and what was expected, and nothing flies).

#include "log/RunReader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>

using namespace swarm;

namespace {

struct CliResult
{
    int exitCode = -1;
    QString out;
    QString err;
};

QString dataFile(const char *name) { return QStringLiteral(SWARM_SESSION_DATA "/") + QLatin1String(name); }

} // namespace

class TestCliSimulate : public QObject
{
    Q_OBJECT

private slots:
    void rejectsBadInput_data();
    void rejectsBadInput();
    void helpListsTheOptions();
    void jsonHasSessionMetricsAndStore();
    void summaryIntoTheDefaultStore();
    /// --controller flies that kind instead of the mission's: judged on the setpoints sent.
    void controllerOptionOverridesTheMission();
    void interruptLandsEveryDrone();
    void secondInterruptStopsTheMotors();
    /// 0 finished, 1 flew but did not finish, 2 nothing flew; the JSON and the store agree.
    void exitCodeTellsTheOutcome_data();
    void exitCodeTellsTheOutcome();

private:
    QProcessEnvironment environment() const;
    CliResult cli(const QStringList &arguments) const;
    /// Starts a real-time flight, sends `interrupts` SIGINTs from `after` ms on, 500 ms apart.
    CliResult interrupted(int interrupts, int after, const QString &db) const;
    QString path(const QString &name) const { return m_dir.filePath(name); }

    QTemporaryDir m_dir;
};

QProcessEnvironment TestCliSimulate::environment() const
{
    // The default --db lives under XDG_DATA_HOME: keep it inside the test's directory.
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_DATA_HOME"), path(QStringLiteral("xdg")));
    return env;
}

CliResult TestCliSimulate::cli(const QStringList &arguments) const
{
    QProcess process;
    process.setProcessEnvironment(environment());
    process.start(QStringLiteral(SWARM_CLI), QStringList{QStringLiteral("simulate")} + arguments);
    CliResult result;
    if (!process.waitForStarted(10000) || !process.waitForFinished(240000)) {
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

CliResult TestCliSimulate::interrupted(int interrupts, int after, const QString &db) const
{
    QProcess process;
    process.setProcessEnvironment(environment());
    process.start(QStringLiteral(SWARM_CLI), {QStringLiteral("simulate"), QStringLiteral("--realtime"), QStringLiteral("--json"),
                                              QStringLiteral("--db"), db});
    CliResult result;
    if (!process.waitForStarted(10000))
        return result;
    for (int i = 0; i < interrupts; ++i) {
        QTest::qWait(i == 0 ? after : 500);
        // processId() is 0 once the process has ended, and kill(0) would signal our own process
        // group (ctest included): only a live child gets the interrupt.
        const auto pid = static_cast<pid_t>(process.processId());
        if (pid <= 0 || process.state() != QProcess::Running) {
            result.err = QStringLiteral("the flight ended before interrupt %1").arg(i + 1);
            process.waitForFinished();
            return result;
        }
        ::kill(pid, SIGINT);
    }
    // Landing from 1 m takes a few seconds; the mission itself would take another 45.
    if (!process.waitForFinished(30000)) {
        process.kill();
        process.waitForFinished();
        result.err = QStringLiteral("did not stop within 30 s of the interrupt");
        return result;
    }
    result.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    result.out = QString::fromUtf8(process.readAllStandardOutput());
    result.err = QString::fromUtf8(process.readAllStandardError());
    return result;
}

void TestCliSimulate::rejectsBadInput_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QStringList>("expected"); // fragments of the one stderr line
    QTest::newRow("malformed mission") << QStringList{QStringLiteral("--mission"), dataFile("bad-mission.json")}
                                       << QStringList{QStringLiteral("bad-mission.json"), QStringLiteral("swarm.drones[2].uri"),
                                                      QStringLiteral("3M"), QStringLiteral("expected")};
    QTest::newRow("missing mission") << QStringList{QStringLiteral("--mission"), dataFile("no-such-mission.json")}
                                     << QStringList{QStringLiteral("no-such-mission.json"), QStringLiteral("cannot open")};
    QTest::newRow("bad seed") << QStringList{QStringLiteral("--seed"), QStringLiteral("minus-one")}
                              << QStringList{QStringLiteral("--seed"), QStringLiteral("minus-one")};
    QTest::newRow("unknown option") << QStringList{QStringLiteral("--drones"), QStringLiteral("4")}
                                    << QStringList{QStringLiteral("drones")};
    QTest::newRow("unknown controller")
        << QStringList{QStringLiteral("--controller"), QStringLiteral("pid")}
        << QStringList{QStringLiteral("--controller"), QStringLiteral("\"pid\""),
                       QStringLiteral("centralized_mpc, hover_pid, decentralized_mpc, potential_field, consensus")};
    QTest::newRow("controller the formation does not fit")
        << QStringList{QStringLiteral("--mission"), dataFile("leader-diamond.json"), QStringLiteral("--controller"),
                       QStringLiteral("consensus")}
        << QStringList{QStringLiteral("leader-diamond.json with --controller consensus"),
                       QStringLiteral("controller.kind"), QStringLiteral("leader-referenced")};
    QTest::newRow("stray argument") << QStringList{QStringLiteral("default.json")}
                                    << QStringList{QStringLiteral("unexpected argument"), QStringLiteral("default.json")};
}

void TestCliSimulate::rejectsBadInput()
{
    QFETCH(QStringList, arguments);
    QFETCH(QStringList, expected);
    const QString db = path(QStringLiteral("rejected.db"));
    const CliResult r = cli(arguments + QStringList{QStringLiteral("--db"), db});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
    QVERIFY2(r.err.startsWith(QStringLiteral("swarmstation-cli: ")), qPrintable(r.err));
    QCOMPARE(r.err.count(QLatin1Char('\n')), 1); // one line
    for (const QString &fragment : expected)
        QVERIFY2(r.err.contains(fragment), qPrintable(QStringLiteral("\"%1\" not in: %2").arg(fragment, r.err)));
    QVERIFY2(!QFileInfo::exists(db), "nothing flies, nothing is recorded");
}

void TestCliSimulate::helpListsTheOptions()
{
    const CliResult r = cli({QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains(QStringLiteral("swarmstation-cli simulate")));
    for (const char *option : {"--mission", "--db", "--realtime", "--seed", "--controller", "--json", "--no-packets"})
        QVERIFY2(r.out.contains(QLatin1String(option)), option);
}

void TestCliSimulate::jsonHasSessionMetricsAndStore()
{
    const QString db = path(QStringLiteral("json.db"));
    const CliResult r = cli({QStringLiteral("--db"), db, QStringLiteral("--seed"), QStringLiteral("3"), QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err)); // no progress bar when stderr is not a terminal
    QJsonParseError error;
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8(), &error).object();
    QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
    QCOMPARE(QStringList(o.keys()), (QStringList{QStringLiteral("db"), QStringLiteral("metrics"), QStringLiteral("session")}));
    QCOMPARE(o[QStringLiteral("db")].toString(), QFileInfo(db).absoluteFilePath());

    const QJsonObject session = o[QStringLiteral("session")].toObject();
    const QJsonObject metrics = o[QStringLiteral("metrics")].toObject();
    QVERIFY(session[QStringLiteral("completed")].toBool());
    QCOMPARE(session[QStringLiteral("status")].toString(), QStringLiteral("finished"));
    QVERIFY(session[QStringLiteral("abort_reason")].isNull());
    QVERIFY(session[QStringLiteral("flew")].toBool());
    QVERIFY2(!session.contains(QStringLiteral("all_landed")), "one all_landed, the metrics'");
    QVERIFY(session[QStringLiteral("failure")].isNull());
    QCOMPARE(session[QStringLiteral("final_states")].toArray().size(), 4);
    for (const QJsonValue &s : session[QStringLiteral("final_states")].toArray())
        QCOMPARE(s.toString(), QStringLiteral("landed"));
    QVERIFY(session[QStringLiteral("simulated_s")].toDouble() > 45.0);
    QCOMPARE(session[QStringLiteral("records_dropped")].toDouble(), 0.0);
    const qint64 runId = session[QStringLiteral("run_id")].toInteger();
    QVERIFY(runId >= 1);
    QCOMPARE(metrics[QStringLiteral("run_id")].toInteger(), runId);
    QVERIFY(metrics[QStringLiteral("all_landed")].toBool());
    QCOMPARE(metrics[QStringLiteral("safety_events")].toInt(), 0);
    QVERIFY(!metrics[QStringLiteral("episodes")].toArray().isEmpty());
    QVERIFY(metrics[QStringLiteral("episodes")].toArray().first()[QStringLiteral("time_to_formation_s")].isDouble());

    auto reader = log::RunReader::open(db);
    QVERIFY(reader);
    auto run = reader.value().run(runId);
    QVERIFY(run);
    QCOMPARE(run.value().status, log::RunStatus::Finished);
    QVERIFY(run.value().info.parametersJson.contains(QStringLiteral("\"seed\":3")));
    auto packets = reader.value().radioPackets(runId);
    QVERIFY(packets);
    QVERIFY(!packets.value().empty());
}

void TestCliSimulate::summaryIntoTheDefaultStore()
{
    const CliResult r = cli({QStringLiteral("--no-packets")});
    QCOMPARE(r.exitCode, 0);
    const QRegularExpression recorded(QStringLiteral("^Recorded as run (\\d+) in (.+)$"), QRegularExpression::MultilineOption);
    const QRegularExpressionMatch m = recorded.match(r.out);
    QVERIFY2(m.hasMatch(), qPrintable(r.out));
    const QString db = m.captured(2);
    // session::defaultRunStorePath() under the test's XDG_DATA_HOME, created by the first run.
    QVERIFY2(db == path(QStringLiteral("xdg/swarmstation/runs.db")), qPrintable(db));
    QVERIFY(QFileInfo(db).isFile());
    for (const char *line : {"Mission \"default\": 4 drones, virtual time, seed 1", "Final states: cf1 landed, cf2 landed, cf3 landed, cf4 landed",
                             "T_f", "mean dev", "in formation", "Closest approach: 0.", "Controller step: median", "Loop period: p99 jitter",
                             "Safety events: 0", "Every drone landed."})
        QVERIFY2(r.out.contains(QLatin1String(line)), qPrintable(QStringLiteral("\"%1\" not in:\n%2").arg(QLatin1String(line), r.out)));

    auto reader = log::RunReader::open(db);
    QVERIFY(reader);
    auto packets = reader.value().radioPackets(m.captured(1).toLongLong());
    QVERIFY(packets);
    QVERIFY(packets.value().empty()); // --no-packets
}

void TestCliSimulate::controllerOptionOverridesTheMission()
{
    // default.json names centralized_mpc; the same file flown twice, the second time as hover_pid.
    const QString db = path(QStringLiteral("override.db"));
    const QString mission = QStringLiteral(SWARM_TEST_RESOURCE_DIR "/missions/default.json");
    QCOMPARE(cli({QStringLiteral("--mission"), mission, QStringLiteral("--db"), db, QStringLiteral("--no-packets")})
                 .exitCode,
             0);
    const CliResult r = cli({QStringLiteral("--mission"), mission, QStringLiteral("--controller"),
                             QStringLiteral("hover_pid"), QStringLiteral("--db"), db, QStringLiteral("--no-packets")});
    QCOMPARE(r.exitCode, 0);

    auto reader = log::RunReader::open(db);
    QVERIFY(reader);
    auto runs = reader.value().listRuns();
    QVERIFY(runs);
    QCOMPARE(runs.value().size(), std::size_t{2});
    // In formation the MPC commands a yaw rate on every tick (it regulates the heading); the
    // hover PID commands none.
    for (std::size_t k = 0; k < 2; ++k) {
        auto samples = reader.value().samples(runs.value()[k].id);
        QVERIFY(samples);
        int inFormation = 0, turning = 0;
        for (const log::SampleRecord &s : samples.value()) {
            if (s.flightState != engine::FlightState::InFormation)
                continue;
            ++inFormation;
            turning += s.yawRateDegPerS != 0.0 ? 1 : 0;
        }
        QVERIFY2(inFormation > 1000, qPrintable(QString::number(inFormation)));
        if (k == 0)
            QVERIFY2(turning > inFormation / 2, qPrintable(QStringLiteral("%1 of %2").arg(turning).arg(inFormation)));
        else
            QCOMPARE(turning, 0);
    }
    QCOMPARE(runs.value()[0].info.controller, QStringLiteral("cgmres-mpc"));
    QCOMPARE(runs.value()[1].info.controller, QStringLiteral("hover-pid"));
    QVERIFY2(r.out.contains(QStringLiteral("controller hover_pid")), qPrintable(r.out));
}

void TestCliSimulate::interruptLandsEveryDrone()
{
    // At 6 s the swarm is up (connect about 1 s, take-off 3 s) and going into formation.
    const CliResult r = interrupted(1, 6000, path(QStringLiteral("interrupted.db")));
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(QStringLiteral("interrupted: landing every drone")), qPrintable(r.err));
    QVERIFY2(r.err.contains(QStringLiteral("swarmstation-cli: interrupted (SIGINT): every drone was told to land")), qPrintable(r.err));
    const QJsonObject output = QJsonDocument::fromJson(r.out.toUtf8()).object();
    const QJsonObject session = output[QStringLiteral("session")].toObject();
    QVERIFY2(output[QStringLiteral("metrics")][QStringLiteral("all_landed")].toBool(), qPrintable(r.out));
    QCOMPARE(session[QStringLiteral("status")].toString(), QStringLiteral("aborted"));
    QVERIFY2(session[QStringLiteral("abort_reason")].toString().contains(QStringLiteral("interrupted")), qPrintable(r.out));
    for (const QJsonValue &s : session[QStringLiteral("final_states")].toArray())
        QCOMPARE(s.toString(), QStringLiteral("landed"));
    // Stopped long before the mission's 51 s.
    QVERIFY2(session[QStringLiteral("simulated_s")].toDouble() < 20.0, qPrintable(r.out));
    // The store says the mission did not play to its end, and why.
    auto reader = log::RunReader::open(path(QStringLiteral("interrupted.db")));
    QVERIFY(reader);
    auto run = reader.value().run(session[QStringLiteral("run_id")].toInteger());
    QVERIFY(run);
    QCOMPARE(run.value().status, log::RunStatus::Aborted);
    auto events = reader.value().events(session[QStringLiteral("run_id")].toInteger());
    QVERIFY(events);
    QVERIFY(!events.value().empty());
    QCOMPARE(events.value().back().kind, QStringLiteral("run.aborted"));
}

void TestCliSimulate::secondInterruptStopsTheMotors()
{
    const CliResult r = interrupted(2, 6000, path(QStringLiteral("stopped.db")));
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(QStringLiteral("interrupted again: emergency stop")), qPrintable(r.err));
    QVERIFY2(r.err.contains(QStringLiteral("interrupted twice (SIGINT): motors stopped")), qPrintable(r.err));
    const QJsonObject session = QJsonDocument::fromJson(r.out.toUtf8()).object()[QStringLiteral("session")].toObject();
    bool anyStopped = false;
    for (const QJsonValue &s : session[QStringLiteral("final_states")].toArray())
        anyStopped = anyStopped || s.toString() == QStringLiteral("emergency");
    QVERIFY2(anyStopped, qPrintable(r.out));
}

void TestCliSimulate::exitCodeTellsTheOutcome_data()
{
    QTest::addColumn<QJsonArray>("faults");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("status");
    QTest::addColumn<bool>("allLanded");
    QTest::addColumn<QString>("reason"); // a fragment of the abort reason and the stderr line
    const auto fault = [](const char *kind, double start, double end, double value = -1.0) {
        QJsonObject f{{QStringLiteral("kind"), QLatin1String(kind)}, {QStringLiteral("start"), start}, {QStringLiteral("end"), end}};
        if (QLatin1String(kind) == QLatin1String("radio_blackout"))
            f.insert(QStringLiteral("dongle"), -1);
        else
            f.insert(QStringLiteral("drone"), QStringLiteral("cf2"));
        if (value >= 0.0) {
            f.remove(QStringLiteral("end")); // a motor failure is permanent
            f.insert(QStringLiteral("motor"), 1);
            f.insert(QStringLiteral("value"), value);
        }
        return f;
    };
    // Every dongle blacked out for 2.5 s: every drone falls once its firmware's watchdog cuts it.
    QTest::newRow("every dongle blacked out") << QJsonArray{fault("radio_blackout", 16.0, 18.5)} << 1 << QStringLiteral("aborted") << false
                                              << QStringLiteral("cf1 crashed");
    QTest::newRow("a motor fails") << QJsonArray{fault("motor_failure", 16.0, 16.0, 0.0)} << 1 << QStringLiteral("aborted") << false
                                   << QStringLiteral("cf2 crashed");
    // cf2 is never seen: nothing connects, nothing flies.
    QTest::newRow("never tracked") << QJsonArray{fault("mocap_loss", 0.0, 1000.0)} << 2 << QStringLiteral("aborted") << true
                                   << QStringLiteral("connect did not finish");
}

void TestCliSimulate::exitCodeTellsTheOutcome()
{
    QFETCH(QJsonArray, faults);
    QFETCH(int, exitCode);
    QFETCH(QString, status);
    QFETCH(bool, allLanded);
    QFETCH(QString, reason);
    QFile defaults(qEnvironmentVariable("SWARM_RESOURCE_DIR") + QStringLiteral("/missions/default.json"));
    QVERIFY(defaults.open(QIODevice::ReadOnly));
    QJsonObject mission = QJsonDocument::fromJson(defaults.readAll()).object();
    mission.insert(QStringLiteral("faults"), faults);
    const QString file = path(QStringLiteral("%1.json").arg(QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('-'))));
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(QJsonDocument(mission).toJson());
    out.close();

    const CliResult r = cli({QStringLiteral("--mission"), file, QStringLiteral("--db"), path(QStringLiteral("outcome.db")), QStringLiteral("--json"),
                             QStringLiteral("--no-packets")});
    QCOMPARE(r.exitCode, exitCode);
    QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
    QVERIFY2(r.err.contains(reason), qPrintable(r.err));
    const QJsonObject output = QJsonDocument::fromJson(r.out.toUtf8()).object();
    const QJsonObject session = output[QStringLiteral("session")].toObject();
    QCOMPARE(session[QStringLiteral("status")].toString(), status);
    QVERIFY2(session[QStringLiteral("abort_reason")].toString().contains(reason), qPrintable(r.out));
    QCOMPARE(session[QStringLiteral("flew")].toBool(), exitCode == 1);
    if (output[QStringLiteral("metrics")].isObject())
        QCOMPARE(output[QStringLiteral("metrics")][QStringLiteral("all_landed")].toBool(), allLanded);
    auto reader = log::RunReader::open(path(QStringLiteral("outcome.db")));
    QVERIFY(reader);
    auto run = reader.value().run(session[QStringLiteral("run_id")].toInteger());
    QVERIFY(run);
    QCOMPARE(QLatin1String(log::runStatusName(run.value().status)), status);
}

QTEST_GUILESS_MAIN(TestCliSimulate)
#include "tst_cli_simulate.moc"

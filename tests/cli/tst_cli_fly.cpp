// swarmstation-cli fly --simulate run as an operator would: the real binary through QProcess, the
// answer on its stdin, Ctrl-C as SIGINT. Judged on what the run store recorded of the drones
// (their tracked heights and the thrust of every setpoint sent), not on the command's own words.

#include "log/RunReader.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QElapsedTimer>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <map>
#include <optional>

#include <csignal>

using namespace swarm;

namespace {

struct CliResult
{
    int exitCode = -1;
    QString out;
    QString err;
};

CliResult runCli(const QStringList &arguments, const QByteArray &input, int timeoutMs)
{
    QProcess process;
    process.start(QStringLiteral(SWARM_CLI), arguments);
    if (!process.waitForStarted())
        return {};
    process.write(input);
    process.closeWriteChannel();
    CliResult r;
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        return r;
    }
    r.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    r.out = QString::fromUtf8(process.readAllStandardOutput());
    r.err = QString::fromUtf8(process.readAllStandardError());
    return r;
}

QString defaultMission() { return QStringLiteral(SWARM_RESOURCE_DIR "/missions/default.json"); }

/// Per drone of the last run: the highest tracked height and the largest thrust sent.
struct Flown
{
    double maxHeight = 0.0;
    int maxThrust = 0;
    double lastHeight = 0.0;
};

std::map<int, Flown> flownByDrone(const QString &db, qint64 &runId, log::RunStatus &status)
{
    std::map<int, Flown> flown;
    auto reader = log::RunReader::open(db);
    if (!reader)
        return flown;
    auto runs = reader.value().listRuns();
    if (!runs || runs.value().empty())
        return flown;
    runId = runs.value().back().id;
    status = runs.value().back().status;
    auto samples = reader.value().samples(runId);
    if (!samples)
        return flown;
    for (const log::SampleRecord &s : samples.value()) {
        Flown &f = flown[s.drone];
        f.maxHeight = std::max(f.maxHeight, s.position[2]);
        f.maxThrust = std::max(f.maxThrust, static_cast<int>(s.thrust));
        f.lastHeight = s.position[2];
    }
    return flown;
}

/// Every drone of the newest run in `db` has a stored sample above `height`, as far as written.
bool everyDroneAbove(const QString &db, double height)
{
    qint64 runId = 0;
    log::RunStatus status = log::RunStatus::Running;
    const std::map<int, Flown> flown = flownByDrone(db, runId, status);
    return flown.size() == 4 && std::all_of(flown.begin(), flown.end(), [height](const auto &f) { return f.second.maxHeight > height; });
}

/// The first stored event of this kind in the newest run, if any.
std::optional<log::EventRecord> firstEvent(const QString &db, const QString &kind)
{
    auto reader = log::RunReader::open(db);
    if (!reader)
        return std::nullopt;
    auto runs = reader.value().listRuns();
    if (!runs || runs.value().empty())
        return std::nullopt;
    auto events = reader.value().events(runs.value().back().id);
    if (!events)
        return std::nullopt;
    for (const log::EventRecord &e : events.value()) {
        if (e.kind == kind)
            return e;
    }
    return std::nullopt;
}

} // namespace

class TestCliFly : public QObject
{
    Q_OBJECT

private slots:
    void yesFliesTheDefaultMission();
    void noOnStdinKeepsEveryDroneDown();
    void failedCheckIsNamedAndNothingTakesOff();
    void ctrlCLandsAndASecondStops_data();
    void ctrlCLandsAndASecondStops();
    void rejectsBadInput_data();
    void rejectsBadInput();

private:
    QString path(const QString &name) const { return m_dir.filePath(name); }
    QTemporaryDir m_dir;
};

void TestCliFly::yesFliesTheDefaultMission()
{
    const QString db = path(QStringLiteral("yes.sqlite"));
    const CliResult r = runCli({QStringLiteral("fly"), QStringLiteral("--simulate"), QStringLiteral("--yes"), QStringLiteral("--json"),
                                QStringLiteral("--mission"), defaultMission(), QStringLiteral("--db"), db},
                               {}, 150000);
    qInfo().noquote() << r.err.right(400);
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.contains(QStringLiteral("Pre-flight checklist:")), qPrintable(r.err));
    const QJsonObject json = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(json.value(QStringLiteral("session")).toObject().value(QStringLiteral("status")).toString(), QStringLiteral("finished"));
    QCOMPARE(json.value(QStringLiteral("preflight")).toArray().size(), 4);

    qint64 runId = 0;
    log::RunStatus status = log::RunStatus::Running;
    const std::map<int, Flown> flown = flownByDrone(db, runId, status);
    QCOMPARE(runId, json.value(QStringLiteral("session")).toObject().value(QStringLiteral("run_id")).toInteger());
    QCOMPARE(status, log::RunStatus::Finished);
    QCOMPARE(flown.size(), std::size_t{4});
    for (const auto &[drone, f] : flown) {
        // The default mission takes off to 1 m and lands: every drone climbed, and came down.
        QVERIFY2(f.maxHeight > 0.8, qPrintable(QStringLiteral("drone %1 reached %2 m").arg(drone).arg(f.maxHeight)));
        QVERIFY2(f.lastHeight < 0.1, qPrintable(QStringLiteral("drone %1 ended at %2 m").arg(drone).arg(f.lastHeight)));
    }
}

void TestCliFly::noOnStdinKeepsEveryDroneDown()
{
    const QString db = path(QStringLiteral("no.sqlite"));
    const CliResult r = runCli({QStringLiteral("fly"), QStringLiteral("--simulate"), QStringLiteral("--mission"), defaultMission(),
                                QStringLiteral("--db"), db},
                               "n\n", 60000);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.out.contains(QStringLiteral("Authorise 4 drones that passed? [y/N]")), qPrintable(r.out));
    QVERIFY2(r.err.contains(QStringLiteral("not authorised by the operator")), qPrintable(r.err));
    qint64 runId = 0;
    log::RunStatus status = log::RunStatus::Running;
    const std::map<int, Flown> flown = flownByDrone(db, runId, status);
    QCOMPARE(flown.size(), std::size_t{4});
    QCOMPARE(status, log::RunStatus::Aborted);
    for (const auto &[drone, f] : flown) {
        QCOMPARE(f.maxThrust, 0); // not one setpoint with thrust left for the radio
        QVERIFY2(f.maxHeight < 0.05, qPrintable(QStringLiteral("drone %1 at %2 m").arg(drone).arg(f.maxHeight)));
    }
}

void TestCliFly::failedCheckIsNamedAndNothingTakesOff()
{
    // A rest-voltage threshold above the simulated drones' full 4.18 V: every battery line fails.
    QFile file(defaultMission());
    QVERIFY(file.open(QIODevice::ReadOnly));
    QJsonObject mission = QJsonDocument::fromJson(file.readAll()).object();
    QJsonObject preflight = mission.value(QStringLiteral("preflight")).toObject();
    preflight.insert(QStringLiteral("minRestVoltage"), 4.3);
    mission.insert(QStringLiteral("preflight"), preflight);
    const QString missionFile = path(QStringLiteral("high-threshold.json"));
    QFile out(missionFile);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(QJsonDocument(mission).toJson());
    out.close();

    const QString db = path(QStringLiteral("battery.sqlite"));
    const CliResult r = runCli({QStringLiteral("fly"), QStringLiteral("--simulate"), QStringLiteral("--yes"), QStringLiteral("--mission"),
                                missionFile, QStringLiteral("--db"), db},
                               {}, 60000);
    QCOMPARE(r.exitCode, 2);
    const QStringList errLines = r.err.trimmed().split(QLatin1Char('\n'));
    QCOMPARE(errLines.size(), 1);
    const QString &reason = errLines.front();
    QVERIFY2(reason.contains(QStringLiteral("0 of 4 drones passed the pre-flight check")), qPrintable(reason));
    QVERIFY2(reason.contains(QStringLiteral("cf1 (radio://0/80/2M/E7E7E7E701): battery: 4.18 V at rest, at least 4.30 V")), qPrintable(reason));
    QVERIFY2(r.out.contains(QStringLiteral("battery       FAILED")), qPrintable(r.out));
    qint64 runId = 0;
    log::RunStatus status = log::RunStatus::Running;
    const std::map<int, Flown> flown = flownByDrone(db, runId, status);
    QCOMPARE(flown.size(), std::size_t{4});
    for (const auto &[drone, f] : flown) {
        QCOMPARE(f.maxThrust, 0);
        QVERIFY(f.maxHeight < 0.05);
    }
}

void TestCliFly::ctrlCLandsAndASecondStops_data()
{
    QTest::addColumn<bool>("twice");
    QTest::newRow("once: land") << false;
    QTest::newRow("twice: stop during the landing") << true;
}

void TestCliFly::ctrlCLandsAndASecondStops()
{
    // The operator presses Ctrl-C as soon as the swarm is airborne (every drone above 0.3 m in
    // the store, early in the 1 m take-off): the mission is not flown, the drones land; a
    // second Ctrl-C while they descend cuts the motors.
    QFETCH(bool, twice);
    const QString db = path(twice ? QStringLiteral("ctrl-c-twice.sqlite") : QStringLiteral("ctrl-c.sqlite"));
    QProcess process;
    process.start(QStringLiteral(SWARM_CLI), {QStringLiteral("fly"), QStringLiteral("--simulate"), QStringLiteral("--yes"),
                                              QStringLiteral("--mission"), defaultMission(), QStringLiteral("--db"), db});
    QVERIFY(process.waitForStarted());
    process.closeWriteChannel();
    QByteArray out;
    const auto readUntil = [&process, &out](const QByteArray &text, int timeoutMs) {
        QElapsedTimer timer;
        timer.start();
        while (!out.contains(text) && timer.elapsed() < timeoutMs) {
            process.waitForReadyRead(50);
            out += process.readAllStandardOutput();
        }
        return out.contains(text);
    };
    QVERIFY2(readUntil("taking off.", 30000), out.constData());
    QElapsedTimer climbing;
    climbing.start();
    while (!everyDroneAbove(db, 0.3) && climbing.elapsed() < 10000)
        QTest::qWait(50);
    QVERIFY2(everyDroneAbove(db, 0.3), "the swarm never climbed above 0.3 m");
    ::kill(static_cast<pid_t>(process.processId()), SIGINT);
    QVERIFY2(readUntil("interrupted: landing every drone", 5000), out.constData());
    if (twice) {
        // Well into the descent from about 0.3-0.5 m, before the floor.
        QTest::qWait(300);
        ::kill(static_cast<pid_t>(process.processId()), SIGINT);
        QVERIFY2(readUntil("interrupted again: stopping every drone's motors", 5000), out.constData());
    }
    QVERIFY(process.waitForFinished(30000));
    out += process.readAllStandardOutput();
    const QString err = QString::fromUtf8(process.readAllStandardError());
    qInfo().noquote() << out.right(300) << "\nstderr:" << err;
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(process.exitCode(), 1); // flew, did not finish
    QCOMPARE(err.trimmed().count(QLatin1Char('\n')), 0);

    // The run is stored aborted, with the operator's reason; the mission's own phases after the
    // take-off never started.
    qint64 runId = 0;
    log::RunStatus status = log::RunStatus::Running;
    flownByDrone(db, runId, status);
    QCOMPARE(status, log::RunStatus::Aborted);
    const std::optional<log::EventRecord> aborted = firstEvent(db, QStringLiteral("run.aborted"));
    QVERIFY(aborted);
    QVERIFY2(aborted->message.contains(twice ? QStringLiteral("interrupted twice (SIGINT)") : QStringLiteral("interrupted (SIGINT)")),
             qPrintable(aborted->message));
    const std::optional<log::EventRecord> land = firstEvent(db, QStringLiteral("command.land"));
    QVERIFY(land);
    const std::optional<log::EventRecord> stop = firstEvent(db, QStringLiteral("command.stop"));
    QCOMPARE(stop.has_value(), twice);

    auto reader = log::RunReader::open(db);
    QVERIFY(reader);
    auto samples = reader.value().samples(runId);
    QVERIFY(samples);
    std::map<int, double> heightAtStop, lastHeight;
    for (const log::SampleRecord &s : samples.value()) {
        lastHeight[s.drone] = s.position[2];
        if (s.t <= land->t)
            continue;
        if (!twice || s.t < stop->t) {
            // Landing under control: the motors still carry the drone above the floor, and it
            // comes down no faster than a controlled descent.
            if (s.position[2] > 0.1)
                QVERIFY2(s.thrust > 0, qPrintable(QStringLiteral("drone %1 at %2 m with thrust 0 at t = %3 s").arg(s.drone).arg(s.position[2]).arg(s.t)));
            QVERIFY2(s.velocity[2] > -1.0, qPrintable(QStringLiteral("drone %1 fell at %2 m/s at t = %3 s").arg(s.drone).arg(s.velocity[2]).arg(s.t)));
            heightAtStop[s.drone] = s.position[2];
        } else if (s.t > stop->t + 0.015) {
            // Stopped: from the tick after the command on, not one setpoint with thrust.
            QVERIFY2(s.thrust == 0, qPrintable(QStringLiteral("drone %1: thrust %2 at t = %3 s, stop at %4 s").arg(s.drone).arg(s.thrust).arg(s.t).arg(stop->t)));
        }
    }
    QCOMPARE(lastHeight.size(), std::size_t{4});
    for (const auto &[drone, z] : lastHeight) {
        QVERIFY2(z < 0.1, qPrintable(QStringLiteral("drone %1 ended at %2 m").arg(drone).arg(z)));
        if (twice) // still in the air when the motors stopped: it was the landing that was cut
            QVERIFY2(heightAtStop[drone] > 0.1, qPrintable(QStringLiteral("drone %1 at %2 m at the stop").arg(drone).arg(heightAtStop[drone])));
    }
}

void TestCliFly::rejectsBadInput_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("expect");
    QTest::newRow("no mission") << QStringList{QStringLiteral("--simulate")} << QStringLiteral("--mission");
    QTest::newRow("no Motive server") << QStringList{QStringLiteral("--mission"), defaultMission()} << QStringLiteral("--server");
    QTest::newRow("both") << QStringList{QStringLiteral("--mission"), defaultMission(), QStringLiteral("--simulate"), QStringLiteral("--server"),
                                         QStringLiteral("127.0.0.1")}
                          << QStringLiteral("--simulate/--server");
    QTest::newRow("missing file") << QStringList{QStringLiteral("--simulate"), QStringLiteral("--mission"), QStringLiteral("/nonexistent/m.json")}
                                  << QStringLiteral("/nonexistent/m.json");
}

void TestCliFly::rejectsBadInput()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, expect);
    const CliResult r = runCli(QStringList{QStringLiteral("fly"), QStringLiteral("--db"), path(QStringLiteral("bad.sqlite"))} + arguments, {}, 30000);
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.trimmed().count(QLatin1Char('\n')), 0);
    QVERIFY2(r.err.contains(expect), qPrintable(r.err));
    QVERIFY(!QFile::exists(path(QStringLiteral("bad.sqlite")))); // nothing was recorded, nothing flew
}

QTEST_GUILESS_MAIN(TestCliFly)
#include "tst_cli_fly.moc"

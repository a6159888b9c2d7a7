// swarmstation-cli runs / metrics / export, run as a user would: the real binary through
// QProcess on a store written by the real RunStore (docs/architecture.md, Contracts: --help, --json, exit
// code 0 or non-zero with one line on stderr).

#include "CliProcess.h"
#include "RunStoreTestSupport.h"

#include "log/FormationMetrics.h"
#include "log/RunReader.h"
#include "log/RunStore.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>

using namespace swarm;
using namespace swarm::log;
using namespace swarm::log::test;

namespace {

constexpr int kTicks = 300; // 3 s at 100 Hz, 4 drones
constexpr int kDrones = 4;

/// The x of drone d at tick k: a value whose shortest decimal form has 17 digits.
double xOf(int d, int k) { return std::cos(0.001 * k + d) / 3.0; }

} // namespace

class TestCliData : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void runsListsTheRuns();
    void metricsJsonEqualsTheLibrary_data();
    void metricsJsonEqualsTheLibrary();
    void metricsReadable();
    void exportWritesOneCsvPerTable();
    void exportRefusesToOverwriteWithoutForce();
    void errors_data();
    void errors();
    void helpOnEverySubcommand_data();
    void helpOnEverySubcommand();

private:
    swarm::test::CliResult cli(const QStringList &arguments) const;
    QString path(const QString &name) const { return m_dir.filePath(name); }

    QTemporaryDir m_dir;
    QString m_db;
    qint64 m_run = 0, m_emptyRun = 0;
    QString m_startedAt;
};

swarm::test::CliResult TestCliData::cli(const QStringList &arguments) const
{
    return swarm::test::runCli(QStringLiteral(SWARM_CLI), arguments, path(QStringLiteral("xdg")), 60000);
}

void TestCliData::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_db = path(QStringLiteral("runs.db"));
    RunStore store;
    QVERIFY(store.open(m_db));
    const RunInfo info = makeRunInfo(QStringLiteral("cli-square"));
    m_startedAt = info.startedAt.toString(Qt::ISODateWithMs);
    auto run = store.startRun(info, makeDrones(kDrones));
    QVERIFY(run);
    m_run = run.value();
    for (int k = 0; k < kTicks; ++k) {
        for (int d = 0; d < kDrones; ++d) {
            SampleRecord s = makeSample(d, 0.01 * k);
            s.position[0] = xOf(d, k);
            s.referencePosition = s.position;
            s.referencePosition[0] += 0.012 * d; // drone d is 1.2 d cm from its slot
            s.flightState =
                k < 50 ? FlightState::TakingOff : (k < 250 ? FlightState::InFormation : FlightState::Landed);
            if (k == 100 && d == 2)
                s.velocity[1] = std::numeric_limits<double>::quiet_NaN(); // stored as NULL
            QVERIFY(store.record(s));
        }
        QVERIFY(store.record(TimingRecord{k, 0.01 * k, k == 0 ? 0.0 : 0.01 + 1e-5 * (k % 7), 0.002 + 1e-6 * k, 0.004,
                                          1e-4, k % 50 == 0 ? QStringLiteral("max_iter") : QStringLiteral("ok")}));
    }
    QVERIFY(store.record(EventRecord{0.5, std::nullopt, QStringLiteral("mission.phase"), QStringLiteral("go_to_formation")}));
    QVERIFY(store.record(EventRecord{1.25, 1, QStringLiteral("safety.geofence"), QStringLiteral("cf1 at 2.1 m, \"outside\"")}));
    const std::uint8_t setpoint[] = {0x30, 0x00, 0xff, 0x7f};
    QVERIFY(store.record(RadioPacketRecord::make(0.01, 0, PacketDirection::Up, setpoint, sizeof setpoint)));
    QVERIFY(store.record(TelemetryRecord{1, 0.1, std::numeric_limits<double>::quiet_NaN(), 100.0, -1}));
    QVERIFY(store.record(TelemetryRecord{1, 0.2, 4.05, 96.5, 3}));
    QVERIFY(store.finishRun());
    auto empty = store.startRun(makeRunInfo(QStringLiteral("empty")), makeDrones(2));
    QVERIFY(empty);
    m_emptyRun = empty.value();
    QVERIFY(store.finishRun(RunStatus::Aborted));
    store.close();
    QVERIFY(QFileInfo(QStringLiteral(SWARM_CLI)).isExecutable());
}

void TestCliData::runsListsTheRuns()
{
    const swarm::test::CliResult r =
        cli({QStringLiteral("runs"), QStringLiteral("--db"), m_db, QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    const QJsonObject json = QJsonDocument::fromJson(r.out.toUtf8()).object();
    const QJsonArray runs = json[QStringLiteral("runs")].toArray();
    QCOMPARE(runs.size(), 2);
    const QJsonObject first = runs.at(0).toObject();
    QCOMPARE(first[QStringLiteral("id")].toInteger(), m_run);
    QCOMPARE(first[QStringLiteral("mission_name")].toString(), QStringLiteral("cli-square"));
    QCOMPARE(first[QStringLiteral("started_at")].toString(), m_startedAt);
    QCOMPARE(first[QStringLiteral("status")].toString(), QStringLiteral("finished"));
    QCOMPARE(first[QStringLiteral("controller")].toString(), QStringLiteral("cgmres-mpc"));
    QCOMPARE(first[QStringLiteral("drone_count")].toInt(), kDrones);
    QCOMPARE(first[QStringLiteral("duration_s")].toDouble(), 0.01 * (kTicks - 1));
    QVERIFY(first[QStringLiteral("ended_at")].isString());
    const QJsonObject second = runs.at(1).toObject();
    QCOMPARE(second[QStringLiteral("id")].toInteger(), m_emptyRun);
    QCOMPARE(second[QStringLiteral("status")].toString(), QStringLiteral("aborted"));
    QCOMPARE(second[QStringLiteral("drone_count")].toInt(), 2);
    QVERIFY(second[QStringLiteral("duration_s")].isNull());

    // The table: a header and one line per run.
    const swarm::test::CliResult table = cli({QStringLiteral("runs"), QStringLiteral("--db"), m_db});
    QCOMPARE(table.exitCode, 0);
    const QStringList lines = table.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3);
    QVERIFY2(lines.at(0).contains(QStringLiteral("mission")) && lines.at(0).contains(QStringLiteral("duration")), qPrintable(lines.at(0)));
    QVERIFY2(lines.at(1).contains(QStringLiteral("cli-square")) && lines.at(1).contains(QStringLiteral("2.99 s"))
                 && lines.at(1).contains(QStringLiteral("2026-12-14 18:00:00")),
             qPrintable(lines.at(1)));
    QVERIFY2(lines.at(2).contains(QStringLiteral("aborted")), qPrintable(lines.at(2)));
}

void TestCliData::metricsJsonEqualsTheLibrary_data()
{
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<double>("threshold");
    QTest::addColumn<double>("window");

    QTest::newRow("defaults") << QStringList{} << 0.05 << 10.0;
    QTest::newRow("--threshold 0.03") << QStringList{QStringLiteral("--threshold"), QStringLiteral("0.03")} << 0.03 << 10.0;
    QTest::newRow("--threshold 0.005 --window 0.5")
        << QStringList{QStringLiteral("--threshold"), QStringLiteral("0.005"), QStringLiteral("--window"), QStringLiteral("0.5")}
        << 0.005 << 0.5;
}

void TestCliData::metricsJsonEqualsTheLibrary()
{
    QFETCH(QStringList, options);
    QFETCH(double, threshold);
    QFETCH(double, window);

    const swarm::test::CliResult r =
        cli(QStringList{QStringLiteral("metrics"), QStringLiteral("--db"), m_db, QStringLiteral("--run"),
                        QString::number(m_run), QStringLiteral("--json")}
            + options);
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    QJsonParseError parseError;
    const QJsonObject fromCli = QJsonDocument::fromJson(r.out.toUtf8(), &parseError).object();
    QCOMPARE(parseError.error, QJsonParseError::NoError);

    auto reader = RunReader::open(m_db);
    QVERIFY(reader);
    MetricsSettings settings;
    settings.formationThreshold = threshold;
    settings.deviationWindow = window;
    auto metrics = computeRunMetrics(reader.value(), m_run, settings);
    QVERIFY(metrics);
    // Every number, bit for bit (JSON numbers are written in their shortest exact form).
    QCOMPARE(fromCli, metrics.value().toJson());
    // And they are not trivial: cf3 is 3.6 cm off its slot, so 5 cm is reached at once, 3 cm never.
    QCOMPARE(fromCli[QStringLiteral("episodes")].toArray().size(), 1);
    QCOMPARE(fromCli[QStringLiteral("timing")][QStringLiteral("solver_not_ok")].toInt(), kTicks / 50);
    QCOMPARE(fromCli[QStringLiteral("safety_events")].toInt(), 1);
    const QJsonObject episode = fromCli[QStringLiteral("episodes")][0].toObject();
    QCOMPARE(episode[QStringLiteral("time_to_formation_s")].isNull(), threshold < 0.04);
    const QJsonObject drone1 = episode[QStringLiteral("drones")][1].toObject();
    QCOMPARE(drone1[QStringLiteral("max_deviation_m")].toDouble(), metrics.value().episodes[0].drones[1].maxDeviation);
    QVERIFY(std::abs(drone1[QStringLiteral("max_deviation_m")].toDouble() - 0.012) < 1e-12);
}

void TestCliData::metricsReadable()
{
    const swarm::test::CliResult r =
        cli({QStringLiteral("metrics"), QStringLiteral("--db"), m_db, QStringLiteral("--run"), QString::number(m_run)});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains(QStringLiteral("Formation episode 1: t = 0.50 s to 2.49 s")), qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("cli-square")), qPrintable(r.out));
    QVERIFY2(r.out.contains(QRegularExpression(QStringLiteral("cf1 +0.00 s +12.0 mm +12.0 mm +100.0 %"))), qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("Controller timing: 300 ticks, 6 with a solver status other than ok")), qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("Safety events: 1. All drones landed: yes.")), qPrintable(r.out));
}

void TestCliData::exportWritesOneCsvPerTable()
{
    const QString dir = path(QStringLiteral("export/nested"));
    const swarm::test::CliResult r =
        cli({QStringLiteral("export"), QStringLiteral("--db"), m_db, QStringLiteral("--run"), QString::number(m_run),
             QStringLiteral("--csv"), dir, QStringLiteral("--json")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    const QJsonArray files = QJsonDocument::fromJson(r.out.toUtf8()).object()[QStringLiteral("files")].toArray();
    QCOMPARE(files.size(), 8);

    const auto readLines = [&](const char *name) {
        QFile f(QDir(dir).filePath(QLatin1String(name)));
        if (!f.open(QIODevice::ReadOnly))
            return QStringList();
        return QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    };
    struct Expected
    {
        const char *file;
        qsizetype rows;
        const char *header;
    };
    const Expected expected[] = {
        {"runs.csv", 1,
         "id,started_at,mission_name,mission_json,controller,parameters_json,software_version,status,ended_at"},
        {"drones.csv", kDrones, "run_id,drone,name,uri,rigid_body_id"},
        {"samples.csv", kTicks * kDrones,
         "run_id,drone,t,x,y,z,vx,vy,vz,yaw,ref_x,ref_y,ref_z,ref_vx,ref_vy,ref_vz,cmd_roll_deg,cmd_pitch_deg,"
         "cmd_yaw_rate_dps,cmd_thrust,flight_state"},
        {"timing.csv", kTicks,
         "run_id,tick,t,loop_period_s,controller_s,latency_s,residual,status,share_messages,shares_lost"},
        {"events.csv", 2, "id,run_id,t,drone,kind,message"},
        {"radio_packets.csv", 1, "run_id,t,drone,direction,bytes"},
        {"telemetry.csv", 2, "run_id,drone,t,battery_v,link_quality_pct,supervisor_state,supervisor_known"},
        {"study_runs.csv", 0, "study_id,run_id,mission,controller,drones,seed,faults"}, // not a study's run
    };
    for (const Expected &e : expected) {
        const QStringList lines = readLines(e.file);
        QVERIFY2(!lines.isEmpty(), e.file);
        QCOMPARE(lines.constFirst(), QLatin1String(e.header));
        QCOMPARE(lines.size() - 1, e.rows);
        bool listed = false;
        for (const QJsonValue &f : files)
            listed = listed || (f[QStringLiteral("file")].toString() == QLatin1String(e.file) && f[QStringLiteral("rows")].toInteger() == e.rows);
        QVERIFY2(listed, e.file);
    }

    // A sample's x reads back to the very double stored; the NaN velocity is an empty field.
    const QStringList samples = readLines("samples.csv");
    const QStringList row = samples.at(1 + 100 * kDrones + 2).split(QLatin1Char(','));
    QCOMPARE(row.size(), 21);
    QCOMPARE(row.at(1), QStringLiteral("2"));
    QCOMPARE(row.at(2).toDouble(), 1.0);
    bool ok = false;
    const double x = row.at(3).toDouble(&ok);
    QVERIFY(ok);
    QVERIFY2(x == xOf(2, 100), qPrintable(row.at(3)));
    QVERIFY(row.at(7).isEmpty()); // vy
    QCOMPARE(row.at(20), QStringLiteral("4")); // formation's code in flight_states (docs/run-store.md)
    for (qsizetype i = 1; i < samples.size(); i += 97) {
        const QStringList cells = samples.at(i).split(QLatin1Char(','));
        const int k = static_cast<int>((i - 1) / kDrones), d = static_cast<int>((i - 1) % kDrones);
        QVERIFY2(cells.at(3).toDouble() == xOf(d, k), qPrintable(samples.at(i)));
    }

    // Quoting, hex bytes, NULL telemetry.
    QVERIFY2(readLines("events.csv").at(2).endsWith(QStringLiteral(",safety.geofence,\"cf1 at 2.1 m, \"\"outside\"\"\"")),
             qPrintable(readLines("events.csv").at(2)));
    QVERIFY2(readLines("radio_packets.csv").at(1).endsWith(QStringLiteral(",0.01,0,up,3000ff7f")),
             qPrintable(readLines("radio_packets.csv").at(1)));
    QCOMPARE(readLines("telemetry.csv").at(1), QStringLiteral("%1,1,0.1,,100,,").arg(m_run));
    QCOMPARE(readLines("telemetry.csv").at(2), QStringLiteral("%1,1,0.2,4.05,96.5,3,0").arg(m_run));
    QVERIFY(readLines("runs.csv").at(1).startsWith(QStringLiteral("%1,%2,cli-square,\"{\"\"formation\"\"").arg(m_run).arg(m_startedAt)));

    const QString readme = readLines("README.txt").join(QLatin1Char('\n'));
    QVERIFY(readme.contains(QStringLiteral("battery_v")));
    QVERIFY(readme.contains(QStringLiteral("loop_period_s")));
    QVERIFY(readme.contains(QStringLiteral("empty")));
}

void TestCliData::exportRefusesToOverwriteWithoutForce()
{
    const QString dir = path(QStringLiteral("again"));
    const QStringList args{QStringLiteral("export"), QStringLiteral("--db"), m_db, QStringLiteral("--run"),
                           QString::number(m_run), QStringLiteral("--csv"), dir};
    QCOMPARE(cli(args).exitCode, 0);
    QFile marker(QDir(dir).filePath(QStringLiteral("timing.csv")));
    const qint64 size = marker.size();

    const swarm::test::CliResult refused = cli(args);
    QVERIFY(refused.exitCode != 0);
    QCOMPARE(refused.err, QStringLiteral("swarmstation-cli: %1: exists; use --force to overwrite\n").arg(QDir(dir).filePath(QStringLiteral("runs.csv"))));
    QCOMPARE(marker.size(), size);

    const swarm::test::CliResult forced = cli(args + QStringList{QStringLiteral("--force")});
    QCOMPARE(forced.exitCode, 0);
    QVERIFY2(forced.out.contains(QStringLiteral("samples.csv")), qPrintable(forced.out));
}

void TestCliData::errors_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message"); // {db}, {dir} substituted; the whole stderr line
    QTest::addColumn<QString>("mustNotExist");

    const QString db = QStringLiteral("{db}");
    const QString missing = QStringLiteral("{dir}/missing.db");
    const QString noFile = QStringLiteral("{dir}/missing.db: no such run store file (give one with --db)");
    QTest::newRow("runs: missing file") << QStringList{QStringLiteral("runs"), QStringLiteral("--db"), missing} << noFile << missing;
    QTest::newRow("metrics: missing file")
        << QStringList{QStringLiteral("metrics"), QStringLiteral("--db"), missing, QStringLiteral("--run"), QStringLiteral("1")}
        << noFile << missing;
    QTest::newRow("export: missing file")
        << QStringList{QStringLiteral("export"), QStringLiteral("--db"), missing, QStringLiteral("--run"), QStringLiteral("1"),
                       QStringLiteral("--csv"), QStringLiteral("{dir}/out-missing")}
        << noFile << QStringLiteral("{dir}/out-missing");
    QTest::newRow("runs: default store missing")
        << QStringList{QStringLiteral("runs")}
        << QStringLiteral("{dir}/xdg/swarmstation/runs.db: no such run store file (give one with --db)")
        << QStringLiteral("{dir}/xdg/swarmstation/runs.db");
    QTest::newRow("runs: not a run store")
        << QStringList{QStringLiteral("runs"), QStringLiteral("--db"), QStringLiteral("{dir}/not-a-store.txt")}
        << QStringLiteral("{dir}/not-a-store.txt: *") << QString();
    QTest::newRow("metrics: unknown run")
        << QStringList{QStringLiteral("metrics"), QStringLiteral("--db"), db, QStringLiteral("--run"), QStringLiteral("7")}
        << QStringLiteral("{db}: no run 7 in this store") << QString();
    QTest::newRow("export: unknown run")
        << QStringList{QStringLiteral("export"), QStringLiteral("--db"), db, QStringLiteral("--run"), QStringLiteral("7"),
                       QStringLiteral("--csv"), QStringLiteral("{dir}/out-unknown")}
        << QStringLiteral("{db}: no run 7 in this store") << QStringLiteral("{dir}/out-unknown");
    QTest::newRow("metrics: non-numeric run id")
        << QStringList{QStringLiteral("metrics"), QStringLiteral("--db"), db, QStringLiteral("--run"), QStringLiteral("abc")}
        << QStringLiteral("--run: expected a run id (a whole number >= 1), got \"abc\"") << QString();
    QTest::newRow("export: negative run id")
        << QStringList{QStringLiteral("export"), QStringLiteral("--db"), db, QStringLiteral("--run"), QStringLiteral("-3"),
                       QStringLiteral("--csv"), QStringLiteral("{dir}/out-negative")}
        << QStringLiteral("--run: expected a run id (a whole number >= 1), got \"-3\"") << QStringLiteral("{dir}/out-negative");
    QTest::newRow("metrics: no --run") << QStringList{QStringLiteral("metrics"), QStringLiteral("--db"), db}
                                       << QStringLiteral("--run: missing; give a run id (see `swarmstation-cli runs`)")
                                       << QString();
    QTest::newRow("metrics: run without samples")
        << QStringList{QStringLiteral("metrics"), QStringLiteral("--db"), db, QStringLiteral("--run"), QStringLiteral("2")}
        << QStringLiteral("{db}: run 2 has no samples: nothing to compute metrics from") << QString();
    QTest::newRow("metrics: bad threshold")
        << QStringList{QStringLiteral("metrics"), QStringLiteral("--db"), db, QStringLiteral("--run"), QStringLiteral("1"),
                       QStringLiteral("--threshold"), QStringLiteral("-1")}
        << QStringLiteral("--threshold: expected a number in (0, 10] m, got \"-1\"") << QString();
    QTest::newRow("export: no --csv")
        << QStringList{QStringLiteral("export"), QStringLiteral("--db"), db, QStringLiteral("--run"), QStringLiteral("1")}
        << QStringLiteral("--csv: missing; give the directory to write to") << QString();
    QTest::newRow("export: directory cannot be created")
        << QStringList{QStringLiteral("export"), QStringLiteral("--db"), db, QStringLiteral("--run"), QStringLiteral("1"),
                       QStringLiteral("--csv"), QStringLiteral("{dir}/not-a-store.txt/out")}
        << QStringLiteral("{dir}/not-a-store.txt/out: cannot create the directory") << QString();
    QTest::newRow("runs: unknown option") << QStringList{QStringLiteral("runs"), QStringLiteral("--bogus")}
                                          << QStringLiteral("Unknown option 'bogus'.") << QString();
    QTest::newRow("runs: stray argument") << QStringList{QStringLiteral("runs"), QStringLiteral("--db"), db, QStringLiteral("extra")}
                                          << QStringLiteral("unexpected argument \"extra\"; try --help") << QString();
    QTest::newRow("metrics: --db without a value") << QStringList{QStringLiteral("metrics"), QStringLiteral("--db")}
                                                   << QStringLiteral("Missing value after '--db'.") << QString();
}

void TestCliData::errors()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    QFETCH(QString, mustNotExist);

    const auto substitute = [&](QString s) {
        return s.replace(QStringLiteral("{db}"), m_db).replace(QStringLiteral("{dir}"), m_dir.path());
    };
    {
        QFile notAStore(path(QStringLiteral("not-a-store.txt")));
        QVERIFY(notAStore.open(QIODevice::WriteOnly));
        notAStore.write("id,name\n1,cf0\n");
    }
    for (QString &a : arguments)
        a = substitute(a);
    const swarm::test::CliResult r = cli(arguments);
    QVERIFY2(r.exitCode > 0, qPrintable(QStringLiteral("exit %1, stdout %2").arg(r.exitCode).arg(r.out)));
    QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
    // One line: "swarmstation-cli: <reason>".
    QVERIFY2(r.err.endsWith(QLatin1Char('\n')) && r.err.count(QLatin1Char('\n')) == 1, qPrintable(r.err));
    const QString expected = QStringLiteral("swarmstation-cli: ") + substitute(message);
    if (expected.endsWith(QLatin1Char('*')))
        QVERIFY2(r.err.startsWith(expected.chopped(1)), qPrintable(r.err));
    else
        QCOMPARE(r.err.chopped(1), expected);
    if (!mustNotExist.isEmpty())
        QVERIFY2(!QFileInfo::exists(substitute(mustNotExist)), qPrintable(substitute(mustNotExist)));
}

void TestCliData::helpOnEverySubcommand_data()
{
    QTest::addColumn<QString>("command");
    QTest::addColumn<QStringList>("mentions");

    QTest::newRow("runs") << QStringLiteral("runs") << QStringList{QStringLiteral("--db"), QStringLiteral("--json"), QStringLiteral("runs.db")};
    QTest::newRow("metrics") << QStringLiteral("metrics")
                             << QStringList{QStringLiteral("--run"), QStringLiteral("--threshold"), QStringLiteral("--window"), QStringLiteral("--json")};
    QTest::newRow("export") << QStringLiteral("export")
                            << QStringList{QStringLiteral("--csv"), QStringLiteral("--force"), QStringLiteral("--run"), QStringLiteral("README.txt")};
}

void TestCliData::helpOnEverySubcommand()
{
    QFETCH(QString, command);
    QFETCH(QStringList, mentions);

    const swarm::test::CliResult r = cli({command, QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.startsWith(QStringLiteral("Usage: ") + QStringLiteral(SWARM_CLI) + QLatin1Char(' ') + command + QStringLiteral(" [options]")),
             qPrintable(r.out));
    for (const QString &m : mentions)
        QVERIFY2(r.out.contains(m), qPrintable(m));
    // The top-level usage lists the command.
    QVERIFY(cli({QStringLiteral("--help")}).out.contains(command));
}

QTEST_GUILESS_MAIN(TestCliData)
#include "tst_cli_data.moc"

// swarmstation-cli study run as a user would (the real binary through QProcess): a small study's
// runs judged on what the store holds (the study_runs tags, each run's drones, their recorded
// heights), and bad options refused with a message naming the option (docs/study.md).

#include "CliProcess.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <sqlite3.h>

#include <map>
#include <memory>
#include <set>
#include <tuple>

namespace {

QString missionFile(const QString &name)
{
    return QDir(QStringLiteral(SWARM_RESOURCE_DIR)).filePath(QStringLiteral("missions/") + name);
}

/// One row per (controller, drones): the run tagged with that cell, and what its samples show.
struct StoredCell
{
    qint64 runId = 0;
    QString status;
    int dronesSampled = 0;    ///< distinct drones with samples
    double highest = 0.0;     ///< m, the highest recorded z
    double lastHighest = 0.0; ///< m, the highest z of each drone's last sample
};

using Sqlite = std::unique_ptr<sqlite3, decltype(&sqlite3_close)>;

double scalar(sqlite3 *db, const QString &sql, qint64 run)
{
    sqlite3_stmt *st = nullptr;
    if (sqlite3_prepare_v2(db, sql.toUtf8().constData(), -1, &st, nullptr) != SQLITE_OK)
        return -1.0;
    sqlite3_bind_int64(st, 1, run);
    const double value = sqlite3_step(st) == SQLITE_ROW ? sqlite3_column_double(st, 0) : -1.0;
    sqlite3_finalize(st);
    return value;
}

} // namespace

class TestCliStudy : public QObject
{
    Q_OBJECT

private slots:
    void studyRecordsEveryCellAsATaggedRun();
    void badOptionsNameTheOption_data();
    void badOptionsNameTheOption();

private:
    swarm::test::CliResult cli(const QStringList &arguments) const;
    QTemporaryDir m_dir;
};

swarm::test::CliResult TestCliStudy::cli(const QStringList &arguments) const
{
    return swarm::test::runCli(QStringLiteral(SWARM_CLI), arguments, m_dir.filePath(QStringLiteral("xdg")));
}

void TestCliStudy::studyRecordsEveryCellAsATaggedRun()
{
    QVERIFY(m_dir.isValid());
    const QString db = m_dir.filePath(QStringLiteral("study.db"));
    const QString report = m_dir.filePath(QStringLiteral("study.html"));
    // 2 controllers x 1 mission x 2 sizes x 1 seed, and a size the diamond does not admit.
    const swarm::test::CliResult r =
        cli({QStringLiteral("study"), QStringLiteral("--missions"),
             missionFile(QStringLiteral("study-line-to-diamond.json")), QStringLiteral("--controllers"),
             QStringLiteral("centralized_mpc,hover_pid"), QStringLiteral("--drones"), QStringLiteral("4,9,10"),
             QStringLiteral("--seeds"), QStringLiteral("1"), QStringLiteral("--db"), db, QStringLiteral("--threads"),
             QStringLiteral("2"), QStringLiteral("--out"), report, QStringLiteral("--json")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.out));
    const QJsonObject json = QJsonDocument::fromJson(r.out.toUtf8()).object();
    const qint64 studyId = static_cast<qint64>(json.value(QStringLiteral("study")).toDouble());
    QVERIFY(studyId > 0);
    const QJsonArray cells = json.value(QStringLiteral("cells")).toArray();
    QCOMPARE(cells.size(), 6);
    int skipped = 0;
    for (const QJsonValue &c : cells) {
        const QJsonObject cell = c.toObject();
        if (cell.value(QStringLiteral("drones")).toInt() == 10) {
            ++skipped;
            QCOMPARE(cell.value(QStringLiteral("status")).toString(), QStringLiteral("skipped"));
            QVERIFY2(cell.value(QStringLiteral("reason")).toString().contains(QStringLiteral("diamond")),
                     qPrintable(cell.value(QStringLiteral("reason")).toString()));
        }
    }
    QCOMPARE(skipped, 2);

    // The store: one tagged run per flown cell, each with the cell's drones, flown and landed.
    sqlite3 *raw = nullptr;
    QCOMPARE(sqlite3_open_v2(db.toUtf8().constData(), &raw, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    const Sqlite handle(raw, &sqlite3_close);
    sqlite3_stmt *st = nullptr;
    QCOMPARE(sqlite3_prepare_v2(raw,
                                "SELECT s.run_id, s.controller, s.drones, s.seed, s.faults, r.status FROM study_runs s "
                                "JOIN runs r ON r.id = s.run_id "
                                "WHERE s.study_id = ?1",
                                -1, &st, nullptr),
             SQLITE_OK);
    sqlite3_bind_int64(st, 1, studyId);
    std::map<std::tuple<QString, int>, StoredCell> stored;
    while (sqlite3_step(st) == SQLITE_ROW) {
        StoredCell cell;
        cell.runId = sqlite3_column_int64(st, 0);
        const QString controller = QString::fromUtf8(reinterpret_cast<const char *>(sqlite3_column_text(st, 1)));
        const int drones = sqlite3_column_int(st, 2);
        QCOMPARE(sqlite3_column_int(st, 3), 1);
        QCOMPARE(sqlite3_column_int(st, 4), 0);
        cell.status = QString::fromUtf8(reinterpret_cast<const char *>(sqlite3_column_text(st, 5)));
        stored[{controller, drones}] = cell;
    }
    sqlite3_finalize(st);
    const std::set<std::tuple<QString, int>> expected{{QStringLiteral("centralized_mpc"), 4},
                                                      {QStringLiteral("centralized_mpc"), 9},
                                                      {QStringLiteral("hover_pid"), 4},
                                                      {QStringLiteral("hover_pid"), 9}};
    std::set<std::tuple<QString, int>> found;
    for (const auto &[key, cell] : stored)
        found.insert(key);
    QCOMPARE(found, expected);
    for (auto &[key, cell] : stored) {
        const QString what = QStringLiteral("%1 with %2 drones").arg(std::get<0>(key)).arg(std::get<1>(key));
        QVERIFY2(cell.status == QStringLiteral("finished"), qPrintable(what + QStringLiteral(": ") + cell.status));
        QCOMPARE(static_cast<int>(scalar(
                     raw, QStringLiteral("SELECT COUNT(DISTINCT drone) FROM samples WHERE run_id = ?1"), cell.runId)),
                 std::get<1>(key));
        // Flown: every drone went up to about the mission's 1 m; landed: each ends on the floor.
        const double lowestPeak =
            scalar(raw,
                   QStringLiteral(
                       "SELECT MIN(peak) FROM (SELECT MAX(z) AS peak FROM samples WHERE run_id = ?1 GROUP BY drone)"),
                   cell.runId);
        QVERIFY2(lowestPeak > 0.8, qPrintable(what + QStringLiteral(": a drone peaked at %1 m").arg(lowestPeak)));
        const double highestEnd = scalar(raw,
                                         QStringLiteral("SELECT MAX(s.z) FROM samples s JOIN (SELECT drone, MAX(t) AS "
                                                        "t FROM samples WHERE run_id = ?1 GROUP BY drone) l "
                                                        "ON s.drone = l.drone AND s.t = l.t WHERE s.run_id = ?1"),
                                         cell.runId);
        QVERIFY2(highestEnd >= 0.0 && highestEnd < 0.1,
                 qPrintable(what + QStringLiteral(": a drone ended at %1 m").arg(highestEnd)));
        // The cell's controller flew it: the MPC leaves its solver's non-zero residual on its ticks, the PID none.
        const double solved =
            scalar(raw, QStringLiteral("SELECT COUNT(*) FROM timing WHERE run_id = ?1 AND residual > 0"), cell.runId);
        if (std::get<0>(key) == QStringLiteral("centralized_mpc"))
            QVERIFY2(solved > 100, qPrintable(what + QStringLiteral(": %1 ticks with a residual").arg(solved)));
        else
            QVERIFY2(solved == 0, qPrintable(what + QStringLiteral(": %1 ticks with a residual").arg(solved)));
    }

    // The report's table of the mission: one row per flown (controller, drones), seeds 1, formed.
    QFile file(report);
    QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(report));
    const QString html = QString::fromUtf8(file.readAll());
    const qsizetype start = html.indexOf(QStringLiteral("<h2 id=\"mission-"));
    QVERIFY2(start >= 0 && html.indexOf(QStringLiteral("study-line-to-diamond"), start) > start, "no mission section");
    const qsizetype tableStart = html.indexOf(QStringLiteral("<table"), start);
    const QString table = html.mid(tableStart, html.indexOf(QStringLiteral("</table>"), tableStart) - tableStart);
    QStringList rows = table.split(QStringLiteral("<tr"), Qt::SkipEmptyParts).mid(2); // the opening, the header
    std::set<std::tuple<QString, int>> reported;
    for (const QString &row : rows) {
        for (const auto &[controller, drones] : expected) {
            if (row.contains(
                    QStringLiteral("<td>%1</td><td>%2</td><td>1</td><td>1 of 1</td>").arg(controller).arg(drones)))
                reported.insert({controller, drones});
        }
    }
    QCOMPARE(rows.size(), 4);
    QCOMPARE(reported, expected);
}

void TestCliStudy::badOptionsNameTheOption_data()
{
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("named");
    const QString mission = missionFile(QStringLiteral("study-line-to-diamond.json"));
    const QStringList good{QStringLiteral("--missions"),    mission,
                           QStringLiteral("--controllers"), QStringLiteral("hover_pid"),
                           QStringLiteral("--drones"),      QStringLiteral("4"),
                           QStringLiteral("--seeds"),       QStringLiteral("1")};
    const auto with = [&](const QString &option, const QString &value) {
        QStringList o = good;
        o[o.indexOf(option) + 1] = value;
        return o;
    };
    QTest::newRow("drone count 0") << with(QStringLiteral("--drones"), QStringLiteral("4,0"))
                                   << QStringLiteral("--drones");
    QTest::newRow("drone count not a number")
        << with(QStringLiteral("--drones"), QStringLiteral("four")) << QStringLiteral("--drones");
    QTest::newRow("drone count 65") << with(QStringLiteral("--drones"), QStringLiteral("65"))
                                    << QStringLiteral("--drones");
    QTest::newRow("unknown controller") << with(QStringLiteral("--controllers"), QStringLiteral("hover_pid,warp"))
                                        << QStringLiteral("--controllers");
    QTest::newRow("seeds 0") << with(QStringLiteral("--seeds"), QStringLiteral("0")) << QStringLiteral("--seeds");
    QTest::newRow("missing mission file")
        << with(QStringLiteral("--missions"), QStringLiteral("/nonexistent/m.json")) << QStringLiteral("--missions");
    QTest::newRow("no seeds") << good.mid(0, 6) << QStringLiteral("--seeds");
    QTest::newRow("report of an unknown format")
        << (good + QStringList{QStringLiteral("--out"), QStringLiteral("report.txt")}) << QStringLiteral("--out");
    QTest::newRow("threads 0") << (good + QStringList{QStringLiteral("--threads"), QStringLiteral("0")})
                               << QStringLiteral("--threads");
}

void TestCliStudy::badOptionsNameTheOption()
{
    QFETCH(QStringList, options);
    QFETCH(QString, named);
    QVERIFY(m_dir.isValid());
    const QString db =
        m_dir.filePath(QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('-'))
                       + QStringLiteral(".db"));
    const swarm::test::CliResult r =
        cli(QStringList{QStringLiteral("study")} + options + QStringList{QStringLiteral("--db"), db});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.startsWith(QStringLiteral("swarmstation-cli: ") + named), qPrintable(r.err));
    QCOMPARE(r.err.count(QLatin1Char('\n')), 1);
    QVERIFY2(!QFile::exists(db), "nothing may run or be recorded on bad input");
}

QTEST_GUILESS_MAIN(TestCliStudy)
#include "tst_cli_study.moc"

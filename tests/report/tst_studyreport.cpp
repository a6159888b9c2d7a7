// The study report (ui/report/StudyReport.h, docs/reports.md "Study reports"): a small study of
// synthetic runs written through the real RunStore and StudyStore, rendered to HTML offscreen;
// judged by the table rows and figures in the file written.

#include "SyntheticRun.h"

#include "log/StudyStore.h"
#include "report/StudyReport.h"

#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

using namespace swarm;

namespace {

int count(const QString &text, const QString &what)
{
    return static_cast<int>(text.count(what));
}

/// The HTML of the section with this anchor, up to the next section.
QString section(const QString &html, const QString &anchor)
{
    const qsizetype start = html.indexOf(QStringLiteral("<h2 id=\"%1\"").arg(anchor));
    if (start < 0)
        return {};
    const qsizetype end = html.indexOf(QStringLiteral("<h2 "), start + 1);
    return html.mid(start, end < 0 ? -1 : end - start);
}

/// The rows of the first table in `html`, the header row left out.
QStringList tableRows(const QString &html)
{
    const qsizetype start = html.indexOf(QStringLiteral("<table"));
    const qsizetype end = html.indexOf(QStringLiteral("</table>"), start);
    if (start < 0 || end < 0)
        return {};
    QStringList rows = html.mid(start, end - start).split(QStringLiteral("<tr"), Qt::SkipEmptyParts);
    rows.removeFirst(); // the <table ...> opening
    rows.removeFirst(); // the header
    return rows;
}

} // namespace

class TestStudyReport : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void tablePerMissionAndTheFigures();
    void unknownStudyIsNamed();

private:
    QTemporaryDir m_dir;
    QString m_db;
    qint64 m_study = 0;
    qint64 m_empty = 0;
    std::vector<qint64> m_runs;
};

void TestStudyReport::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_db = m_dir.filePath(QStringLiteral("study.db"));
    log::RunStore store;
    QVERIFY(store.open(m_db));
    struct Planned
    {
        const char *mission, *controller;
        int drones;
        unsigned seed;
    };
    const Planned planned[] = {
        {"square", "centralized_mpc", 4, 1},   {"square", "centralized_mpc", 4, 2},
        {"square", "decentralized_mpc", 4, 1}, {"square", "decentralized_mpc", 2, 1},
        {"line", "consensus", 3, 1},
    };
    for (const Planned &p : planned) {
        report::test::SyntheticRunOptions o;
        o.mission = QLatin1String(p.mission);
        o.drones = p.drones;
        o.duration = 12.0;
        o.radio = false;
        o.telemetry = false;
        o.seed = p.seed;
        const qint64 run = report::test::writeSyntheticRun(store, o);
        QVERIFY(run > 0);
        m_runs.push_back(run);
    }
    auto aborted =
        store.startRun(log::RunInfo{{}, QStringLiteral("square"), {}, {}, {}, {}}, report::test::syntheticDrones(4));
    QVERIFY(aborted);
    m_empty = aborted.value();
    QVERIFY(store.finishRun(log::RunStatus::Aborted));
    store.close();

    auto studies = log::StudyStore::open(m_db);
    QVERIFY(studies);
    m_study = studies.value()
                  .createStudy(QStringLiteral("report test"), QStringLiteral("swarmstation-cli study --seeds 2"))
                  .value();
    for (std::size_t i = 0; i < std::size(planned); ++i) {
        const Planned &p = planned[i];
        QVERIFY(studies.value().addRun(
            m_study, m_runs[i], {QLatin1String(p.mission), QLatin1String(p.controller), p.drones, p.seed, false}));
    }
    QVERIFY(
        studies.value().addRun(m_study, m_empty, {QStringLiteral("square"), QStringLiteral("consensus"), 4, 1, true}));
    QVERIFY(studies.value().finishStudy(m_study, false));
}

void TestStudyReport::tablePerMissionAndTheFigures()
{
    const QString out = m_dir.filePath(QStringLiteral("study.html"));
    auto written = report::writeStudyReport(m_db, m_study, out);
    QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
    QFile file(written.value());
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QString html = QString::fromUtf8(file.readAll());

    QVERIFY(html.contains(QStringLiteral("Study %1: report test").arg(m_study)));
    // The run without samples is named, with the reason.
    const QString overview = section(html, QStringLiteral("study"));
    QVERIFY2(overview.contains(QStringLiteral("run %1 has no samples").arg(m_empty)), qPrintable(overview));

    // square: centralized 4 drones (2 seeds), decentralized 2 and 4 drones; line: consensus.
    const QStringList square = tableRows(section(html, QStringLiteral("mission-2")));
    QCOMPARE(square.size(), 3);
    QVERIFY2(square[0].contains(QStringLiteral("<td>centralized_mpc</td><td>4</td><td>2</td><td>2 of 2</td>")),
             qPrintable(square[0]));
    QVERIFY2(square[1].contains(QStringLiteral("<td>decentralized_mpc</td><td>2</td><td>1</td>")),
             qPrintable(square[1]));
    QVERIFY2(square[2].contains(QStringLiteral("<td>decentralized_mpc</td><td>4</td><td>1</td>")),
             qPrintable(square[2]));
    QVERIFY(square[0].contains(QStringLiteral(" ± ")));
    const QStringList line = tableRows(section(html, QStringLiteral("mission-3")));
    QCOMPARE(line.size(), 1);
    QVERIFY2(line[0].contains(QStringLiteral("<td>consensus</td><td>3</td><td>1</td>")), qPrintable(line[0]));
    QVERIFY(!section(html, QStringLiteral("mission-2"))
                 .contains(QStringLiteral("Faults"))); // no cell with faults has metrics

    // One deviation figure per mission (one run per controller in it), the scaling and the distances.
    QCOMPARE(count(html, QStringLiteral("<img src=\"data:image/png;base64,")), 4);
    const QString deviation = section(html, QStringLiteral("mission-2"));
    QCOMPARE(count(deviation, QStringLiteral("<img ")), 1);
    QVERIFY2(deviation.contains(QStringLiteral("centralized_mpc (run %1, 4 drones, seed 1)").arg(m_runs[0])),
             qPrintable(deviation));
    QVERIFY(deviation.contains(QStringLiteral("decentralized_mpc (run %1, 4 drones, seed 1)").arg(m_runs[2])));
    QCOMPARE(count(section(html, QStringLiteral("compute-scaling")), QStringLiteral("<img ")), 1);
    QVERIFY(section(html, QStringLiteral("compute-scaling")).contains(QStringLiteral("log-log")));
    QCOMPARE(count(section(html, QStringLiteral("min-distance")), QStringLiteral("<img ")), 1);
}

void TestStudyReport::unknownStudyIsNamed()
{
    const QString out = m_dir.filePath(QStringLiteral("none.html"));
    auto written = report::writeStudyReport(m_db, m_study + 7, out);
    QVERIFY(!written);
    QCOMPARE(written.error().where, m_db);
    QVERIFY2(written.error().what.contains(QStringLiteral("no study %1").arg(m_study + 7)),
             qPrintable(written.error().toString()));
    QVERIFY(!QFile::exists(out));
    auto badExtension = report::writeStudyReport(m_db, m_study, m_dir.filePath(QStringLiteral("study.txt")));
    QVERIFY(!badExtension);
    QVERIFY(badExtension.error().what.contains(QStringLiteral(".txt")));
}

QTEST_MAIN(TestStudyReport)
#include "tst_studyreport.moc"

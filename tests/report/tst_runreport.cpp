// Run reports end to end: synthetic runs written through the real RunStore, rendered to HTML
// and PDF offscreen; sections, figures, pages, comparison, partial runs and the errors.

#include "SyntheticRun.h"

#include "log/RunStore.h"
#include "report/RadioDelay.h"
#include "report/Report.h"
#include "report/RunParameters.h"

#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace swarm;
using namespace swarm::report;
using namespace swarm::report::test;

namespace {

const QStringList kRunHeadings = {
    QStringLiteral("1. Summary"),
    QStringLiteral("2. Radio delay estimation (§6.3)"),
    QStringLiteral("3. Motion capture characterisation (§6.4)"),
    QStringLiteral("4. Yaw control (§6.5)"),
    QStringLiteral("5. Position control (§6.6)"),
    QStringLiteral("6. Controlled trajectory (§6.7)"),
    QStringLiteral("7. Formation deviation (§6.2)"),
    QStringLiteral("8. Speed reference (§6.8, §6.9)"),
    QStringLiteral("9. Control-loop timing (§6.10)"),
    QStringLiteral("10. Flight states, battery, link and events"),
};

/// Figures of a run with every table: radio 1, mocap 1, yaw 1, position 3, trajectory 2,
/// deviation 1, timing 3 (two histograms, one series), telemetry 1, flight states 1.
constexpr int kFullRunFigures = 14;
/// Comparison: deviation 1, speed reference 1 (the two runs differ), timing 3.
constexpr int kComparisonFigures = 5;

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

int count(const QByteArray &text, const QByteArray &what)
{
    int n = 0;
    for (qsizetype at = text.indexOf(what); at >= 0; at = text.indexOf(what, at + what.size()))
        ++n;
    return n;
}

/// "/Type /Page" objects, not the "/Type /Pages" tree node.
int pdfPages(const QByteArray &pdf)
{
    return static_cast<int>(QString::fromLatin1(pdf).count(QRegularExpression(QStringLiteral("/Type\\s*/Page(?!s)"))));
}

} // namespace

class TestRunReport : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void htmlHasEverySectionAndFigure();
    void pdfHasPages();
    void comparisonShowsBothRuns();
    void abortedRunWithoutTimingRenders();
    void emptyRunRenders();
    void errorsNameTheProblem_data();
    void errorsNameTheProblem();
    void parametersAreReadDefensively_data();
    void parametersAreReadDefensively();
    void radioDelayPairsEachUpWithTheNextDown();

private:
    QString file(const QString &name) const { return m_dir.filePath(name); }
    /// Also keeps a copy in $SWARM_REPORT_EXAMPLE_DIR, to look at.
    void keep(const QString &path) const;

    QTemporaryDir m_dir;
    QString m_db;
    qint64 m_full = 0, m_fast = 0, m_aborted = 0, m_empty = 0;
};

void TestRunReport::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_db = file(QStringLiteral("runs.db"));
    log::RunStore store;
    QVERIFY2(store.open(m_db), qPrintable(store.lastError() ? store.lastError()->toString() : QString()));

    m_full = writeSyntheticRun(store, {});
    QVERIFY(m_full > 0);

    SyntheticRunOptions fast;
    fast.mission = QStringLiteral("square-figure-eight-vref");
    fast.parametersJson = QStringLiteral(R"({"mpc":{"collision_radius_m":"0.3","speed_reference":"with"},"control_period_s":0.01})");
    fast.trackingLag = 0.05;
    fast.seed = 11;
    m_fast = writeSyntheticRun(store, fast);
    QVERIFY(m_fast > 0);

    SyntheticRunOptions aborted;
    aborted.mission = QStringLiteral("aborted-hover");
    aborted.stopAt = 6.5;
    aborted.timing = aborted.radio = aborted.telemetry = aborted.events = false;
    aborted.status = log::RunStatus::Aborted;
    aborted.parametersJson = QStringLiteral("{not json");
    m_aborted = writeSyntheticRun(store, aborted);
    QVERIFY(m_aborted > 0);

    auto empty = store.startRun(log::RunInfo{{}, QStringLiteral("nothing"), {}, {}, {}, {}}, syntheticDrones(2));
    QVERIFY(empty);
    m_empty = empty.value();
    QVERIFY(store.finishRun(log::RunStatus::Aborted));
    store.close();
    QCOMPARE(store.stats().dropped, quint64{0});
}

void TestRunReport::keep(const QString &path) const
{
    const QString dir = qEnvironmentVariable("SWARM_REPORT_EXAMPLE_DIR");
    if (dir.isEmpty())
        return;
    const QString target = dir + QLatin1Char('/') + QFileInfo(path).fileName();
    QFile::remove(target);
    QFile::copy(path, target);
}

void TestRunReport::htmlHasEverySectionAndFigure()
{
    const QString out = file(QStringLiteral("run.html"));
    auto written = writeReport(m_db, m_full, {}, out);
    QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
    QCOMPARE(written.value(), QFileInfo(out).absoluteFilePath());
    keep(out);

    const QByteArray html = readAll(out);
    QVERIFY2(html.size() > 300'000, qPrintable(QString::number(html.size())));
    QVERIFY(html.startsWith("<!DOCTYPE html>"));
    for (const QString &heading : kRunHeadings)
        QVERIFY2(html.contains(heading.toHtmlEscaped().toUtf8()), qPrintable(heading));
    QCOMPARE(count(html, "<img src=\"data:image/png;base64,"), kFullRunFigures);
    QCOMPARE(count(html, "<img "), kFullRunFigures); // self-contained: no other image
    QCOMPARE(count(html, "<p class=\"caption\"><b>Figure "), kFullRunFigures);
    // Every table is there, so nothing is "not available".
    QVERIFY(!html.contains("not available"));
    // Metrics with marks: one episode; R_r found in the nested object.
    QVERIFY(html.contains("✓ pass"));
    QVERIFY(html.contains("mpc.collisionRadius"));
    QVERIFY(html.contains("without speed reference (§6.8)"));
    QVERIFY(html.contains("safety.geofence"));
}

void TestRunReport::pdfHasPages()
{
    const QString out = file(QStringLiteral("run.pdf"));
    auto written = writeReport(m_db, m_full, {}, out);
    QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
    keep(out);
    const QByteArray pdf = readAll(out);
    QVERIFY(pdf.startsWith("%PDF"));
    QVERIFY2(pdf.size() > 200'000, qPrintable(QString::number(pdf.size())));
    // A page break before every section after the first: at least one page per section.
    const int pages = pdfPages(pdf);
    QVERIFY2(pages > 1, qPrintable(QString::number(pages)));
    QVERIFY2(pages >= kRunHeadings.size(), qPrintable(QString::number(pages)));
}

void TestRunReport::comparisonShowsBothRuns()
{
    for (const QString &name : {QStringLiteral("compare.html"), QStringLiteral("compare.pdf")}) {
        const QString out = file(name);
        auto written = writeReport(m_db, m_full, {m_fast}, out);
        QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
        keep(out);
        const QByteArray bytes = readAll(out);
        if (name.endsWith(QStringLiteral(".pdf"))) {
            QVERIFY(bytes.startsWith("%PDF"));
            QVERIFY(pdfPages(bytes) >= 4);
            continue;
        }
        QVERIFY(bytes.contains(QStringLiteral("Comparison of runs %1, %2").arg(m_full).arg(m_fast).toUtf8()));
        // Legends and table columns name each run with its mission.
        QVERIFY(bytes.contains(QStringLiteral("run %1").arg(m_full).toUtf8()));
        QVERIFY(bytes.contains(QStringLiteral("run %1").arg(m_fast).toUtf8()));
        QVERIFY(bytes.contains("square-figure-eight-vref"));
        QVERIFY(bytes.contains("with speed reference (§6.9)"));
        QVERIFY(bytes.contains("without speed reference (§6.8)"));
        for (const char *heading : {"1. Runs compared", "2. Formation deviation", "3. Speed reference (§6.8, §6.9)",
                                    "4. Control-loop timing (§6.10)"})
            QVERIFY2(bytes.contains(heading), heading);
        QCOMPARE(count(bytes, "<img src=\"data:image/png;base64,"), kComparisonFigures);
    }
}

void TestRunReport::abortedRunWithoutTimingRenders()
{
    const QString html = file(QStringLiteral("aborted.html"));
    auto written = writeReport(m_db, m_aborted, {}, html);
    QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
    keep(html);
    const QByteArray text = readAll(html);
    for (const QString &heading : kRunHeadings)
        QVERIFY2(text.contains(heading.toHtmlEscaped().toUtf8()), qPrintable(heading));
    QVERIFY(text.contains("This run was aborted"));
    QVERIFY(text.contains("not available in this run: the timing table has no rows for this run"));
    QVERIFY(text.contains("not available in this run: the radio_packets table has no rows"));
    QVERIFY(text.contains("not available in this run: the telemetry table has no rows"));
    QVERIFY(text.contains("not available in this run: parameters_json is not JSON"));
    // Still plotted: what was recorded (yaw, 3 position axes, 2 trajectory views, deviation,
    // flight states).
    QCOMPARE(count(text, "<img "), 8);

    const QString pdf = file(QStringLiteral("aborted.pdf"));
    written = writeReport(m_db, m_aborted, {}, pdf);
    QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
    const QByteArray bytes = readAll(pdf);
    QVERIFY(bytes.startsWith("%PDF"));
    QVERIFY(pdfPages(bytes) > 1);
}

void TestRunReport::emptyRunRenders()
{
    const QString out = file(QStringLiteral("empty.html"));
    auto written = writeReport(m_db, m_empty, {}, out);
    QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
    const QByteArray text = readAll(out);
    for (const QString &heading : kRunHeadings)
        QVERIFY2(text.contains(heading.toHtmlEscaped().toUtf8()), qPrintable(heading));
    QCOMPARE(count(text, "<img "), 0);
    QVERIFY(text.contains("not available in this run: the metrics could not be computed"));
    QVERIFY(text.contains("not available in this run: the samples table has no rows for this run"));

    // A comparison with an empty run still renders the other one.
    written = writeReport(m_db, m_full, {m_empty}, file(QStringLiteral("compare-empty.html")));
    QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
}

void TestRunReport::errorsNameTheProblem_data()
{
    QTest::addColumn<QString>("db");
    QTest::addColumn<qint64>("run");
    QTest::addColumn<QString>("out");
    QTest::addColumn<QStringList>("expected"); // substrings of the error
    const QString db = m_dir.filePath(QStringLiteral("runs.db"));
    QTest::newRow("unknown run") << db << qint64{999} << file(QStringLiteral("x.html"))
                                 << QStringList{db, QStringLiteral("run 999"), QStringLiteral("no such run")};
    QTest::newRow("unknown compare run") << QString() << qint64{-1} << file(QStringLiteral("y.html"))
                                         << QStringList{QStringLiteral("run 4242"), QStringLiteral("no such run")};
    QTest::newRow("bad extension") << db << qint64{1} << file(QStringLiteral("report.docx"))
                                   << QStringList{QStringLiteral("report.docx"), QStringLiteral("\".docx\""),
                                                  QStringLiteral(".html, .htm or .pdf")};
    QTest::newRow("no extension") << db << qint64{1} << file(QStringLiteral("report"))
                                  << QStringList{QStringLiteral("no file extension")};
    QTest::newRow("unwritable html") << db << qint64{1} << QStringLiteral("/nonexistent-dir/report.html")
                                     << QStringList{QStringLiteral("/nonexistent-dir/report.html"), QStringLiteral("cannot write")};
    QTest::newRow("unwritable pdf") << db << qint64{1} << QStringLiteral("/nonexistent-dir/report.pdf")
                                    << QStringList{QStringLiteral("/nonexistent-dir/report.pdf"), QStringLiteral("cannot write")};
    QTest::newRow("missing store") << file(QStringLiteral("missing.db")) << qint64{1} << file(QStringLiteral("z.pdf"))
                                   << QStringList{QStringLiteral("missing.db"), QStringLiteral("no such run store file")};
}

void TestRunReport::errorsNameTheProblem()
{
    QFETCH(QString, db);
    QFETCH(qint64, run);
    QFETCH(QString, out);
    QFETCH(QStringList, expected);
    std::vector<qint64> compare;
    if (run < 0) { // the compared run is the unknown one
        db = m_db;
        run = m_full;
        compare = {4242};
    }
    auto written = writeReport(db, run, compare, out);
    QVERIFY(!written);
    const QString error = written.error().toString();
    for (const QString &part : expected)
        QVERIFY2(error.contains(part), qPrintable(error));
    QVERIFY(!QFileInfo::exists(out));
}

void TestRunReport::parametersAreReadDefensively_data()
{
    QTest::addColumn<QString>("json");
    QTest::addColumn<double>("radius");   // NaN: not found
    QTest::addColumn<int>("speed");       // -1 unknown, 0 without, 1 with
    QTest::addColumn<double>("period");   // NaN: not found
    const double none = std::nan("");
    QTest::newRow("top level") << QStringLiteral(R"({"R_r":0.25,"speedReference":true,"control_period_s":0.02})") << 0.25 << 1 << 0.02;
    QTest::newRow("nested, strings") << QStringLiteral(R"({"mpc":{"Collision-Radius":"0.4","speed_reference":"off"}})") << 0.4 << 0 << none;
    QTest::newRow("rate instead of period") << QStringLiteral(R"({"engine":{"control_rate_hz":50}})") << none << -1 << 0.02;
    QTest::newRow("wrong types ignored") << QStringLiteral(R"({"collision_radius":"far","speed_reference":[1],"period_s":-1})") << none << -1 << none;
    QTest::newRow("out of range ignored") << QStringLiteral(R"({"collision_radius_m":50,"loop_period_s":3})") << none << -1 << none;
    QTest::newRow("not json") << QStringLiteral("{broken") << none << -1 << none;
    QTest::newRow("array") << QStringLiteral("[1,2]") << none << -1 << none;
    QTest::newRow("empty") << QString() << none << -1 << none;
}

void TestRunReport::parametersAreReadDefensively()
{
    QFETCH(QString, json);
    QFETCH(double, radius);
    QFETCH(int, speed);
    QFETCH(double, period);
    const RunParameters p = RunParameters::parse(json);
    QCOMPARE(p.collisionRadius.has_value(), !std::isnan(radius));
    if (p.collisionRadius)
        QCOMPARE(p.collisionRadius->value, radius);
    QCOMPARE(p.speedReference ? int(p.speedReference->value) : -1, speed);
    QCOMPARE(p.nominalPeriod.has_value(), !std::isnan(period));
    if (p.nominalPeriod)
        QVERIFY(std::abs(p.nominalPeriod->value - period) < 1e-12);
    if (json.startsWith(QStringLiteral("{b")) || json.startsWith(QLatin1Char('[')))
        QVERIFY(!p.parseError.isEmpty());
}

void TestRunReport::radioDelayPairsEachUpWithTheNextDown()
{
    using log::PacketDirection;
    const std::vector<log::StoredPacket> packets = {
        {0.000, 0, PacketDirection::Up, {}},   {0.002, 0, PacketDirection::Down, {}},
        {0.010, 0, PacketDirection::Up, {}},   {0.011, 1, PacketDirection::Down, {}}, // other drone's ack
        {0.020, 0, PacketDirection::Up, {}},   {0.023, 0, PacketDirection::Down, {}}, // ack of 0.010 lost
        {0.030, 0, PacketDirection::Up, {}},                                          // never answered
        {0.005, 1, PacketDirection::Up, {}},
    };
    const std::vector<DroneRadioDelay> d = radioDelays(packets);
    QCOMPARE(d.size(), std::size_t{2});
    QCOMPARE(d[0].drone, 0);
    QCOMPARE(d[0].up, qint64{4});
    QCOMPARE(d[0].down, qint64{2});
    QCOMPARE(d[0].unanswered, qint64{1});
    QCOMPARE(d[0].delays.size(), std::size_t{3});
    QVERIFY(std::abs(d[0].delays[0] - 0.002) < 1e-12);
    QVERIFY(std::abs(d[0].delays[1] - 0.013) < 1e-12);
    QVERIFY(std::abs(d[0].delays[2] - 0.003) < 1e-12);
    QCOMPARE(d[1].delays.size(), std::size_t{1});
    QVERIFY(std::abs(d[1].delays[0] - 0.006) < 1e-12);
}

QTEST_MAIN(TestRunReport)
#include "tst_runreport.moc"

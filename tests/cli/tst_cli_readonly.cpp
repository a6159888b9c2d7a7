// swarmstation-cli's readers on a store they cannot (or must not) write: an archive with the file
// 0444 in a 0555 folder. Every command that reads the store must succeed and leave the folder
// exactly as it was (no -wal, -shm or -journal), and `report` must refuse an --out it could not
// save before it renders (docs/run-store.md, Reading a store read-only). Tests run as root in CI,
// where permission bits do not stop writes: the listing comparison is what catches a reader that
// wrote anyway.

#include "CliProcess.h"
#include "ReadOnlyFolder.h"
#include "RunStoreTestSupport.h"

#include "log/RunStore.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include <optional>

using namespace swarm;
using namespace swarm::log;
using namespace swarm::log::test;

namespace {


} // namespace

class TestCliReadOnly : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void readersLeaveTheFolderAsItWas_data();
    void readersLeaveTheFolderAsItWas();
    void reportRefusesAnUnwritableOutBeforeRendering_data();
    void reportRefusesAnUnwritableOutBeforeRendering();

private:
    swarm::test::CliResult cli(const QStringList &arguments) const;
    QString path(const QString &name) const { return m_dir.filePath(name); }

    QTemporaryDir m_dir;
    QString m_archive; ///< folder of the store
    QString m_db;
    qint64 m_run = 0;
};

swarm::test::CliResult TestCliReadOnly::cli(const QStringList &arguments) const
{
    return swarm::test::runCli(QStringLiteral(SWARM_CLI), arguments, path(QStringLiteral("xdg")));
}

void TestCliReadOnly::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_archive = path(QStringLiteral("archive"));
    QVERIFY(QDir().mkpath(m_archive));
    QVERIFY(QDir().mkpath(path(QStringLiteral("out"))));
    m_db = QDir(m_archive).filePath(QStringLiteral("runs.db"));
    // One short flight is enough: the readers only have to open and read it (1 s, 2 drones).
    RunStore store;
    QVERIFY(store.open(m_db));
    auto run = store.startRun(makeRunInfo(QStringLiteral("archived")), makeDrones(2));
    QVERIFY(run);
    m_run = run.value();
    for (int k = 0; k < 100; ++k) {
        for (int d = 0; d < 2; ++d)
            QVERIFY(store.record(makeSample(d, 0.01 * k)));
        QVERIFY(store.record(TimingRecord{k, 0.01 * k, 0.01, 0.002, 0.004, 1e-4, QStringLiteral("ok")}));
    }
    QVERIFY(store.record(EventRecord{0.5, std::nullopt, QStringLiteral("mission.phase"), QStringLiteral("formation")}));
    QVERIFY(store.finishRun());
    store.close();
    // The writer's clean close removes its -wal and -shm: the store is one file, as archived.
    QCOMPARE(QDir(m_archive).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("runs.db")});
    QVERIFY(QFileInfo(QStringLiteral(SWARM_CLI)).isExecutable());
}

void TestCliReadOnly::readersLeaveTheFolderAsItWas_data()
{
    QTest::addColumn<QStringList>("arguments"); // {db}, {run}, {out} substituted
    QTest::addColumn<bool>("readOnly");         // file 0444 in a 0555 folder, else as written
    QTest::addColumn<QString>("stdoutHas");

    const QString db = QStringLiteral("{db}"), run = QStringLiteral("{run}");
    const struct
    {
        const char *name;
        QStringList arguments;
        const char *stdoutHas;
    } commands[] = {
        {"runs", {QStringLiteral("runs"), QStringLiteral("--db"), db}, "archived"},
        {"runs --json", {QStringLiteral("runs"), QStringLiteral("--db"), db, QStringLiteral("--json")}, "\"drone_count\":2"},
        {"metrics", {QStringLiteral("metrics"), QStringLiteral("--db"), db, QStringLiteral("--run"), run}, ""},
        {"export",
         {QStringLiteral("export"), QStringLiteral("--db"), db, QStringLiteral("--run"), run, QStringLiteral("--csv"),
          QStringLiteral("{out}/csv"), QStringLiteral("--force")},
         "samples.csv"},
        {"report",
         {QStringLiteral("report"), QStringLiteral("--db"), db, QStringLiteral("--run"), run, QStringLiteral("--out"),
          QStringLiteral("{out}/report.html")},
         "report.html"},
    };
    for (const auto &command : commands) {
        QTest::addRow("%s, read-only archive", command.name) << command.arguments << true << QString::fromLatin1(command.stdoutHas);
        QTest::addRow("%s, writable folder", command.name) << command.arguments << false << QString::fromLatin1(command.stdoutHas);
    }
}

void TestCliReadOnly::readersLeaveTheFolderAsItWas()
{
    QFETCH(QStringList, arguments);
    QFETCH(bool, readOnly);
    QFETCH(QString, stdoutHas);

    for (QString &a : arguments) {
        a.replace(QStringLiteral("{db}"), m_db).replace(QStringLiteral("{run}"), QString::number(m_run));
        a.replace(QStringLiteral("{out}"), path(QStringLiteral("out")));
    }
    std::optional<FolderMadeReadOnly> archived;
    if (readOnly) {
        archived.emplace(m_archive, m_db);
        QVERIFY(archived->ok());
    }
    const QStringList before = folderListing(m_archive);
    QCOMPARE(before.size(), 1);

    const swarm::test::CliResult r = cli(arguments);
    QVERIFY2(r.exitCode == 0, qPrintable(QStringLiteral("exit %1: %2").arg(r.exitCode).arg(r.err)));
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    QVERIFY2(r.out.contains(stdoutHas), qPrintable(r.out));
    // Same names, sizes and modification times: no -wal, -shm or -journal, the store untouched.
    QCOMPARE(folderListing(m_archive), before);
}

void TestCliReadOnly::reportRefusesAnUnwritableOutBeforeRendering_data()
{
    QTest::addColumn<QString>("out");     // {archive}, {dir} substituted
    QTest::addColumn<QString>("message"); // the whole stderr line after "swarmstation-cli: "

    QTest::newRow("read-only folder, html")
        << QStringLiteral("{archive}/report.html")
        << QStringLiteral("{archive}/report.html: cannot write the report: {archive}: folder is not writable");
    QTest::newRow("read-only folder, pdf")
        << QStringLiteral("{archive}/report.pdf")
        << QStringLiteral("{archive}/report.pdf: cannot write the report: {archive}: folder is not writable");
    QTest::newRow("missing folder")
        << QStringLiteral("{dir}/nowhere/report.html")
        << QStringLiteral("{dir}/nowhere/report.html: cannot write the report: {dir}/nowhere: no such folder");
    QTest::newRow("out is a folder")
        << QStringLiteral("{dir}/out.html")
        << QStringLiteral("{dir}/out.html: cannot write the report: this is a folder");
}

void TestCliReadOnly::reportRefusesAnUnwritableOutBeforeRendering()
{
    QFETCH(QString, out);
    QFETCH(QString, message);
    const auto substitute = [&](QString s) {
        return s.replace(QStringLiteral("{archive}"), m_archive).replace(QStringLiteral("{dir}"), m_dir.path());
    };
    QVERIFY(QDir().mkpath(path(QStringLiteral("out.html"))));
    FolderMadeReadOnly archived(m_archive, m_db);
    QVERIFY(archived.ok());
    const QStringList before = folderListing(m_archive);

    const swarm::test::CliResult r =
        cli({QStringLiteral("report"), QStringLiteral("--db"), m_db, QStringLiteral("--run"), QString::number(m_run),
             QStringLiteral("--out"), substitute(out)});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.out.isEmpty(), qPrintable(r.out));
    QCOMPARE(r.err, QStringLiteral("swarmstation-cli: ") + substitute(message) + QLatin1Char('\n'));
    QVERIFY(!QFileInfo(substitute(out)).isFile());
    QCOMPARE(folderListing(m_archive), before);
}

QTEST_GUILESS_MAIN(TestCliReadOnly)
#include "tst_cli_readonly.moc"

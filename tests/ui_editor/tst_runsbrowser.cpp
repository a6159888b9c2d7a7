// The runs browser on a store of three synthetic flights written through the real RunStore:
// the rows and their metrics (against computeRunMetrics), comparing two runs, CSV export, a
// report written beside the store with its path kept on the report line, a run being recorded
// that cannot be deleted and whose duration ticks, the newest run's metrics first, the layout at
// the target sizes of docs/gui.md, and deleting exactly one run after the confirmation.

#include "RunsTable.h"
#include "SyntheticRun.h"

#include "log/FormationMetrics.h"
#include "log/RunDeleter.h"
#include "log/RunReader.h"
#include "log/RunStore.h"
#include "log/SqliteConnection.h"
#include "runs/RunMetricsSummary.h"
#include "runs/RunsBrowser.h"
#include "session/RunStoreLocation.h"

#include "WorkspaceHost.h"

#include <QAbstractItemModel>
#include <QApplication>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <sqlite3.h>

#include <functional>
#include <map>
#include <memory>

using namespace swarm;
using namespace swarm::ui;

namespace {

qint64 count(const QString &db, const QString &sql)
{
    auto c = log::SqliteConnection::open(db, log::SqliteConnection::Mode::ReadOnly);
    if (!c)
        return -1;
    const QByteArray utf8 = sql.toUtf8();
    auto st = c.value().prepare(utf8.constData(), QString());
    if (!st || st.value().step() != SQLITE_ROW)
        return -1;
    return st.value().columnInt(0);
}

QStringList lines(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QStringList result = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'));
    if (!result.isEmpty() && result.back().isEmpty())
        result.removeLast();
    return result;
}

} // namespace

class TestRunsBrowser : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_db;
    std::vector<qint64> m_ids;
    std::unique_ptr<RunsBrowser> m_browser;
    std::vector<QUrl> m_opened;   ///< what the browser asked the desktop to open
    bool m_desktopOpens = true;   ///< whether the desktop had a handler for it

    template <typename T>
    T *child(const char *name)
    {
        return swarm::ui::test::childNamed<T>(*m_browser, name);
    }
    QTableView *table() { return swarm::ui::test::runsTable(*m_browser); }
    int rowOf(qint64 id) { return swarm::ui::test::rowOfRun(*m_browser, id); }
    QString text(qint64 id, int column) { return swarm::ui::test::runCell(*m_browser, id, column); }
    void clickRun(qint64 id, Qt::KeyboardModifiers modifiers = {})
    {
        swarm::ui::test::clickRun(*m_browser, id, modifiers);
    }
    /// Once the modal message box `boxName` is up, lets `answer` click one of its buttons.
    void answerNextMessageBox(const char *boxName, std::function<void(QMessageBox *)> answer)
    {
        auto *poll = new QTimer(this);
        connect(poll, &QTimer::timeout, this, [poll, boxName, answer] {
            auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
            if (!box || box->objectName() != QLatin1String(boxName))
                return;
            poll->stop();
            poll->deleteLater();
            answer(box);
        });
        poll->start(10);
    }
    log::RunMetrics expectedMetrics(qint64 id)
    {
        auto reader = log::RunReader::open(m_db);
        if (!reader)
            qFatal("cannot open the store");
        auto metrics = log::computeRunMetrics(reader.value(), id);
        if (!metrics)
            qFatal("no metrics: %s", qPrintable(metrics.error().toString()));
        return metrics.value();
    }

private slots:
    void initTestCase()
    {
        QLocale::setDefault(QLocale::c());
        QVERIFY(m_dir.isValid());
        m_db = m_dir.filePath(QStringLiteral("runs.db"));
        log::RunStore store;
        QVERIFY(store.open(m_db).ok());
        report::test::SyntheticRunOptions a;
        a.mission = QStringLiteral("square-a");
        a.duration = 20.0;
        report::test::SyntheticRunOptions b = a;
        b.mission = QStringLiteral("square-slow");
        b.drones = 3;
        b.trackingLag = 0.35;
        b.seed = 11;
        report::test::SyntheticRunOptions c = a;
        c.mission = QStringLiteral("aborted-flight");
        c.stopAt = 12.0;
        c.status = log::RunStatus::Aborted;
        c.radio = false;
        for (const auto &options : {a, b, c}) {
            const qint64 id = report::test::writeSyntheticRun(store, options);
            QVERIFY(id > 0);
            m_ids.push_back(id);
        }
        store.close();
    }

    void init()
    {
        m_browser = std::make_unique<RunsBrowser>();
        m_browser->resize(1100, 760);
        m_opened.clear();
        m_desktopOpens = true;
        m_browser->setUrlOpener([this](const QUrl &url) {
            m_opened.push_back(url);
            return m_desktopOpens;
        });
        m_browser->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_browser.get()));
        m_browser->setDatabase(m_db);
        QTRY_VERIFY(!m_browser->metricsPending());
    }
    void cleanup() { m_browser.reset(); }

    void listsEveryRunWithItsMetrics()
    {
        QCOMPARE(table()->model()->rowCount(), 3);
        QVERIFY(child<QLabel>("storeStatus")->text().startsWith(QStringLiteral("3 runs in")));
        const QStringList missions{QStringLiteral("square-a"), QStringLiteral("square-slow"), QStringLiteral("aborted-flight")};
        const QStringList statuses{QStringLiteral("finished"), QStringLiteral("finished"), QStringLiteral("aborted")};
        for (std::size_t i = 0; i < m_ids.size(); ++i) {
            const qint64 id = m_ids[i];
            const log::RunMetrics m = expectedMetrics(id);
            const RunMetricsSummary s = RunMetricsSummary::of(m);
            QCOMPARE(text(id, RunsColumn::Mission), missions[static_cast<int>(i)]);
            QCOMPARE(text(id, RunsColumn::Status), statuses[static_cast<int>(i)]);
            QCOMPARE(text(id, RunsColumn::Started), QStringLiteral("2026-12-14 18:00:00"));
            QCOMPARE(text(id, RunsColumn::Duration), QString::number(m.duration, 'f', 1));
            QCOMPARE(text(id, RunsColumn::Drones), QString::number(m.droneCount));
            QCOMPARE(text(id, RunsColumn::TimeToFormation), runtext::number(s.timeToFormation, 2));
            QCOMPARE(text(id, RunsColumn::MeanDeviation), runtext::number(*s.meanDeviation * 100.0, 2));
            QCOMPARE(text(id, RunsColumn::MinDistance), runtext::number(m.minInterDroneDistance, 3));
            QVERIFY(m_browser->metrics(id).has_value());
        }
        // The synthetic flights form: every row has a T_f, a deviation of a few cm, a distance.
        QCOMPARE(text(m_ids[1], RunsColumn::Drones), QStringLiteral("3"));
        QCOMPARE(text(m_ids[2], RunsColumn::Duration), QStringLiteral("12.0"));
        QVERIFY(text(m_ids[0], RunsColumn::TimeToFormation) != QStringLiteral("–"));
        QVERIFY(text(m_ids[1], RunsColumn::MeanDeviation).toDouble()
                > text(m_ids[0], RunsColumn::MeanDeviation).toDouble()); // the slow lag
    }

    void metricsAreCachedPerRun()
    {
        QSignalSpy computed(m_browser.get(), &RunsBrowser::metricsComputed);
        QTest::mouseClick(child<QPushButton>("refreshButton"), Qt::LeftButton);
        QCOMPARE(table()->model()->rowCount(), 3);
        QTest::qWait(50);
        QCOMPARE(computed.count(), 0); // finished runs are not recomputed
        QVERIFY(!m_browser->metricsPending());
    }

    void comparesTheSelectedRunsSideBySide()
    {
        clickRun(m_ids[0]);
        clickRun(m_ids[1], Qt::ControlModifier);
        QCOMPARE(m_browser->selectedRuns(), (std::vector<qint64>{m_ids[0], m_ids[1]}));
        auto *compare = child<QTableWidget>("compareTable");
        QCOMPARE(compare->columnCount(), 2);
        QCOMPARE(compare->horizontalHeaderItem(0)->text(), QStringLiteral("Run %1").arg(m_ids[0]));
        QCOMPARE(compare->horizontalHeaderItem(1)->text(), QStringLiteral("Run %1").arg(m_ids[1]));
        int meanRow = -1, missionRow = -1;
        for (int row = 0; row < compare->rowCount(); ++row) {
            if (compare->verticalHeaderItem(row)->text() == QStringLiteral("Mean deviation, worst [cm]"))
                meanRow = row;
            if (compare->verticalHeaderItem(row)->text() == QStringLiteral("Mission"))
                missionRow = row;
        }
        QVERIFY(meanRow >= 0 && missionRow >= 0);
        QCOMPARE(compare->item(missionRow, 1)->text(), QStringLiteral("square-slow"));
        for (int c = 0; c < 2; ++c) {
            const RunMetricsSummary s = RunMetricsSummary::of(expectedMetrics(m_ids[static_cast<std::size_t>(c)]));
            QCOMPARE(compare->item(meanRow, c)->text(), runtext::number(*s.meanDeviation * 100.0, 2));
        }
        QVERIFY(compare->item(meanRow, 0)->font().bold()); // the better run
        QVERIFY(!compare->item(meanRow, 1)->font().bold());
        QVERIFY(child<QPushButton>("compareReportButton")->isEnabled());
        QVERIFY(!child<QPushButton>("reportButton")->isEnabled());
        QVERIFY(!child<QPushButton>("deleteButton")->isEnabled());
    }

    void exportWritesOneCsvPerTable()
    {
        const QString target = m_dir.filePath(QStringLiteral("export"));
        m_browser->setExportDirectoryChooser([target] { return target; });
        clickRun(m_ids[1]);
        QTest::mouseClick(child<QPushButton>("exportButton"), Qt::LeftButton);
        const QDir run(QDir(target).filePath(QStringLiteral("run-%1").arg(m_ids[1])));
        for (const char *name : {"runs.csv", "drones.csv", "samples.csv", "timing.csv", "events.csv", "radio_packets.csv",
                                 "telemetry.csv", "README.txt"})
            QVERIFY2(QFileInfo::exists(run.filePath(QLatin1String(name))), name);
        const QStringList runs = lines(run.filePath(QStringLiteral("runs.csv")));
        QCOMPARE(runs.size(), 2);
        QVERIFY(runs[0].startsWith(QStringLiteral("id,started_at,mission_name,mission_json,")));
        QVERIFY(runs[1].contains(QStringLiteral("square-slow")));
        QVERIFY(runs[1].contains(QStringLiteral("\"{\"\"formation\"\"")));  // RFC 4180 quoting of the JSON
        QCOMPARE(lines(run.filePath(QStringLiteral("drones.csv"))).size(), 1 + 3);
        const QStringList samples = lines(run.filePath(QStringLiteral("samples.csv")));
        QVERIFY(samples[0].startsWith(QStringLiteral("run_id,drone,t,x,y,z,vx,vy,vz,yaw,ref_x")));
        QCOMPARE(samples.size() - 1,
                 count(m_db, QStringLiteral("SELECT COUNT(*) FROM samples WHERE run_id = %1").arg(m_ids[1])));
        QCOMPARE(lines(run.filePath(QStringLiteral("radio_packets.csv"))).size() - 1,
                 count(m_db, QStringLiteral("SELECT COUNT(*) FROM radio_packets WHERE run_id = %1").arg(m_ids[1])));
        QVERIFY(samples[1].startsWith(QStringLiteral("%1,0,0,").arg(m_ids[1])));
        QVERIFY(child<QLabel>("storeStatus")->text().startsWith(QStringLiteral("Exported run %1").arg(m_ids[1])));
    }

    /// A run's report from the default store (XDG_DATA_HOME/swarmstation/runs.db, as the CLI uses
    /// it) goes to XDG_DATA_HOME/swarmstation/reports and is handed to the desktop to open. The path stays on a selectable line through the
    /// refreshes after a sortie; with no browser it says so, and "Show in folder" opens the folder.
    void writesReportsBesideTheStoreAndKeepsThePath()
    {
        QTemporaryDir home;
        const QByteArray oldDataHome = qgetenv("XDG_DATA_HOME");
        qputenv("XDG_DATA_HOME", QFile::encodeName(home.path()));
        const QString store = session::defaultRunStorePath();
        qputenv("XDG_DATA_HOME", oldDataHome);
        QCOMPARE(store, home.filePath(QStringLiteral("swarmstation/runs.db")));
        QVERIFY(QDir().mkpath(QFileInfo(store).path()));
        QVERIFY(QFile::copy(m_db, store));
        m_browser->setDatabase(store);
        QTRY_VERIFY(!m_browser->metricsPending());

        m_desktopOpens = false; // no browser installed
        clickRun(m_ids[1]);
        QTest::mouseClick(child<QPushButton>("reportButton"), Qt::LeftButton);
        const QString report = home.filePath(QStringLiteral("swarmstation/reports/run-%1.html").arg(m_ids[1]));
        QFile file(report);
        QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(report));
        QVERIFY(file.readAll().contains("square-slow"));
        QCOMPARE(m_opened.size(), std::size_t{1});
        QCOMPARE(m_opened.front(), QUrl::fromLocalFile(report));
        auto *line = child<QLabel>("reportPathLabel");
        QVERIFY(line->isVisible());
        QVERIFY(line->textInteractionFlags() & Qt::TextSelectableByMouse);
        QVERIFY2(line->text().contains(report), qPrintable(line->text()));
        QVERIFY2(line->text().contains(QStringLiteral("no browser opened it")), qPrintable(line->text()));

        // What a sortie's end does to the browser: the line keeps the path.
        m_browser->refresh();
        m_browser->setDatabase(store);
        QTRY_VERIFY(!m_browser->metricsPending());
        QVERIFY(line->isVisible());
        QVERIFY(line->text().contains(report));

        m_opened.clear();
        m_desktopOpens = true;
        QTest::mouseClick(child<QPushButton>("showInFolderButton"), Qt::LeftButton);
        QCOMPARE(m_opened.size(), std::size_t{1});
        QCOMPARE(m_opened.front(), QUrl::fromLocalFile(home.filePath(QStringLiteral("swarmstation/reports"))));
    }

    /// A run written to the store while the browser shows it (a sortie just ended): its metrics
    /// come first, before the older runs', and match the store's.
    void theNewestRunGetsItsMetricsFirst()
    {
        const QString store = m_dir.filePath(QStringLiteral("newest.db"));
        QVERIFY(QFile::copy(m_db, store));
        m_browser->setDatabase(store);
        QTRY_VERIFY(!m_browser->metricsPending());
        {
            log::RunStore writer;
            QVERIFY(writer.open(store).ok());
            report::test::SyntheticRunOptions options;
            options.mission = QStringLiteral("just-landed");
            options.duration = 15.0;
            const qint64 id = report::test::writeSyntheticRun(writer, options);
            QVERIFY(id > 0);
            writer.close();
        }
        m_browser->setDatabase(store); // as MainWindow does at the end of a sortie
        const qint64 newest = m_ids.back() + 1;
        QSignalSpy computed(m_browser.get(), &RunsBrowser::metricsComputed);
        QVERIFY(computed.wait(5000));
        QCOMPARE(computed.at(0).at(0).toLongLong(), newest);
        QVERIFY(!m_browser->metrics(m_ids[0]).has_value()); // the older ones still to come

        auto reader = log::RunReader::open(store);
        QVERIFY(reader.ok());
        auto expected = log::computeRunMetrics(reader.value(), newest);
        QVERIFY(expected.ok());
        const RunMetricsSummary s = RunMetricsSummary::of(expected.value());
        QCOMPARE(text(newest, RunsColumn::MeanDeviation), runtext::number(*s.meanDeviation * 100.0, 2));
        QCOMPARE(text(newest, RunsColumn::Duration), runtext::number(expected.value().duration, 1));
    }

    /// A run being recorded shows how long it has been going, and the number goes on.
    void aRunBeingRecordedShowsItsDurationSoFar()
    {
        const QString store = m_dir.filePath(QStringLiteral("live.db"));
        log::RunStore writer;
        QVERIFY(writer.open(store).ok());
        log::RunInfo info;
        info.startedAt = QDateTime::currentDateTimeUtc().addSecs(-100);
        info.missionName = QStringLiteral("in-flight");
        auto running = writer.startRun(info, report::test::syntheticDrones(2));
        QVERIFY(running.ok());
        QVERIFY(writer.flush().ok());
        m_browser->setDatabase(store);
        QTRY_VERIFY(!m_browser->metricsPending());

        auto reader = log::RunReader::open(store);
        QVERIFY(reader.ok());
        const QDateTime started = reader.value().run(running.value()).value().info.startedAt;
        const auto elapsed = [&] { return static_cast<double>(started.msecsTo(QDateTime::currentDateTimeUtc())) / 1000.0; };
        const double first = text(running.value(), RunsColumn::Duration).toDouble();
        QVERIFY2(std::abs(first - elapsed()) <= 1.5, qPrintable(text(running.value(), RunsColumn::Duration)));
        QTRY_VERIFY_WITH_TIMEOUT(text(running.value(), RunsColumn::Duration).toDouble() > first, 3000);
        QVERIFY2(std::abs(text(running.value(), RunsColumn::Duration).toDouble() - elapsed()) <= 1.5,
                 qPrintable(text(running.value(), RunsColumn::Duration)));
        QVERIFY(writer.finishRun(log::RunStatus::Finished).ok());
        writer.close();
    }

    /// docs/gui.md, target sizes: the buttons, the table with columns that fit (no sideways
    /// scrolling, elided text carries a tooltip) and the whole metrics pane, with no scroll bar
    /// around the browser (as the main window's workspace holds it).
    void fitsTheTargetSizes_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::newRow("680x420") << QSize(680, 420);
        QTest::newRow("1100x650") << QSize(1100, 650);
    }
    void fitsTheTargetSizes()
    {
        QFETCH(QSize, size);
        m_browser.reset();
        auto *browser = new RunsBrowser;
        testing::WorkspaceHost workspace(browser, size);
        QVERIFY(workspace.exposed());
        QScrollArea &host = workspace.area;
        browser->setDatabase(m_db);
        QTRY_VERIFY(!browser->metricsPending());
        auto *runs = browser->findChild<QTableView *>(QStringLiteral("runsTable"));
        runs->selectRow(0);
        QApplication::processEvents();

        QVERIFY2(!host.horizontalScrollBar()->isVisible(), "the browser scrolls sideways");
        QVERIFY2(!host.verticalScrollBar()->isVisible(), "the browser scrolls");
        const QRect visible = host.viewport()->rect();
        for (const char *name : {"refreshButton", "reportButton", "compareReportButton", "exportButton", "deleteButton",
                                 "runsTable", "compareTable"}) {
            auto *widget = browser->findChild<QWidget *>(QLatin1String(name));
            QVERIFY2(widget && widget->isVisible(), name);
            const QRect where(widget->mapTo(host.viewport(), QPoint(0, 0)), widget->size());
            QVERIFY2(visible.contains(where), qPrintable(QStringLiteral("%1 at %2,%3 %4x%5 outside %6x%7").arg(QLatin1String(name))
                .arg(where.x()).arg(where.y()).arg(where.width()).arg(where.height()).arg(visible.width()).arg(visible.height())));
            if (auto *button = qobject_cast<QPushButton *>(widget))
                QVERIFY2(button->width() >= button->sizeHint().width(), name);
        }
        // The runs table's visible columns fit its viewport; a cut text is whole in its tooltip.
        QVERIFY(!runs->horizontalScrollBar()->isVisible());
        int columns = 0;
        for (int c = 0; c < runs->model()->columnCount(); ++c)
            columns += runs->isColumnHidden(c) ? 0 : runs->columnWidth(c);
        QVERIFY2(columns <= runs->viewport()->width(), qPrintable(QStringLiteral("%1 > %2").arg(columns).arg(runs->viewport()->width())));
        for (const int c :
             {RunsColumn::RunId, RunsColumn::Started, RunsColumn::Mission, RunsColumn::Status, RunsColumn::Duration})
            QVERIFY2(!runs->isColumnHidden(c) && runs->columnWidth(c) > 0, qPrintable(QString::number(c)));
        for (int row = 0; row < runs->model()->rowCount(); ++row) {
            const QModelIndex mission = runs->model()->index(row, RunsColumn::Mission);
            QCOMPARE(mission.data(Qt::ToolTipRole).toString(), mission.data().toString());
        }
        // The metrics pane shows every row without scrolling.
        auto *compare = browser->findChild<QTableWidget *>(QStringLiteral("compareTable"));
        QVERIFY(compare->rowCount() > 10);
        QVERIFY2(compare->verticalHeader()->length() <= compare->viewport()->height(),
                 qPrintable(QStringLiteral("%1 > %2").arg(compare->verticalHeader()->length()).arg(compare->viewport()->height())));
        QVERIFY(!compare->horizontalScrollBar()->isVisible());
        // For docs/images and a look by eye (SWARM_SCREENSHOT_DIR).
        const QString shot = QStringLiteral("%1-%2x%3.png").arg(QLatin1String("runs-browser")).arg(size.width()).arg(size.height());
        QVERIFY(host.grab().save(QDir(qEnvironmentVariable("SWARM_SCREENSHOT_DIR", QDir::tempPath())).filePath(shot)));
    }

    void aRunBeingRecordedCannotBeDeleted()
    {
        log::RunStore store;
        QVERIFY(store.open(m_db).ok());
        auto running = store.startRun(log::RunInfo{{}, QStringLiteral("in-flight"), {}, {}, {}, {}},
                                      report::test::syntheticDrones(2));
        QVERIFY(running.ok());
        QVERIFY(store.flush().ok());
        QTest::mouseClick(child<QPushButton>("refreshButton"), Qt::LeftButton);
        QCOMPARE(table()->model()->rowCount(), 4);
        QCOMPARE(text(running.value(), RunsColumn::Status), QStringLiteral("running"));
        clickRun(running.value());
        QVERIFY(!child<QPushButton>("deleteButton")->isEnabled());
        QVERIFY(child<QPushButton>("deleteButton")->toolTip().contains(QStringLiteral("still being recorded")));
        Result<qint64> refused = log::RunDeleter::deleteRun(m_db, running.value());
        QVERIFY(!refused.ok());
        QVERIFY(refused.error().what.contains(QStringLiteral("still being recorded")));
        QVERIFY(store.finishRun(log::RunStatus::Aborted).ok());
        store.close();
    }

    void deleteRemovesExactlyThatRun()
    {
        QCOMPARE(table()->model()->rowCount(), 4);
        const qint64 victim = m_ids[1];
        std::map<qint64, qint64> samplesBefore;
        for (const qint64 id : m_ids)
            samplesBefore[id] = count(m_db, QStringLiteral("SELECT COUNT(*) FROM samples WHERE run_id = %1").arg(id));
        QVERIFY(samplesBefore[victim] > 0);

        QSignalSpy deleted(m_browser.get(), &RunsBrowser::runDeleted);
        clickRun(victim);
        QVERIFY(child<QPushButton>("deleteButton")->isEnabled());
        // Cancel first: nothing happens.
        QString question;
        answerNextMessageBox("deleteConfirmation", [&question](QMessageBox *box) {
            question = box->text();
            box->button(QMessageBox::Cancel)->click();
        });
        QTest::mouseClick(child<QPushButton>("deleteButton"), Qt::LeftButton);
        QVERIFY(question.contains(QStringLiteral("Delete run %1 (square-slow").arg(victim)));
        QVERIFY(question.contains(QStringLiteral("cannot be undone")));
        QCOMPARE(deleted.count(), 0);
        QCOMPARE(table()->model()->rowCount(), 4);

        answerNextMessageBox("deleteConfirmation", [](QMessageBox *box) {
            box->findChild<QPushButton *>(QStringLiteral("confirmDeleteButton"))->click();
        });
        QTest::mouseClick(child<QPushButton>("deleteButton"), Qt::LeftButton);
        QCOMPARE(deleted.count(), 1);
        QCOMPARE(deleted.at(0).at(0).toLongLong(), victim);
        QCOMPARE(table()->model()->rowCount(), 3);
        QCOMPARE(rowOf(victim), -1);
        for (const char *tableName : {"runs", "drones", "samples", "timing", "events", "radio_packets", "telemetry"}) {
            const QString column = QLatin1String(tableName) == QLatin1String("runs") ? QStringLiteral("id") : QStringLiteral("run_id");
            QCOMPARE(count(m_db, QStringLiteral("SELECT COUNT(*) FROM %1 WHERE %2 = %3").arg(QLatin1String(tableName), column).arg(victim)),
                     qint64{0});
        }
        for (const qint64 id : m_ids) {
            if (id != victim)
                QCOMPARE(count(m_db, QStringLiteral("SELECT COUNT(*) FROM samples WHERE run_id = %1").arg(id)), samplesBefore[id]);
        }
        QVERIFY(child<QLabel>("storeStatus")->text().startsWith(QStringLiteral("Deleted run %1").arg(victim)));
    }

    void screenshot()
    {
        clickRun(m_ids[0]);
        clickRun(m_ids[2], Qt::ControlModifier);
        const QImage image = m_browser->grab().toImage();
        QVERIFY(!image.isNull());
        QVERIFY(image.save(QDir(qEnvironmentVariable("SWARM_SCREENSHOT_DIR", QDir::tempPath())).filePath(QStringLiteral("runs-browser.png"))));
    }
};

QTEST_MAIN(TestRunsBrowser)
#include "tst_runsbrowser.moc"

// The runs browser's studies (docs/gui.md "Runs", docs/study.md): a store of three synthetic
// flights, two of them the cells of a study (rows written through the real RunStore and
// StudyStore). Choosing the study lists its runs with their cells, they compare side by side, the
// study report is written beside the store; a store older than schema 5 has no studies.

#include "RunsTable.h"
#include "SyntheticRun.h"

#include "log/RunStore.h"
#include "log/Schema.h"
#include "log/SqliteConnection.h"
#include "log/StudyStore.h"
#include "runs/RunsBrowser.h"

#include <QAbstractItemModel>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace swarm;
using namespace swarm::ui;

class TestStudyBrowser : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_db;
    std::vector<qint64> m_ids;
    qint64 m_study = 0;
    std::unique_ptr<RunsBrowser> m_browser;
    std::vector<QUrl> m_opened;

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
    /// Chooses the study with the keyboard, as a user would: the selector lists "All runs" first.
    void chooseStudy()
    {
        auto *selector = child<QComboBox>("studySelector");
        selector->setFocus();
        QTest::keyClick(selector, Qt::Key_Down);
        QTRY_VERIFY(!m_browser->metricsPending());
    }

private slots:
    void initTestCase()
    {
        QLocale::setDefault(QLocale::c());
        QVERIFY(m_dir.isValid());
        m_db = m_dir.filePath(QStringLiteral("runs.db"));
        log::RunStore store;
        QVERIFY(store.open(m_db).ok());
        for (int drones : {4, 3, 2}) {
            report::test::SyntheticRunOptions o;
            o.mission = QStringLiteral("square-%1").arg(drones);
            o.drones = drones;
            o.duration = 10.0;
            o.radio = false;
            o.telemetry = false;
            const qint64 id = report::test::writeSyntheticRun(store, o);
            QVERIFY(id > 0);
            m_ids.push_back(id);
        }
        store.close();
        auto studies = log::StudyStore::open(m_db);
        QVERIFY(studies);
        m_study =
            studies.value().createStudy(QStringLiteral("gui study"), QStringLiteral("swarmstation-cli study")).value();
        QVERIFY(studies.value().addRun(m_study, m_ids[0],
                                       {QStringLiteral("square-4"), QStringLiteral("consensus"), 4, 3, false}));
        QVERIFY(studies.value().addRun(m_study, m_ids[2],
                                       {QStringLiteral("square-2"), QStringLiteral("potential_field"), 2, 5, true}));
        QVERIFY(studies.value().finishStudy(m_study, true));
    }

    void init()
    {
        m_browser = std::make_unique<RunsBrowser>();
        m_browser->resize(1100, 760);
        m_opened.clear();
        m_browser->setUrlOpener([this](const QUrl &url) {
            m_opened.push_back(url);
            return true;
        });
        m_browser->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_browser.get()));
        m_browser->setDatabase(m_db);
        QTRY_VERIFY(!m_browser->metricsPending());
    }
    void cleanup() { m_browser.reset(); }

    void theSelectorListsTheStudies()
    {
        auto *selector = child<QComboBox>("studySelector");
        QVERIFY(selector->isEnabled());
        QCOMPARE(selector->count(), 2);
        QCOMPARE(selector->itemText(0), QStringLiteral("All runs"));
        QVERIFY2(selector->itemText(1).contains(QStringLiteral("gui study")), qPrintable(selector->itemText(1)));
        QVERIFY(selector->itemText(1).contains(QStringLiteral("2 runs")));
        QCOMPARE(table()->model()->rowCount(), 3); // every run until a study is chosen
        QCOMPARE(table()->model()->columnCount(), RunsColumn::Controller);
        QVERIFY(!child<QPushButton>("studyReportButton")->isEnabled());
    }

    void aStudyListsItsRunsWithTheirCells()
    {
        chooseStudy();
        QCOMPARE(m_browser->currentStudy(), m_study);
        QCOMPARE(table()->model()->rowCount(), 2);
        QCOMPARE(rowOf(m_ids[1]), -1);
        QVERIFY2(child<QLabel>("storeStatus")->text().startsWith(QStringLiteral("2 runs of study %1").arg(m_study)),
                 qPrintable(child<QLabel>("storeStatus")->text()));
        QCOMPARE(text(m_ids[0], RunsColumn::Controller), QStringLiteral("consensus"));
        QCOMPARE(text(m_ids[0], RunsColumn::Seed), QStringLiteral("3"));
        QCOMPARE(text(m_ids[0], RunsColumn::Faults), QStringLiteral("without"));
        QCOMPARE(text(m_ids[2], RunsColumn::Controller), QStringLiteral("potential_field"));
        QCOMPARE(text(m_ids[2], RunsColumn::Seed), QStringLiteral("5"));
        QCOMPARE(text(m_ids[2], RunsColumn::Faults), QStringLiteral("with"));
        QCOMPARE(text(m_ids[2], RunsColumn::Drones), QStringLiteral("2"));
        // ... under the headers a user reads them by.
        const auto header = [this](int column) {
            return table()->model()->headerData(column, Qt::Horizontal).toString();
        };
        QCOMPARE(header(RunsColumn::Controller), QStringLiteral("Controller"));
        QCOMPARE(header(RunsColumn::Seed), QStringLiteral("Seed"));
        QCOMPARE(header(RunsColumn::Faults), QStringLiteral("Faults"));
        QCOMPARE(header(RunsColumn::Drones), QStringLiteral("Drones"));

        // Compared side by side like any runs.
        clickRun(m_ids[0]);
        clickRun(m_ids[2], Qt::ControlModifier);
        QCOMPARE(m_browser->selectedRuns(), (std::vector<qint64>{m_ids[0], m_ids[2]}));
        QCOMPARE(child<QTableWidget>("compareTable")->columnCount(), 2);

        // Back to every run.
        auto *selector = child<QComboBox>("studySelector");
        QTest::keyClick(selector, Qt::Key_Up);
        QCOMPARE(m_browser->currentStudy(), qint64{0});
        QCOMPARE(table()->model()->rowCount(), 3);
        QCOMPARE(table()->model()->columnCount(), RunsColumn::Controller);
    }

    void theStudyReportIsWrittenBesideTheStore()
    {
        chooseStudy();
        auto *button = child<QPushButton>("studyReportButton");
        QVERIFY(button->isEnabled());
        QTest::mouseClick(button, Qt::LeftButton);
        QCOMPARE(m_opened.size(), std::size_t{1});
        const QString path = m_opened.front().toLocalFile();
        QCOMPARE(QFileInfo(path).fileName(), QStringLiteral("study-%1.html").arg(m_study));
        QCOMPARE(QFileInfo(path).absolutePath(), QFileInfo(m_browser->reportDirectory()).absoluteFilePath());
        QFile report(path);
        QVERIFY(report.open(QIODevice::ReadOnly));
        const QByteArray html = report.readAll();
        QVERIFY(html.contains("gui study"));
        QVERIFY(html.contains("<td>consensus</td><td>4</td>"));
        QVERIFY(html.contains("<td>potential_field</td><td>2</td><td>with</td>"));
    }

    void anOlderStoreHasNoStudies()
    {
        const QString old = m_dir.filePath(QStringLiteral("v4.db"));
        {
            auto db = log::SqliteConnection::open(old, log::SqliteConnection::Mode::ReadWriteCreate);
            QVERIFY(db);
            const std::vector<log::Migration> v4(log::builtInMigrations().begin(),
                                                 log::builtInMigrations().begin() + 4);
            QVERIFY(log::migrate(db.value(), v4));
            QVERIFY(db.value().exec("INSERT INTO runs (started_at, mission_name, status) "
                                    "VALUES ('2026-11-01T10:00:00Z', 'old', 'finished')",
                                    QString()));
        }
        m_browser->setDatabase(old);
        QTRY_VERIFY(!m_browser->metricsPending());
        QCOMPARE(table()->model()->rowCount(), 1);
        auto *selector = child<QComboBox>("studySelector");
        QCOMPARE(selector->count(), 1);
        QVERIFY(!selector->isEnabled());
        QVERIFY(!child<QPushButton>("studyReportButton")->isEnabled());
        QVERIFY(m_browser->studies().empty());
    }
};

QTEST_MAIN(TestStudyBrowser)
#include "tst_studybrowser.moc"

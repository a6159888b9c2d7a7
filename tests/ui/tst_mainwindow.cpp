// The main window as an operator uses it: buttons by objectName, keys as key events (through the
// stop keys' filter and the shortcut map), on the simulated swarm in real time. A flight takes the time it takes (~25 s), so each test
// goes only as far through the flight as it needs.

#include "FakeMotiveServer.h"
#include "LayoutCheck.h"
#include "Station.h"

#include "editor/FormationEditor.h"
#include "formation/Shape.h"
#include "log/FormationMetrics.h"
#include "log/RunReader.h"
#include "main/HardwareSetupDialog.h"
#include "main/MainWindow.h"
#include "main/MocapServerPanel.h"
#include "main/SessionController.h"
#include "main/SwarmTableModel.h"
#include "main/Workspace.h"
#include "plots/LivePlots.h"
#include "runs/RunsBrowser.h"
#include "scene/SceneView.h"
#include "settings/ControllerSettingsDialog.h"

#include <QAbstractButton>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QApplication>
#include <QFile>
#include <QGuiApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QMessageBox>
#include <QSettings>
#include <QStandardItemModel>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QLabel>
#include <QTableWidget>
#include <QSpinBox>
#include <QStatusBar>
#include <QTimer>
#include <QTreeWidget>
#include <QHeaderView>

#include <qcustomplot.h>

#include <memory>
#include <optional>

using namespace swarm;
using engine::FlightState;

using testing::Station;

namespace {

/// Opens a modal dialog with `open`, presses Esc in it, and says whether the dialog was still
/// open afterwards (it is then rejected); nullopt when no modal dialog appeared.
std::optional<bool> dialogSurvivesEscape(QAction *open)
{
    std::optional<bool> survived;
    // A timer of this scope: it cannot fire after `survived` is gone.
    QTimer inDialog;
    inDialog.setSingleShot(true);
    inDialog.callOnTimeout([&survived] {
        auto *dialog = qobject_cast<QDialog *>(QApplication::activeModalWidget());
        if (!dialog)
            return;
        QTest::keyClick(dialog->focusWidget() ? dialog->focusWidget() : dialog, Qt::Key_Escape);
        survived = dialog->isVisible();
        if (*survived)
            dialog->reject();
    });
    inDialog.start(300);
    open->trigger();
    return survived;
}

/// Triggers the restart and, in its confirmation box (restartConfirmBox), clicks the button of
/// `answer`; the box's button texts go to `offered`. Nullopt when no box appeared (true when
/// it did and the button was there).
std::optional<bool> answerRestart(QAction *restart, const char *answer, QStringList *offered = nullptr)
{
    std::optional<bool> answered;
    QTimer inBox;
    inBox.setSingleShot(true);
    inBox.callOnTimeout([&] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        if (!box || box->objectName() != QLatin1String("restartConfirmBox"))
            return;
        if (offered) {
            // In the order the operator reads them: by their place on the screen.
            QList<QAbstractButton *> buttons = box->buttons();
            std::sort(buttons.begin(), buttons.end(), [](QAbstractButton *a, QAbstractButton *b) { return a->x() < b->x(); });
            for (QAbstractButton *b : buttons)
                offered->append(b->text().remove(QLatin1Char('&')));
        }
        auto *button = box->findChild<QAbstractButton *>(QLatin1String(answer));
        answered = button != nullptr;
        if (button)
            QTest::mouseClick(button, Qt::LeftButton);
        else
            box->reject();
    });
    inBox.start(300);
    restart->trigger();
    return answered;
}

} // namespace

class TestMainWindow : public testing::StationTest
{
    Q_OBJECT

private slots:
    void buttonsSayWhyTheyAreOff();
    void fitsTheScreen_data();
    void fitsTheScreen();
    void fliesTheDefaultMissionAndRecordsIt();
    void emergencyStop_data();
    void emergencyStop();
    void survivesRestartInFlight();
    void formationEditorAppliesInFlight();
    void controllerSettingsApplyLive();
    void groundKeysKeepTheirMeaning();
    void hardwareSetupScansAndTestsTheMocapServer();
    void hardwareBackendSaysWhatIsMissing();
    void badMissionFileIsShown();
    void remembersTheTakeOffHeight();
};

void TestMainWindow::buttonsSayWhyTheyAreOff()
{
    OPEN_STATION(s, db());
    QTRY_VERIFY(s.all(FlightState::Idle));

    // Before connect: only connect (and the stop) can do anything; the others say why not.
    QTRY_VERIFY(s.find("connectButton")->isEnabled());
    QVERIFY(s.find("emergencyStopButton")->isEnabled());
    const struct
    {
        const char *button;
        const char *reason;
    } off[] = {
        {"takeOffButton", "Connect first"},
        {"goToFormationButton", "take off first"},
        {"holdButton", "no drone is taking off or in formation"},
        {"authoriseButton", "Connect first"},
        {"stopAllButton", "Nothing is flying"},
        {"restartDronesButton", "No drone is down and connected"},
        {"landButton", "Nothing is flying"},
        {"stepXPlusButton", "go to formation first"},
        {"figureEightButton", "go to formation first"},
    };
    for (const auto &o : off) {
        QAbstractButton *b = s.find(o.button);
        QVERIFY2(b, o.button);
        QVERIFY2(!b->isEnabled(), o.button);
        QVERIFY2(b->toolTip().contains(QLatin1String(o.reason)), qPrintable(QStringLiteral("%1: %2").arg(QLatin1String(o.button), b->toolTip())));
        QVERIFY2(b->toolTip().contains(QStringLiteral("4 idle")), qPrintable(b->toolTip()));
    }
    // Both backends are offered; the simulation flies first.
    auto *backend = s.find<QComboBox>("backendCombo");
    QVERIFY(backend);
    QCOMPARE(backend->currentText(), QStringLiteral("Simulation"));
    QCOMPARE(backend->itemText(1), QStringLiteral("Hardware"));
    QVERIFY(qobject_cast<QStandardItemModel *>(backend->model())->item(1)->isEnabled());

    // Connected: the checklist passes and Authorise is on; take off waits for it, and says so.
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(s.find("authoriseButton")->isEnabled(), 3000);
    QVERIFY(!s.find("takeOffButton")->isEnabled());
    QVERIFY2(s.find("takeOffButton")->toolTip().contains(QStringLiteral("No drone is authorised")), qPrintable(s.find("takeOffButton")->toolTip()));

    // The event log: every event, narrowed by kind and by text.
    auto *events = s.find<QTableView>("eventTable");
    auto *kind = s.find<QComboBox>("eventKindCombo");
    auto *filter = s.find<QLineEdit>("eventFilterEdit");
    QVERIFY(events && kind && filter);
    const int all = events->model()->rowCount();
    QVERIFY(all >= 9); // connect, then connecting and ready for each drone
    kind->setCurrentIndex(kind->findData(QStringLiteral("state")));
    QCOMPARE(events->model()->rowCount(), 8);
    for (int row = 0; row < 8; ++row)
        QVERIFY(events->model()->index(row, 2).data().toString().startsWith(QStringLiteral("state.")));
    filter->setText(QStringLiteral("cf2"));
    QCOMPARE(events->model()->rowCount(), 2);
    kind->setCurrentIndex(0);
    filter->clear();
    QCOMPARE(events->model()->rowCount(), all);

    auto *table = s.find<QTableView>("swarmTable");
    for (int row = 0; row < 4; ++row)
        QVERIFY(table->model()->setData(table->model()->index(row, ui::SwarmTableModel::Fly), Qt::Unchecked, Qt::CheckStateRole));
    QAbstractButton *takeOff = s.find("takeOffButton");
    QTRY_VERIFY(!takeOff->isEnabled());
    QVERIFY2(takeOff->toolTip().contains(QStringLiteral("No drone is enabled")), qPrintable(takeOff->toolTip()));
    QVERIFY2(s.find("connectButton")->toolTip().contains(QStringLiteral("Every drone is connected")), qPrintable(s.find("connectButton")->toolTip()));
}

void TestMainWindow::fitsTheScreen_data()
{
    QTest::addColumn<QSize>("size");
    QTest::addRow("1280x800") << QSize(1280, 800);
    QTest::addRow("1600x1000") << QSize(1600, 1000);
    QTest::addRow("1920x1080") << QSize(1920, 1080);
}

void TestMainWindow::fitsTheScreen()
{
    QFETCH(QSize, size);
    // A first start on a screen of this size: the docks are arranged for it.
    Station s(db(), mission::Mission::builtInDefault(), size);
    QVERIFY(QTest::qWaitForWindowExposed(s.window.get()));
    const QSize minimum = s.window->minimumSizeHint();
    QVERIFY2(minimum.width() <= 1280 && minimum.height() <= 800, qPrintable(QStringLiteral("%1x%2").arg(minimum.width()).arg(minimum.height())));
    QCOMPARE(s.window->size(), size);
    // Connected, the strip shows its longest texts (links, batteries).
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    QTRY_VERIFY(s.find<QLabel>("batteryStatus")->text().contains(QLatin1String(" %")));
    QTest::qWait(100); // the layout follows the new texts

    // The checklist's measured values and limits wrap, never end in "...": each row is as tall as
    // its whole text at the column's width.
    auto *checklist = s.find<QTreeWidget>("preflightTree");
    QTRY_VERIFY(checklist->topLevelItemCount() == 4 && checklist->topLevelItem(0)->childCount() > 1);
    QVERIFY(checklist->wordWrap());
    const int detailWidth = checklist->header()->sectionSize(2) - 8; // the style's text margins
    for (int d = 0; d < checklist->topLevelItemCount(); ++d) {
        for (int line = 0; line < checklist->topLevelItem(d)->childCount(); ++line) {
            const QTreeWidgetItem *item = checklist->topLevelItem(d)->child(line);
            const int needed = checklist->fontMetrics().boundingRect(QRect(0, 0, detailWidth, 10000), Qt::TextWordWrap, item->text(2)).height();
            QVERIFY2(checklist->visualItemRect(item).height() >= needed,
                qPrintable(QStringLiteral("%1 row %2 px for %3 px of \"%4\"").arg(item->text(0)).arg(checklist->visualItemRect(item).height())
                               .arg(needed).arg(item->text(2))));
        }
    }

    // Every tab in front in turn, with the docks around it: nothing squeezed, nothing cut, no
    // sideways scrolling; the stop and the flight buttons whole in view all the while.
    auto *workspace = s.window->findChild<QTabWidget *>(QStringLiteral("workspace"));
    QVERIFY(workspace && workspace->count() >= 4);
    QStringList problems;
    for (int tab = 0; tab < workspace->count(); ++tab) {
        workspace->setCurrentIndex(tab);
        QTest::qWait(50);
        for (const QString &p : testing::layoutProblems(s.window.get()))
            problems << QStringLiteral("%1: %2").arg(workspace->tabText(tab), p);
        for (const char *name : {"emergencyStopButton", "connectButton", "disconnectButton", "takeOffButton", "goToFormationButton",
                 "holdButton", "landButton", "stopAllButton", "stepXPlusButton", "goToPointButton", "circleButton", "figureEightButton",
                 "authoriseButton"}) {
            if (!testing::fullyShown(s.find(name)))
                problems << QStringLiteral("%1: %2 not wholly in view").arg(workspace->tabText(tab), QLatin1String(name));
        }
    }
    problems.removeDuplicates();
    for (const QString &p : problems) // every one: a failure message would be cut short
        qWarning().noquote() << p;
    QVERIFY2(problems.isEmpty(), qPrintable(QStringLiteral("%1 layout problems, listed above").arg(problems.size())));
}

void TestMainWindow::fliesTheDefaultMissionAndRecordsIt()
{
    OPEN_STATION(s, db());
    const qint64 run = s.controller->runId();
    QVERIFY(run > 0);

    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    AUTHORISE_AND_TAKE_OFF(s);
    WAIT_ALL(s, FlightState::Hovering, 10000);
    CLICK(s, "goToFormationButton");
    WAIT_ALL(s, FlightState::InFormation, 2000);
    // The metrics average the deviation over 10 s after T_f (<= 6 s): stay that long.
    QTest::qWait(13000);
    QVERIFY2(s.all(FlightState::InFormation), qPrintable(s.states()));
    for (int row = 0; row < 4; ++row) {
        const QString error = s.cell(row, ui::SwarmTableModel::TargetError);
        QVERIFY2(error.endsWith(QStringLiteral(" cm")) && error.chopped(3).toDouble() < 5.0, qPrintable(error));
        QCOMPARE(s.cell(row, ui::SwarmTableModel::State), QStringLiteral("in formation"));
    }

    // The workspace's views are fed: the scene shows the drones where the engine has them, the
    // live plots have the flight so far.
    auto *workspace = s.window->findChild<ui::Workspace *>();
    QVERIFY(workspace);
    QCOMPARE(workspace->scene()->model().droneCount(), 4);
    for (int i = 0; i < 4; ++i) {
        const ui::SceneDrone &drone = workspace->scene()->model().drone(i);
        QCOMPARE(drone.state, FlightState::InFormation);
        QVERIFY((drone.position - s.controller->snapshot().drones[static_cast<std::size_t>(i)].estimate.position).norm() < 0.05);
    }
    QVERIFY(workspace->plots()->graph(ui::PlotSeries::PositionZ, 0)->dataCount() > 100);

    CLICK(s, "landButton");
    WAIT_ALL(s, FlightState::Landed, 15000);
    // Landed, the links are up: Connect is off and says so, Disconnect is on.
    QTRY_VERIFY(!s.find("connectButton")->isEnabled());
    QVERIFY2(s.find("connectButton")->toolTip().contains(QStringLiteral("link up")), qPrintable(s.find("connectButton")->toolTip()));
    QVERIFY(s.find("disconnectButton")->isEnabled());
    // Every transition reached the event log.
    auto *events = s.find<QTableView>("eventTable");
    QVERIFY(events);
    int landed = 0;
    for (int row = 0; row < events->model()->rowCount(); ++row)
        landed += events->model()->index(row, 2).data().toString() == QStringLiteral("state.landed") ? 1 : 0;
    QCOMPARE(landed, 4);

    // The sortie ends at the landing: the run's metrics are shown while the session still runs,
    // under the checklist and in the runs browser, not only when the simulation restarts.
    auto *sortie = s.find<QLabel>("sortieSummary");
    QVERIFY(sortie);
    QTRY_VERIFY_WITH_TIMEOUT(sortie->isVisible(), 3000);
    QVERIFY2(sortie->text().contains(QStringLiteral("T_f ")) && sortie->text().contains(QStringLiteral("all landed: yes")),
        qPrintable(sortie->text()));
    QVERIFY(s.controller->running());
    QTRY_VERIFY_WITH_TIMEOUT(workspace->runs()->metrics(run).has_value(), 10000);
    QVERIFY(!workspace->runs()->metrics(run)->episodes.empty());

    s.controller->stop();
    Result<log::RunReader> reader = log::RunReader::open(db());
    QVERIFY2(reader, qPrintable(reader ? QString() : reader.error().toString()));
    Result<log::RunMetrics> metrics = log::computeRunMetrics(reader.value(), run);
    QVERIFY2(metrics, qPrintable(metrics ? QString() : metrics.error().toString()));
    QCOMPARE(metrics->status, log::RunStatus::Finished);
    QVERIFY(metrics->allLanded);
    // On failure, every episode as the metrics split the run: where a flake comes from.
    QStringList episodes;
    for (const log::FormationEpisode &e : metrics->episodes)
        episodes << QStringLiteral("%1-%2 s, %3 ticks, T_f %4, mean %5 m")
                        .arg(e.start).arg(e.end).arg(e.ticks)
                        .arg(e.timeToFormation ? QString::number(*e.timeToFormation) : QStringLiteral("none"))
                        .arg(e.meanDeviation);
    QVERIFY(!metrics->episodes.empty());
    const log::FormationEpisode &episode = metrics->episodes.front();
    QVERIFY2(episode.timeToFormation, qPrintable(episodes.join(QStringLiteral("; "))));
    QVERIFY2(*episode.timeToFormation <= 6.0, qPrintable(QString::number(*episode.timeToFormation)));
    QVERIFY2(episode.meanDeviation < 0.02,
        qPrintable(QStringLiteral("%1 m (T_f %2 s)").arg(episode.meanDeviation).arg(*episode.timeToFormation)));
    // No safety rule fired. A loop stall is a safety event too, but on a loaded test machine the
    // real-time loop may miss its ticks (the scheduler's doing, not the flight's): that one alone
    // is allowed here.
    const auto stored = reader.value().events(run);
    QVERIFY(stored);
    QStringList safety;
    for (const log::EventRecord &e : stored.value()) {
        if (e.isSafety() && e.kind != QLatin1String("engine.loop_stall"))
            safety << e.kind + QStringLiteral(": ") + e.message;
    }
    QVERIFY2(safety.isEmpty(), qPrintable(safety.join(QStringLiteral("; "))));

    // The runs browser lists the finished run with the same metrics.
    ui::RunsBrowser *runs = workspace->runs();
    QCOMPARE(runs->database(), db());
    QTRY_VERIFY_WITH_TIMEOUT(runs->metrics(run).has_value(), 10000);
    QCOMPARE(runs->metrics(run)->episodes.front().timeToFormation, episode.timeToFormation);
    QCOMPARE(runs->metrics(run)->episodes.front().meanDeviation, episode.meanDeviation);
}

void TestMainWindow::emergencyStop_data()
{
    QTest::addColumn<int>("state");
    QTest::addColumn<QString>("trigger"); // button, space, escape, space-in-text-field, escape-in-dialog
    QTest::addRow("ready, button") << static_cast<int>(FlightState::Ready) << QStringLiteral("button");
    QTest::addRow("ready, Esc") << static_cast<int>(FlightState::Ready) << QStringLiteral("escape");
    QTest::addRow("taking off, Space") << static_cast<int>(FlightState::TakingOff) << QStringLiteral("space");
    QTest::addRow("hovering, Space in the filter field") << static_cast<int>(FlightState::Hovering) << QStringLiteral("space-in-text-field");
    QTest::addRow("in formation, Esc") << static_cast<int>(FlightState::InFormation) << QStringLiteral("escape");
    QTest::addRow("in formation, Esc in the settings dialog") << static_cast<int>(FlightState::InFormation)
                                                              << QStringLiteral("escape-in-dialog");
    QTest::addRow("landing, button") << static_cast<int>(FlightState::Landing) << QStringLiteral("button");
}

void TestMainWindow::emergencyStop()
{
    QFETCH(int, state);
    QFETCH(QString, trigger);
    const auto target = static_cast<FlightState>(state);
    OPEN_STATION(s, db());

    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    int flying = 4;
    if (target != FlightState::Ready) {
        if (target == FlightState::Hovering) {
            // A drone left out of the flight stays on the ground, and is stopped all the same.
            auto *table = s.find<QTableView>("swarmTable");
            QVERIFY(table->model()->setData(table->model()->index(3, ui::SwarmTableModel::Fly), Qt::Unchecked, Qt::CheckStateRole));
            flying = 3;
        }
        AUTHORISE_AND_TAKE_OFF(s);
        const FlightState climbed = target == FlightState::TakingOff ? FlightState::TakingOff : FlightState::Hovering;
        QTRY_VERIFY2_WITH_TIMEOUT(s.count(climbed) == flying, qPrintable(s.states()), 10000);
        if (target == FlightState::Hovering)
            QCOMPARE(s.count(FlightState::Ready), 1);
    }
    if (target == FlightState::TakingOff)
        QTest::qWait(300); // off the floor
    if (target == FlightState::InFormation || target == FlightState::Landing) {
        CLICK(s, "goToFormationButton");
        WAIT_ALL(s, FlightState::InFormation, 2000);
        QTest::qWait(1000);
    }
    if (target == FlightState::Landing) {
        CLICK(s, "landButton");
        WAIT_ALL(s, FlightState::Landing, 1000);
        QTest::qWait(300); // on the way down
    }
    QVERIFY2(s.count(target) == flying, qPrintable(s.states()));

    if (trigger == QLatin1String("button")) {
        QTest::mouseClick(s.find("emergencyStopButton"), Qt::LeftButton);
    } else if (trigger == QLatin1String("space-in-text-field")) {
        // A text field with focus would type the space; the stop key must win anyway.
        auto *filter = s.find<QLineEdit>("eventFilterEdit");
        filter->setFocus();
        QTRY_VERIFY(filter->hasFocus());
        QTest::keyClick(filter, Qt::Key_Space);
        QVERIFY(filter->text().isEmpty());
    } else if (trigger == QLatin1String("escape-in-dialog")) {
        // A modal dialog is open in flight: Esc stops the swarm instead of closing the dialog.
        QCOMPARE(dialogSurvivesEscape(s.window->findChild<QAction *>(QStringLiteral("controllerSettingsAction"))),
                 std::optional<bool>(true));
    } else {
        QWidget *focus = QApplication::focusWidget() ? QApplication::focusWidget() : s.window.get();
        QTest::keyClick(focus, trigger == QLatin1String("space") ? Qt::Key_Space : Qt::Key_Escape);
    }
    // "Immediately": the next tick after the next 30 Hz poll, well inside half a second.
    QTRY_VERIFY2_WITH_TIMEOUT(s.all(FlightState::Emergency), qPrintable(s.states()), 500);
    QTRY_COMPARE(s.cell(0, ui::SwarmTableModel::State), QStringLiteral("EMERGENCY STOP"));
    // After an emergency stop the firmware is locked: a restart is how the swarm comes back
    // (tst_preflightrecovery flies it again); take off must wait for it.
    QTRY_VERIFY(s.find("restartDronesButton")->isEnabled());
    QVERIFY(!s.find("takeOffButton")->isEnabled());
    QVERIFY2(s.window->statusBar()->currentMessage().contains(QStringLiteral("Restart drones")), qPrintable(s.window->statusBar()->currentMessage()));
}

void TestMainWindow::survivesRestartInFlight()
{
    OPEN_STATION(s, db());
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);

    // Links up: Connect is off and says why; Disconnect closes them, and the station then sends
    // the drones nothing at all.
    QAbstractButton *connectButton = s.find("connectButton");
    QAbstractButton *disconnectButton = s.find("disconnectButton");
    QVERIFY(disconnectButton);
    QTRY_VERIFY(!connectButton->isEnabled());
    QVERIFY2(connectButton->toolTip().contains(QStringLiteral("link up")), qPrintable(connectButton->toolTip()));
    CLICK(s, "disconnectButton");
    WAIT_ALL(s, FlightState::Idle, 1000);
    QTest::qWait(50); // the disconnect's own tick
    const long long sent = s.truth.uplinks(0);
    QTest::qWait(300);
    QCOMPARE(s.truth.uplinks(0), sent);
    QTRY_VERIFY(!disconnectButton->isEnabled());
    QVERIFY2(disconnectButton->toolTip().contains(QStringLiteral("No link is open")), qPrintable(disconnectButton->toolTip()));
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    QVERIFY(s.truth.uplinks(0) > sent);

    AUTHORISE_AND_TAKE_OFF(s);
    QTRY_VERIFY2_WITH_TIMEOUT(s.count(FlightState::TakingOff) == 4, qPrintable(s.states()), 2000);
    QTRY_VERIFY(!disconnectButton->isEnabled());
    QVERIFY2(disconnectButton->toolTip().contains(QStringLiteral("land them first")), qPrintable(disconnectButton->toolTip()));
    const qint64 firstRun = s.controller->runId();
    QCOMPARE(s.window->windowTitle(), QStringLiteral("default — run %1 (simulation) — %2").arg(firstRun).arg(QGuiApplication::applicationDisplayName()));

    // In flight a restart asks first; Cancel leaves the flight alone.
    QAction *restart = s.window->findChild<QAction *>(QStringLiteral("restartAction"));
    QVERIFY(restart);
    QStringList offered;
    QCOMPARE(answerRestart(restart, "cancelRestartButton", &offered), std::optional<bool>(true));
    QCOMPARE(offered, (QStringList{QStringLiteral("Land all, then restart"), QStringLiteral("Restart now"), QStringLiteral("Cancel")}));
    QCOMPARE(s.controller->runId(), firstRun);
    QVERIFY2(s.count(FlightState::TakingOff) == 4, qPrintable(s.states()));

    // "Land all, then restart": the same run until every drone is down, then a fresh one.
    QCOMPARE(answerRestart(restart, "landThenRestartButton"), std::optional<bool>(true));
    QCOMPARE(s.controller->runId(), firstRun);
    QTRY_VERIFY2_WITH_TIMEOUT(s.count(FlightState::Landing) == 4, qPrintable(s.states()), 1000);
    QTRY_VERIFY_WITH_TIMEOUT(s.controller->runId() > firstRun, 10000);
    const qint64 secondRun = s.controller->runId();
    WAIT_ALL(s, FlightState::Idle, 1000);
    for (std::size_t i = 0; i < 4; ++i)
        QVERIFY2(s.truth.height(i) < 0.05, qPrintable(s.heights()));
    QCOMPARE(s.window->windowTitle().count(QGuiApplication::applicationDisplayName()), 1);
    QVERIFY2(s.window->windowTitle().contains(QStringLiteral("run %1").arg(secondRun)), qPrintable(s.window->windowTitle()));

    // The event log keeps the first run's events, under them a separator, then the new run's.
    auto *events = s.find<QTableView>("eventTable");
    int separator = -1, firstTakeOff = -1;
    for (int row = 0; row < events->model()->rowCount(); ++row) {
        const QString message = events->model()->index(row, 3).data().toString();
        if (message == QStringLiteral("— new run %1 —").arg(secondRun))
            separator = row;
        if (firstTakeOff < 0 && events->model()->index(row, 2).data().toString() == QStringLiteral("command.take_off"))
            firstTakeOff = row;
    }
    QVERIFY2(firstTakeOff >= 0 && separator > firstTakeOff, qPrintable(QStringLiteral("take-off row %1, separator row %2").arg(firstTakeOff).arg(separator)));

    // "Restart now" ends a run in flight at once.
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    AUTHORISE_AND_TAKE_OFF(s);
    QTRY_VERIFY2_WITH_TIMEOUT(s.count(FlightState::TakingOff) == 4, qPrintable(s.states()), 2000);
    QCOMPARE(answerRestart(restart, "restartNowButton"), std::optional<bool>(true));
    QVERIFY(s.controller->running());
    QVERIFY(s.controller->runId() > secondRun);
    // A fresh swarm: back on the ground, idle; snapshots keep coming.
    WAIT_ALL(s, FlightState::Idle, 1000);
    const std::uint64_t sequence = s.controller->snapshot().sequence;
    QTRY_VERIFY(s.controller->snapshot().sequence > sequence + 10);
    QCOMPARE(s.cell(0, ui::SwarmTableModel::State), QStringLiteral("idle"));
    QTRY_VERIFY(s.find("connectButton")->isEnabled());

    // Both runs were ended in the store, not left running: the first finished (landed), the
    // second aborted, as its drones were still climbing at the restart, and its last event says so.
    s.controller->stop();
    QVERIFY(!s.controller->running());
    QTRY_VERIFY(!s.find("connectButton")->isEnabled()); // stopped: nothing can be commanded
    QVERIFY2(s.find("connectButton")->toolTip().contains(QStringLiteral("stopped")), qPrintable(s.find("connectButton")->toolTip()));
    Result<log::RunReader> reader = log::RunReader::open(db());
    QVERIFY(reader);
    Result<log::RunSummary> first = reader.value().run(firstRun);
    QVERIFY(first);
    QCOMPARE(first->status, log::RunStatus::Finished); // landed before the restart
    Result<log::RunSummary> second = reader.value().run(secondRun);
    QVERIFY(second);
    QCOMPARE(second->status, log::RunStatus::Aborted);
    const auto stored = reader.value().events(secondRun);
    QVERIFY(stored && !stored.value().empty());
    QCOMPARE(stored.value().back().kind, QStringLiteral("run.aborted"));
    QVERIFY2(stored.value().back().message.contains(QStringLiteral("taking_off")), qPrintable(stored.value().back().message));
}

void TestMainWindow::formationEditorAppliesInFlight()
{
    OPEN_STATION(s, db());
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    AUTHORISE_AND_TAKE_OFF(s);
    WAIT_ALL(s, FlightState::Hovering, 10000);
    CLICK(s, "goToFormationButton");
    WAIT_ALL(s, FlightState::InFormation, 2000);
    QTest::qWait(2000);

    // The editor opens on the session's formation; a line applied from it flies now.
    auto *editor = s.window->findChild<ui::FormationEditor *>();
    QVERIFY(editor);
    QCOMPARE(editor->formation().shape.kind, formation::ShapeKind::Diamond);
    formation::FormationSpec line = editor->formation();
    line.shape = formation::Shape::builtIn(formation::ShapeKind::Line, 0.6);
    editor->setFormation(line);
    CLICK(s, "applyButton");
    QCOMPARE(s.controller->formation().shape.kind, formation::ShapeKind::Line);
    // The references form the line: 4 slots 0.6 m apart span 1.8 m, the closest pair 0.6 m.
    const auto distances = [&] {
        const std::vector<engine::DroneSample> &d = s.controller->snapshot().drones;
        double widest = 0.0, closest = 1e9;
        for (std::size_t i = 0; i < d.size(); ++i) {
            for (std::size_t j = i + 1; j < d.size(); ++j) {
                const double r = (d[i].referencePosition - d[j].referencePosition).norm();
                widest = std::max(widest, r);
                closest = std::min(closest, r);
            }
        }
        return std::pair{widest, closest};
    };
    QTRY_VERIFY2_WITH_TIMEOUT(std::abs(distances().first - 1.8) < 0.01 && std::abs(distances().second - 0.6) < 0.01,
        qPrintable(QStringLiteral("span %1 m, closest %2 m").arg(distances().first).arg(distances().second)), 1000);
    QTRY_VERIFY_WITH_TIMEOUT(s.cell(0, ui::SwarmTableModel::TargetError).chopped(3).toDouble() < 5.0
            && s.cell(3, ui::SwarmTableModel::TargetError).chopped(3).toDouble() < 5.0, 6000);
    QVERIFY2(s.all(FlightState::InFormation), qPrintable(s.states()));
    auto *events = s.find<QTableView>("eventTable");
    bool changed = false;
    for (int row = 0; row < events->model()->rowCount(); ++row) {
        const QString kind = events->model()->index(row, 2).data().toString();
        QVERIFY2(kind != QStringLiteral("command.refused"), qPrintable(events->model()->index(row, 3).data().toString()));
        changed = changed || kind == QStringLiteral("command.change_formation");
    }
    QVERIFY(changed);

    // The move pad's key: the formation's reference point moves 0.1 m along +x.
    const auto centroidX = [&] {
        double x = 0.0;
        for (const engine::DroneSample &d : s.controller->snapshot().drones)
            x += d.referencePosition.x() / 4.0;
        return x;
    };
    const double beforeX = centroidX();
    QTest::keyClick(s.window.get(), Qt::Key_Right);
    QTRY_VERIFY2_WITH_TIMEOUT(std::abs(centroidX() - beforeX - 0.1) < 0.005, qPrintable(QString::number(centroidX() - beforeX)), 3000);

    // Held down, the key moves the formation on while it repeats (as X11 repeats it: a release
    // and a press, both marked auto-repeat, every 40 ms) and stops it when it is let go.
    const double heldFrom = centroidX();
    QWidget *focus = QApplication::focusWidget() ? QApplication::focusWidget() : s.window.get();
    QTest::keyPress(focus, Qt::Key_Right);
    for (int repeat = 0; repeat < 25; ++repeat) {
        QTest::qWait(40);
        QTest::simulateEvent(focus, false, Qt::Key_Right, Qt::NoModifier, QString(), true);
        QTest::simulateEvent(focus, true, Qt::Key_Right, Qt::NoModifier, QString(), true);
    }
    QTest::keyRelease(focus, Qt::Key_Right);
    const double releasedAt = centroidX();
    QVERIFY2(releasedAt - heldFrom > 0.3, qPrintable(QStringLiteral("%1 m in 1 s held").arg(releasedAt - heldFrom)));
    QTest::qWait(500);
    const double stoppedAt = centroidX();
    QTest::qWait(200);
    QCOMPARE(centroidX(), stoppedAt);
    // Braking from the jog speed takes 6 cm; the snapshot lags the engine by up to two polls.
    QVERIFY2(stoppedAt - releasedAt < 0.12, qPrintable(QStringLiteral("%1 m after the release").arg(stoppedAt - releasedAt)));

    // A waypoint: the reference point (the centroid of the references) flies there, and holds.
    const auto centroid = [&] {
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (const engine::DroneSample &d : s.controller->snapshot().drones)
            c += d.referencePosition / 4.0;
        return c;
    };
    const Eigen::Vector3d waypoint(0.5, -0.3, 1.2);
    s.find<QDoubleSpinBox>("waypointX")->setValue(waypoint.x());
    s.find<QDoubleSpinBox>("waypointY")->setValue(waypoint.y());
    s.find<QDoubleSpinBox>("waypointZ")->setValue(waypoint.z());
    CLICK(s, "goToPointButton");
    Eigen::Vector3d last = centroid();
    const auto heldAtWaypoint = [&] { // the leg is over once the reference stops moving
        const Eigen::Vector3d now = centroid();
        const bool held = now == last && (now - waypoint).norm() < 1e-6;
        last = now;
        return held;
    };
    QTRY_VERIFY2_WITH_TIMEOUT(heldAtWaypoint(), qPrintable(QString::number((centroid() - waypoint).norm())), 8000);
    QVERIFY2(s.all(FlightState::InFormation), qPrintable(s.states()));

    // A trajectory primitive from the flight controls: the formation flies the mission's
    // figure-eight (from its centre, where the formation is), without a refused command.
    const Eigen::Vector3d before = centroid();
    CLICK(s, "figureEightButton");
    QTRY_VERIFY_WITH_TIMEOUT((centroid() - before).norm() > 0.1, 3000);
    QCOMPARE(centroid().z(), before.z());
    QVERIFY2(s.all(FlightState::InFormation), qPrintable(s.states()));
    for (int row = 0; row < events->model()->rowCount(); ++row)
        QVERIFY2(events->model()->index(row, 2).data().toString() != QStringLiteral("command.refused"),
            qPrintable(events->model()->index(row, 3).data().toString()));
    QAbstractButton *eight = s.find("figureEightButton");
    QVERIFY(eight->isEnabled());

    // A waypoint outside the geofence (±3 m) is refused by the engine, which says why.
    s.find<QDoubleSpinBox>("waypointX")->setValue(9.0);
    CLICK(s, "goToPointButton");
    const auto refusedWaypoint = [&] {
        for (int row = 0; row < events->model()->rowCount(); ++row) {
            if (events->model()->index(row, 2).data().toString() == QStringLiteral("command.refused"))
                return events->model()->index(row, 3).data().toString();
        }
        return QString();
    };
    QTRY_VERIFY2(refusedWaypoint().contains(QStringLiteral("outside the geofence")), qPrintable(refusedWaypoint()));
    QVERIFY2(s.all(FlightState::InFormation), qPrintable(s.states()));
}

/// Opens the controller settings from the menu action, sets one field and accepts; false when
/// the dialog or the field was not found or OK was off.
static bool editControllerSetting(QAction *settings, const char *field, const QString &value)
{
    bool edited = false;
    // A timer of this scope: it cannot fire after the captured locals are gone.
    QTimer inDialog;
    inDialog.setSingleShot(true);
    inDialog.callOnTimeout([&] {
        auto *dialog = qobject_cast<ui::ControllerSettingsDialog *>(QApplication::activeModalWidget());
        if (!dialog)
            return;
        auto *edit = dialog->findChild<QLineEdit *>(QLatin1String(field));
        auto *ok = dialog->findChild<QAbstractButton *>(QStringLiteral("okButton"));
        if (!edit || !ok) {
            dialog->reject();
            return;
        }
        edit->setText(value);
        edited = ok->isEnabled();
        QTest::mouseClick(ok, Qt::LeftButton);
    });
    inDialog.start(300);
    settings->trigger();
    return edited;
}

void TestMainWindow::controllerSettingsApplyLive()
{
    Station s(db());
    QVERIFY(s.started);
    std::vector<engine::EngineEvent> events;
    connect(s.controller.get(), &ui::SessionController::eventsArrived, this,
        [&events](const std::vector<engine::EngineEvent> &arrived) { events.insert(events.end(), arrived.begin(), arrived.end()); });
    const auto lastSetController = [&events]() -> QString {
        for (auto it = events.rbegin(); it != events.rend(); ++it) {
            if (it->kind == QLatin1String("command.set_controller"))
                return it->message;
        }
        return {};
    };
    QAction *settings = s.window->findChild<QAction *>(QStringLiteral("controllerSettingsAction"));
    QVERIFY(settings);
    QTRY_VERIFY(settings->isEnabled());
    const qint64 run = s.controller->runId();
    const double zeta = s.controller->mission().controller.cgmres.zeta;

    // On the ground: the same run, the engine keeps them for the next go-to-formation.
    QVERIFY(editControllerSetting(settings, "zeta", QString::number(zeta / 2.0)));
    QCOMPARE(s.controller->mission().controller.cgmres.zeta, zeta / 2.0);
    QCOMPARE(s.controller->runId(), run);
    QTRY_VERIFY2(lastSetController().contains(QStringLiteral("next go-to-formation")), qPrintable(lastSetController()));

    // In formation: applied at once, and the formation flies on.
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    AUTHORISE_AND_TAKE_OFF(s);
    WAIT_ALL(s, FlightState::Hovering, 10000);
    CLICK(s, "goToFormationButton");
    WAIT_ALL(s, FlightState::InFormation, 2000);
    QVERIFY(settings->isEnabled());
    QVERIFY(editControllerSetting(settings, "horizonSteps", QStringLiteral("15")));
    QTRY_VERIFY2(lastSetController().contains(QStringLiteral("live")), qPrintable(lastSetController()));
    QVERIFY2(lastSetController().contains(QStringLiteral("N 15")), qPrintable(lastSetController()));
    QTest::qWait(2000);
    QVERIFY2(s.all(FlightState::InFormation), qPrintable(s.states()));
    for (const engine::EngineEvent &e : events)
        QVERIFY2(e.kind != QLatin1String("command.refused"), qPrintable(e.message));
    QCOMPARE(s.controller->runId(), run);

    // A new mission restarts the simulation: not in flight.
    QAction *open = s.window->findChild<QAction *>(QStringLiteral("openMissionAction"));
    QVERIFY(open && !open->isEnabled());
}

void TestMainWindow::hardwareSetupScansAndTestsTheMocapServer()
{
    Station s(db());
    QVERIFY(s.started);
    CLICK(s, "hardwareSetupButton");
    auto *dialog = s.window->findChild<ui::HardwareSetupDialog *>(QStringLiteral("hardwareSetupDialog"));
    QVERIFY(dialog);
    QTRY_VERIFY(dialog->isVisible());
    QVERIFY(!dialog->isModal()); // the stop button stays clickable
    const auto cell = [dialog](int row, int column) {
        return dialog->findChild<QTableWidget *>(QStringLiteral("hardwareDroneTable"))->item(row, column)->text();
    };

    // The real libusb scan: this machine has no Crazyradio, so the mission's dongle 0 is missing.
    QTest::mouseClick(dialog->findChild<QAbstractButton *>(QStringLiteral("radioScanButton")), Qt::LeftButton);
    const QString scan = dialog->findChild<QLabel *>(QStringLiteral("radioScanResult"))->text();
    QVERIFY2(scan.startsWith(QStringLiteral("No Crazyradio found")), qPrintable(scan));
    QCOMPARE(cell(0, 2), QStringLiteral("no dongle 0"));

    // A bad address is refused before any packet, naming the setting.
    auto *server = dialog->findChild<QLineEdit *>(QStringLiteral("mocapServerEdit"));
    auto *result = dialog->findChild<QLabel *>(QStringLiteral("mocapProbeResult"));
    auto *test = dialog->findChild<QAbstractButton *>(QStringLiteral("mocapTestButton"));
    server->setText(QString());
    QTest::mouseClick(test, Qt::LeftButton);
    QVERIFY2(result->text().contains(QStringLiteral("server address")), qPrintable(result->text()));

    // An emulated Motive on loopback streaming rigid bodies 1-3 at 120 Hz, unicast.
    mocap::test::FakeMotiveServer motive(mocap::test::FakeMotiveServer::Options{});
    server->setText(QStringLiteral("127.0.0.1"));
    dialog->findChild<QLineEdit *>(QStringLiteral("mocapLocalEdit"))->setText(QStringLiteral("127.0.0.1"));
    dialog->findChild<QComboBox *>(QStringLiteral("mocapTransportCombo"))->setCurrentIndex(1);
    dialog->findChild<QSpinBox *>(QStringLiteral("mocapCommandPort"))->setValue(motive.commandPort());
    dialog->findChild<QSpinBox *>(QStringLiteral("mocapDataPort"))->setValue(0);
    dialog->mocap()->setListenTime(std::chrono::milliseconds(500));
    QTest::mouseClick(test, Qt::LeftButton);
    QVERIFY(!test->isEnabled()); // the probe runs off the GUI thread
    QTRY_VERIFY_WITH_TIMEOUT(test->isEnabled(), 5000);
    QVERIFY2(result->text().contains(QStringLiteral("rigid bodies 1, 2, 3")), qPrintable(result->text()));
    QVERIFY2(result->text().contains(QStringLiteral("unicast")), qPrintable(result->text()));
    QCOMPARE(cell(0, 3), QStringLiteral("1 · streamed"));
    QCOMPARE(cell(3, 3), QStringLiteral("4 · not streamed"));
    dialog->close();

    // The server settings are there at the next start.
    QSettings settings;
    QCOMPARE(settings.value(QStringLiteral("hardware/mocapCommandPort")).toInt(), static_cast<int>(motive.commandPort()));
    QVERIFY(settings.value(QStringLiteral("hardware/mocapUnicast")).toBool());
}

void TestMainWindow::hardwareBackendSaysWhatIsMissing()
{
    Station s(db());
    QVERIFY(s.started);
    auto *backend = s.find<QComboBox>("backendCombo");
    QTRY_VERIFY(backend->isEnabled());
    const qint64 simulatedRun = s.controller->runId();

    // This machine has no Crazyradio: the hardware session cannot open dongle 0, the error box
    // says so, and the window is back on a fresh simulated run.
    QString shown;
    QTimer inDialog;
    inDialog.setSingleShot(true);
    inDialog.callOnTimeout([&shown] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        if (!box)
            return;
        shown = box->text();
        box->accept();
    });
    inDialog.start(300);
    emit backend->activated(1); // what picking "Hardware" in the list emits
    QVERIFY2(shown.contains(QStringLiteral("radio://0/80/2M/E7E7E7E701")), qPrintable(shown));
    QVERIFY2(shown.contains(QStringLiteral("Crazyradio")), qPrintable(shown));
    QVERIFY2(shown.contains(QStringLiteral("The simulation runs again")), qPrintable(shown));
    QCOMPARE(s.controller->backend(), ui::SessionBackend::Simulation);
    QVERIFY(s.controller->running());
    QVERIFY(s.controller->runId() > simulatedRun);
    QCOMPARE(backend->currentIndex(), 0);

    // In flight the backend cannot change.
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    AUTHORISE_AND_TAKE_OFF(s);
    QTRY_VERIFY(!backend->isEnabled());
    QVERIFY2(backend->toolTip().contains(QStringLiteral("land first")), qPrintable(backend->toolTip()));
}

void TestMainWindow::groundKeysKeepTheirMeaning()
{
    OPEN_STATION(s, db());
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);

    // On the ground a text field types its space, and a dialog closes on Esc: nothing stops.
    auto *filter = s.find<QLineEdit>("eventFilterEdit");
    filter->setFocus();
    QTRY_VERIFY(filter->hasFocus());
    QTest::keyClick(filter, Qt::Key_A);
    QTest::keyClick(filter, Qt::Key_Space);
    QTest::keyClick(filter, Qt::Key_B);
    QCOMPARE(filter->text(), QStringLiteral("a b"));
    QCOMPARE(dialogSurvivesEscape(s.window->findChild<QAction *>(QStringLiteral("controllerSettingsAction"))),
             std::optional<bool>(false));
    QTest::qWait(300);
    QVERIFY2(s.all(FlightState::Ready), qPrintable(s.states()));
}

void TestMainWindow::badMissionFileIsShown()
{
    Station s(db());
    QVERIFY(s.started);
    const QString path = testFile(QStringLiteral("bad-mission.json"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    QJsonObject bad = mission::Mission::builtInDefault().toJsonObject();
    bad.insert(QStringLiteral("formation"), QJsonObject{{QStringLiteral("shape"), QStringLiteral("hexagram")}});
    file.write(QJsonDocument(bad).toJson());
    file.close();

    QString shown;
    QTimer::singleShot(200, this, [&] {
        if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
            shown = box->text();
            box->accept();
        }
    });
    QVERIFY(!s.window->openMission(path));
    QVERIFY2(shown.contains(path) && shown.contains(QStringLiteral("formation.shape")), qPrintable(shown));
    QVERIFY(s.controller->running()); // the swarm the operator had goes on
    QCOMPARE(s.controller->mission().name, QStringLiteral("default"));
}

void TestMainWindow::remembersTheTakeOffHeight()
{
    {
        Station s(db());
        auto *height = s.find<QDoubleSpinBox>("takeOffHeight");
        QVERIFY(height);
        QCOMPARE(height->value(), 1.0);
        height->setValue(1.3);
        QVERIFY(QTest::qWaitForWindowExposed(s.window.get()));
        s.window->findChild<QDockWidget *>(QStringLiteral("eventLogDock"))->hide();
        s.window->resize(1400, 900);
        s.window->close();
    }
    Station again(db());
    QCOMPARE(again.find<QDoubleSpinBox>("takeOffHeight")->value(), 1.3);
    QVERIFY(again.window->findChild<QDockWidget *>(QStringLiteral("eventLogDock"))->isHidden());
    // The layout comes back; the emergency stop is never part of what can be hidden.
    QVERIFY(again.find("emergencyStopButton")->isVisible());
}

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"

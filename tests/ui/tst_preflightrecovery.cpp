// Issue 11's scenario through the real window, judged on what the simulated drones physically did
// (true heights and motor commands, tests/ui/Station.h), not on the engine's labels: an
// emergency stop in flight, the locked firmware shown and keeping the swarm on the ground, the
// operator's restart, and a second flight in the same program; and the abort levels hold, land
// and stop, for every drone and for the selected one.

#include "Station.h"

#include "main/FlightStateStyle.h"
#include "main/SwarmTableModel.h"

#include <QBrush>
#include <QStatusBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTreeWidget>

using namespace swarm;
using engine::FlightState;
using testing::Station;

namespace {

const QString kLocked = QStringLiteral("locked: restart the drone");
constexpr int kDrones = 4;          // the default mission's
constexpr double kHover = 1.0;      // m, the take-off height (FlightControls' default)
constexpr double kStopWithin = 0.020; // s of world time from the emergency-stop packet (issue 11)

/// The checklist line `check` of `drone` (by name), or nullptr.
QTreeWidgetItem *checklistLine(const Station &s, const QString &drone, const QString &check)
{
    auto *tree = s.find<QTreeWidget>("preflightTree");
    if (!tree)
        return nullptr;
    for (int i = 0; i < tree->topLevelItemCount(); ++i) {
        QTreeWidgetItem *row = tree->topLevelItem(i);
        if (row->text(0) != drone)
            continue;
        for (int j = 0; j < row->childCount(); ++j) {
            if (row->child(j)->text(0) == check)
                return row->child(j);
        }
    }
    return nullptr;
}

bool lineShows(const Station &s, const QString &drone, const QString &check, const QString &text, const QColor &colour)
{
    QTreeWidgetItem *line = checklistLine(s, drone, check);
    return line && line->text(2).contains(text) && line->background(0).color() == colour;
}

/// Kinds of the events in the event log, for "the command was sent".
int eventsOfKind(const Station &s, const QString &kind)
{
    auto *events = s.find<QTableView>("eventTable");
    int n = 0;
    for (int row = 0; row < events->model()->rowCount(); ++row)
        n += events->model()->index(row, 2).data().toString() == kind ? 1 : 0;
    return n;
}

bool allAbove(const Station &s, double z)
{
    for (int i = 0; i < kDrones; ++i) {
        if (s.truth.height(static_cast<std::size_t>(i)) < z)
            return false;
    }
    return true;
}

} // namespace

class TestPreflightRecovery : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init() { QSettings().clear(); }
    void emergencyStopLocksUntilRestart();
    void abortLevels_data();
    void abortLevels();

private:
    QTemporaryDir m_dir;
    QString db() const { return m_dir.filePath(QStringLiteral("runs.db")); }
};

void TestPreflightRecovery::initTestCase()
{
    QVERIFY(m_dir.isValid());
    testing::useTestSettings(m_dir.filePath(QStringLiteral("settings")));
}

void TestPreflightRecovery::emergencyStopLocksUntilRestart()
{
    Station s(db());
    QVERIFY(s.started);
    QVERIFY(QTest::qWaitForWindowActive(s.window.get()));
    const qint64 run = s.controller->runId();
    const QStringList names{QStringLiteral("cf1"), QStringLiteral("cf2"), QStringLiteral("cf3"), QStringLiteral("cf4")};

    // Before any report the supervisor is unknown, not guessed.
    QCOMPARE(s.cell(0, ui::SwarmTableModel::Supervisor), QStringLiteral("unknown"));
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(lineShows(s, names[0], QStringLiteral("supervisor"), QStringLiteral("ready to fly"), ui::passedColour()), 3000);
    AUTHORISE_AND_TAKE_OFF(s);
    WAIT_ALL(s, FlightState::Hovering, 10000);
    QTRY_VERIFY2_WITH_TIMEOUT(allAbove(s, 0.9 * kHover), qPrintable(s.heights()), 3000);

    // The emergency stop in flight: every true motor command is 0 within 20 ms of the packet.
    QTest::mouseClick(s.find("emergencyStopButton"), Qt::LeftButton);
    WAIT_ALL(s, FlightState::Emergency, 500);
    QTest::qWait(300);
    for (std::size_t i = 0; i < kDrones; ++i) {
        const double sent = s.truth.emergencyStopAt(i);
        QVERIFY2(sent != testing::WorldTruth::kNever, qPrintable(names[static_cast<qsizetype>(i)]));
        QCOMPARE(s.truth.motorMax(i), 0);
        QVERIFY2(s.truth.lastSpinning(i) < sent + kStopWithin,
            qPrintable(QStringLiteral("%1: motors ran %2 ms after the emergency-stop packet")
                           .arg(names[static_cast<qsizetype>(i)]).arg(1000.0 * (s.truth.lastSpinning(i) - sent))));
    }

    // The firmware is locked, and the window says so: the swarm table, the checklist in red, the
    // status bar pointing at Restart.
    for (int i = 0; i < kDrones; ++i)
        QTRY_COMPARE_WITH_TIMEOUT(s.cell(i, ui::SwarmTableModel::Supervisor), kLocked, 3000);
    auto *table = s.find<QTableView>("swarmTable");
    QCOMPARE(table->model()->index(0, ui::SwarmTableModel::Supervisor).data(Qt::BackgroundRole).value<QBrush>().color(), ui::failedColour());
    QTRY_VERIFY(lineShows(s, names[0], QStringLiteral("supervisor"), kLocked, ui::failedColour()));
    QVERIFY2(s.window->statusBar()->currentMessage().contains(QStringLiteral("Restart drones")), qPrintable(s.window->statusBar()->currentMessage()));
    for (std::size_t i = 0; i < kDrones; ++i) // fell to the floor
        QTRY_VERIFY2_WITH_TIMEOUT(s.truth.height(i) < 0.05, qPrintable(s.heights()), 3000);

    // Connecting again does not unlock it: the full checklist fails its supervisor line, nothing
    // can be authorised, and Take off is refused with that reason.
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    for (const QString &name : names)
        QTRY_VERIFY_WITH_TIMEOUT(lineShows(s, name, QStringLiteral("supervisor"), kLocked, ui::failedColour()), 3000);
    QTest::qWait(1000); // a checklist would have passed by now
    QAbstractButton *authorise = s.find("authoriseButton");
    QAbstractButton *takeOff = s.find("takeOffButton");
    QVERIFY(!authorise->isEnabled());
    QVERIFY2(authorise->toolTip().contains(QStringLiteral("supervisor: ") + kLocked), qPrintable(authorise->toolTip()));
    QVERIFY(!takeOff->isEnabled());
    QVERIFY2(takeOff->toolTip().contains(QStringLiteral("supervisor: ") + kLocked), qPrintable(takeOff->toolTip()));
    // The Run menu's take off is the same action: a key press cannot slip past it either.
    QTest::keyClick(s.window.get(), Qt::Key_T, Qt::ControlModifier);
    QTest::qWait(500);
    QVERIFY2(s.all(FlightState::Ready), qPrintable(s.states()));
    for (std::size_t i = 0; i < kDrones; ++i) {
        QVERIFY2(s.truth.height(i) < 0.05, qPrintable(s.heights()));
        QCOMPARE(s.truth.motorMax(i), 0);
    }

    // The operator restarts the drones: the simulated firmware reboots, the engine reconnects
    // them, they pass the checklist, are authorised and fly again, in the same run.
    CLICK(s, "restartDronesButton");
    for (std::size_t i = 0; i < kDrones; ++i)
        QTRY_COMPARE_WITH_TIMEOUT(s.truth.boots(i), 2, 2000);
    WAIT_ALL(s, FlightState::Ready, 6000);
    for (int i = 0; i < kDrones; ++i)
        QTRY_VERIFY2_WITH_TIMEOUT(s.cell(i, ui::SwarmTableModel::Supervisor) == QStringLiteral("ready to fly"),
            qPrintable(s.cell(i, ui::SwarmTableModel::Supervisor)), 3000);
    for (const QString &name : names)
        QTRY_VERIFY_WITH_TIMEOUT(lineShows(s, name, QStringLiteral("supervisor"), QStringLiteral("ready to fly"), ui::passedColour()), 3000);
    AUTHORISE_AND_TAKE_OFF(s);
    WAIT_ALL(s, FlightState::Hovering, 10000);
    QTRY_VERIFY2_WITH_TIMEOUT(allAbove(s, 0.9 * kHover), qPrintable(s.heights()), 3000);
    QVERIFY(s.controller->running());
    QCOMPARE(s.controller->runId(), run);
    QVERIFY(eventsOfKind(s, QStringLiteral("command.restart")) == 1);
}

void TestPreflightRecovery::abortLevels_data()
{
    QTest::addColumn<QString>("button");  // what the operator presses
    QTest::addColumn<bool>("selection");  // on cf2 selected in the swarm table, or every drone
    QTest::addColumn<QString>("command"); // the event the engine logs for it
    QTest::newRow("hold all") << QStringLiteral("holdButton") << false << QStringLiteral("command.hold");
    QTest::newRow("hold selected") << QStringLiteral("holdSelectedButton") << true << QStringLiteral("command.hold");
    QTest::newRow("land all") << QStringLiteral("landButton") << false << QStringLiteral("command.land");
    QTest::newRow("land selected") << QStringLiteral("landSelectedButton") << true << QStringLiteral("command.land");
    QTest::newRow("stop all") << QStringLiteral("stopAllButton") << false << QStringLiteral("command.stop");
    QTest::newRow("stop selected") << QStringLiteral("stopSelectedButton") << true << QStringLiteral("command.stop");
    QTest::newRow("stop selected, Ctrl+Alt+S") << QStringLiteral("Ctrl+Alt+S") << true << QStringLiteral("command.stop");
}

void TestPreflightRecovery::abortLevels()
{
    QFETCH(QString, button);
    QFETCH(bool, selection);
    QFETCH(QString, command);
    const bool hold = command == QLatin1String("command.hold");
    const bool land = command == QLatin1String("command.land");
    const std::size_t target = 1; // cf2
    Station s(db());
    QVERIFY(s.started);
    QVERIFY(QTest::qWaitForWindowActive(s.window.get()));
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    AUTHORISE_AND_TAKE_OFF(s);
    if (hold) {
        // Hold freezes a take-off where it is: press it half-way up.
        QTRY_VERIFY2_WITH_TIMEOUT(s.truth.height(target) > 0.4, qPrintable(s.heights()), 5000);
    } else {
        WAIT_ALL(s, FlightState::Hovering, 10000);
    }
    if (selection) {
        auto *table = s.find<QTableView>("swarmTable");
        table->selectRow(static_cast<int>(target));
    }
    const double heldAt = s.truth.height(target);
    if (button.startsWith(QLatin1String("Ctrl")))
        QTest::keyClick(s.window.get(), Qt::Key_S, Qt::ControlModifier | Qt::AltModifier);
    else
        CLICK(s, qPrintable(button));
    QTRY_COMPARE(eventsOfKind(s, command), 1);

    // What the drones physically do. The others, when only cf2 was meant, keep flying.
    const auto affected = [&](std::size_t i) { return !selection || i == target; };
    if (hold) {
        QTRY_VERIFY2_WITH_TIMEOUT(s.state(static_cast<int>(target)) == FlightState::Hovering, qPrintable(s.states()), 1000);
        // It settles back on the height it had when held (its climb overshoots by some
        // centimetres), and never goes on to the take-off height.
        double highest = 0.0;
        const auto settled = [&] {
            highest = std::max(highest, s.truth.height(target));
            return std::abs(s.truth.height(target) - heldAt) < 0.02;
        };
        QTRY_VERIFY2_WITH_TIMEOUT(settled(), qPrintable(QStringLiteral("held at %1 m, now %2 m").arg(heldAt).arg(s.truth.height(target))), 6000);
        for (int k = 0; k < 10; ++k) {
            QTest::qWait(100);
            QVERIFY2(settled(), qPrintable(QStringLiteral("held at %1 m, now %2 m").arg(heldAt).arg(s.truth.height(target))));
        }
        QVERIFY2(highest < 0.7 * kHover, qPrintable(QString::number(highest)));
        if (selection) {
            // The others went on climbing to the take-off height.
            QTRY_VERIFY2_WITH_TIMEOUT(s.truth.height(0) > 0.9 * kHover, qPrintable(s.heights()), 5000);
        }
        return;
    }
    for (std::size_t i = 0; i < kDrones; ++i) {
        if (!affected(i))
            continue;
        if (land) {
            QTRY_VERIFY2_WITH_TIMEOUT(s.truth.height(i) < 0.05, qPrintable(s.heights()), 10000);
            QTRY_VERIFY2_WITH_TIMEOUT(s.state(static_cast<int>(i)) == FlightState::Landed, qPrintable(s.states()), 3000);
        } else {
            // Stop: motors off at once (two ticks), then on the floor; not locked.
            QTRY_VERIFY_WITH_TIMEOUT(s.truth.motorMax(i) == 0, 50);
            QTRY_VERIFY2_WITH_TIMEOUT(s.truth.height(i) < 0.05, qPrintable(s.heights()), 3000);
        }
        QTRY_COMPARE_WITH_TIMEOUT(s.truth.motorMax(i), 0, 3000);
    }
    for (std::size_t i = 0; i < kDrones; ++i) {
        if (!affected(i))
            QVERIFY2(s.truth.height(i) > 0.9 * kHover && s.truth.motorMax(i) > 0, qPrintable(s.heights()));
    }
    if (!land) {
        // Stop does not lock the firmware: no restart needed (unlike the emergency stop).
        QTest::qWait(500);
        QVERIFY2(s.cell(static_cast<int>(target), ui::SwarmTableModel::Supervisor) != kLocked,
            qPrintable(s.cell(static_cast<int>(target), ui::SwarmTableModel::Supervisor)));
    }
}

QTEST_MAIN(TestPreflightRecovery)
#include "tst_preflightrecovery.moc"

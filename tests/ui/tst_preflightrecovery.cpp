// The first-flight scenario (docs/gui.md) through the real window, judged on what the simulated drones physically did
// (true heights and motor commands, tests/ui/Station.h), not on the engine's labels: an
// emergency stop in flight, the locked firmware shown and keeping the swarm on the ground, the
// operator's restart, and a second flight in the same program; and the abort levels hold, land
// and stop, for every drone and for the selected one.

#include "Station.h"

#include "main/FlightStateStyle.h"
#include "main/SwarmTableModel.h"

#include "vehicle/VehicleParameters.h"

#include <QBrush>
#include <QStatusBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QElapsedTimer>
#include <QMap>

using namespace swarm;
using engine::FlightState;
using testing::Station;

namespace {

const QString kLocked = QStringLiteral("locked: restart the drone");
constexpr int kDrones = 4;          // the default mission's
constexpr double kHover = 1.0;      // m, the take-off height (FlightControls' default)
constexpr double kStopWithin = 0.020; // s of world time from the emergency-stop packet to every motor at 0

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

/// The event log's last lines, "kind: message", for failure messages.
QString lastEvents(const Station &s, int n = 8)
{
    auto *events = s.find<QTableView>("eventTable");
    QStringList lines;
    for (int row = std::max(0, events->model()->rowCount() - n); row < events->model()->rowCount(); ++row)
        lines << QStringLiteral("%1 %2: %3").arg(events->model()->index(row, 1).data().toString(),
            events->model()->index(row, 2).data().toString(), events->model()->index(row, 3).data().toString());
    return lines.join(QLatin1Char('\n'));
}

/// The drone's latest supervisor.info (telemetry, 10 Hz) says it can be armed and is not, so an
/// arming request now is accepted: after a disarm the firmware re-runs its own checks first and
/// reports "cannot be armed" for a moment. Bits 0 and 1: can be armed, armed (docs/engine.md).
bool armable(const Station &s, std::size_t drone)
{
    const engine::EngineSnapshot &snapshot = s.controller->snapshot();
    if (drone >= snapshot.telemetry.size())
        return false;
    const int info = snapshot.telemetry[drone].supervisorState;
    return info >= 0 && (info & 0x1) && !(info & 0x2);
}

bool allAbove(const Station &s, double z)
{
    for (int i = 0; i < kDrones; ++i) {
        if (s.truth.height(static_cast<std::size_t>(i)) < z)
            return false;
    }
    return true;
}

/// Every shortcut of the window's actions once: a key that did two things would do the wrong one.
QString collidingShortcuts(const QMainWindow &window)
{
    QMap<QString, QStringList> owners;
    for (const QAction *action : window.findChildren<QAction *>()) {
        for (const QKeySequence &key : action->shortcuts())
            owners[key.toString()] << action->objectName();
    }
    QStringList collisions;
    for (auto it = owners.cbegin(); it != owners.cend(); ++it) {
        // The Space / Esc stop is an event filter, never an action's shortcut.
        if (it.value().size() > 1 || it.key() == QLatin1String("Space") || it.key() == QLatin1String("Esc"))
            collisions << QStringLiteral("%1: %2").arg(it.key(), it.value().join(QStringLiteral(", ")));
    }
    return collisions.join(QStringLiteral("; "));
}

} // namespace

class TestPreflightRecovery : public testing::StationTest
{
    Q_OBJECT

private slots:
    void emergencyStopLocksUntilRestart();
    void abortLevels_data();
    void abortLevels();
    void failedDroneStaysDownBrushlessArms();
};

void TestPreflightRecovery::emergencyStopLocksUntilRestart()
{
    OPEN_STATION(s, db());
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
    OPEN_STATION(s, db());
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

void TestPreflightRecovery::failedDroneStaysDownBrushlessArms()
{
    // cf2 loses 90 % of its charge on the floor (docs/missions.md, Faults): its battery line fails.
    // cf4 is a Crazyflie 2.1 Brushless, whose firmware spins its motors only once armed.
    constexpr std::size_t failed = 1, brushless = 3;
    mission::Mission mission = mission::Mission::builtInDefault();
    mission::FaultEntry drop;
    drop.kind = mission::FaultEntry::Kind::BatteryDrop;
    drop.target = static_cast<int>(failed);
    drop.start = 0.05;
    drop.value = 0.9;
    mission.faults.push_back(drop);
    const QString vehicle = qEnvironmentVariable("SWARM_RESOURCE_DIR") + QStringLiteral("/vehicles/crazyflie-2.1-brushless.json");
    Result<vehicle::VehicleParameters> parameters = vehicle::VehicleParameters::fromJsonFile(vehicle);
    QVERIFY2(parameters, qPrintable(parameters ? QString() : parameters.error().toString()));
    mission.drones[brushless].vehicle = vehicle;
    mission.drones[brushless].vehicleParameters = parameters.value();
    OPEN_STATION(s, db(), mission);
    QVERIFY2(collidingShortcuts(*s.window).isEmpty(), qPrintable(collidingShortcuts(*s.window)));
    const QStringList names{QStringLiteral("cf1"), QStringLiteral("cf2"), QStringLiteral("cf3"), QStringLiteral("cf4")};
    auto *table = s.find<QTableView>("swarmTable");

    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    // Arm and disarm the Brushless drone from its row: its simulated firmware's own supervisor.
    QTRY_COMPARE_WITH_TIMEOUT(s.cell(static_cast<int>(brushless), ui::SwarmTableModel::Supervisor), QStringLiteral("not armed"), 3000);
    QTRY_VERIFY2_WITH_TIMEOUT(armable(s, brushless), qPrintable(lastEvents(s)), 3000);
    QVERIFY(!s.truth.armed(brushless));
    table->selectRow(static_cast<int>(brushless));
    CLICK(s, "armSelectedButton");
    QTRY_VERIFY2_WITH_TIMEOUT(s.truth.armed(brushless), qPrintable(lastEvents(s)), 2000);
    QTRY_COMPARE_WITH_TIMEOUT(s.cell(static_cast<int>(brushless), ui::SwarmTableModel::Supervisor), QStringLiteral("ready to fly"), 2000);
    QTRY_VERIFY2(s.window->statusBar()->currentMessage().contains(QStringLiteral("cf4: its firmware armed")),
        qPrintable(s.window->statusBar()->currentMessage()));
    CLICK(s, "disarmSelectedButton");
    QTRY_VERIFY_WITH_TIMEOUT(!s.truth.armed(brushless), 2000);
    QTRY_COMPARE(eventsOfKind(s, QStringLiteral("supervisor.disarmed")), 1);
    QTRY_VERIFY2_WITH_TIMEOUT(armable(s, brushless), qPrintable(lastEvents(s)), 3000);

    // The checklist shows cf2's battery line red with its reason, and cf2 failed.
    QTRY_VERIFY_WITH_TIMEOUT(lineShows(s, names[failed], QStringLiteral("battery"), QStringLiteral("at least"), ui::failedColour()), 3000);
    QVERIFY(lineShows(s, names[0], QStringLiteral("battery"), QStringLiteral("at least"), ui::passedColour()));
    // The disarmed Brushless drone passes again once its firmware's checks did (5 Hz checklist).
    QTRY_VERIFY_WITH_TIMEOUT(lineShows(s, names[brushless], QStringLiteral("supervisor"), QStringLiteral("can be armed"), ui::passedColour()), 3000);

    // Authorise (by its key) clears the other three only; the Brushless one is armed by it.
    QTRY_VERIFY_WITH_TIMEOUT(s.find("authoriseButton")->isEnabled(), 3000);
    QTest::keyClick(s.window.get(), Qt::Key_A, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_COMPARE_WITH_TIMEOUT(eventsOfKind(s, QStringLiteral("preflight.authorised")), 3, 2000);
    QCOMPARE(s.controller->snapshot().readiness.at(failed).authorised, false);
    QTRY_VERIFY_WITH_TIMEOUT(s.truth.armed(brushless), 2000);

    // Take off lifts the three; cf2's true height and motors stay at zero all the while.
    CLICK(s, "takeOffButton");
    const auto othersUp = [&] {
        for (std::size_t i = 0; i < kDrones; ++i) {
            if (i != failed && s.truth.height(i) < 0.9 * kHover)
                return false;
        }
        return true;
    };
    QElapsedTimer climb;
    climb.start();
    while (!othersUp() && climb.elapsed() < 10000) {
        QVERIFY2(s.truth.height(failed) < 0.02 && s.truth.motorMax(failed) == 0,
            qPrintable(QStringLiteral("cf2 at %1 m, motor %2").arg(s.truth.height(failed)).arg(s.truth.motorMax(failed))));
        QTest::qWait(50);
    }
    QVERIFY2(othersUp(), qPrintable(s.heights()));
    QCOMPARE(s.state(static_cast<int>(failed)), FlightState::Ready);
    QVERIFY(s.truth.height(failed) < 0.02 && s.truth.motorMax(failed) == 0);

    // Arm is for drones on the ground: not for a flying one.
    QTRY_VERIFY2_WITH_TIMEOUT(s.state(0) == FlightState::Hovering, qPrintable(s.states()), 5000);
    table->selectRow(0);
    QTRY_VERIFY(!s.find("armSelectedButton")->isEnabled());

    // Restart drones (Ctrl+B) reboots the one that is down, cf2, and none in the air.
    QTest::keyClick(s.window.get(), Qt::Key_B, Qt::ControlModifier);
    QTRY_COMPARE_WITH_TIMEOUT(s.truth.boots(failed), 2, 2000);
    for (std::size_t i = 0; i < kDrones; ++i) {
        if (i != failed)
            QCOMPARE(s.truth.boots(i), 1);
    }
}

QTEST_MAIN(TestPreflightRecovery)
#include "tst_preflightrecovery.moc"

// The swarm's state at a glance, driven through the real window on the real-time simulated
// swarm (Station.h): the status line (swarmStatusLine) and the swarm table's State column say
// "converging" after go-to-formation and "in formation" once the drones are within the metrics'
// formation threshold of their slots (judged on the simulated world's true distance); the
// battery cell's charge against the simulated cell's; the health columns fit at 1280x800.

#include "Station.h"

#include "main/FormationConvergence.h"
#include "main/SwarmTableModel.h"

#include <QHeaderView>
#include <QLabel>
#include <QRegularExpression>
#include <QScrollBar>
#include <QTableView>

using namespace swarm;
using namespace swarm::testing;
using engine::FlightState;
using ui::SwarmTableModel;

namespace {

QString statusLine(const Station &s)
{
    auto *line = s.find<QLabel>("swarmStatusLine");
    return line ? line->text() : QStringLiteral("(no swarmStatusLine)");
}

bool allCells(const Station &s, int column, const QString &text)
{
    for (int row = 0; row < 4; ++row) {
        if (s.cell(row, column) != text)
            return false;
    }
    return true;
}

QString cells(const Station &s, int column)
{
    QStringList list;
    for (int row = 0; row < 4; ++row)
        list << s.cell(row, column);
    return list.join(QStringLiteral(", "));
}

QString trueErrors(const Station &s)
{
    QStringList list;
    for (std::size_t i = 0; i < 4; ++i)
        list << QStringLiteral("%1 cm").arg(s.truth.referenceError(i) * 100.0, 0, 'f', 1);
    return list.join(QStringLiteral(", "));
}

} // namespace

class TestSwarmHealth : public StationTest
{
    Q_OBJECT

private slots:
    void saysConvergingThenInFormation();
};

void TestSwarmHealth::saysConvergingThenInFormation()
{
    OPEN_STATION(s, db());
    s.window->resize(1280, 800);
    const double threshold = ui::FormationConvergence::threshold();

    QTRY_VERIFY2(statusLine(s).contains(QStringLiteral("connect next")), qPrintable(statusLine(s)));
    CLICK(s, "connectButton");
    WAIT_ALL(s, FlightState::Ready, 5000);
    QTRY_VERIFY2(statusLine(s).contains(QStringLiteral("4 ready · authorise next")), qPrintable(statusLine(s)));
    AUTHORISE_AND_TAKE_OFF(s);
    QTRY_VERIFY2_WITH_TIMEOUT(statusLine(s).startsWith(QStringLiteral("taking off")), qPrintable(statusLine(s)), 3000);
    WAIT_ALL(s, FlightState::Hovering, 10000);
    QTRY_VERIFY2(statusLine(s).startsWith(QStringLiteral("hovering at 1.00 m")), qPrintable(statusLine(s)));

    CLICK(s, "goToFormationButton");
    WAIT_ALL(s, FlightState::InFormation, 2000);
    // The command is sent; the drones are still on their way to their slots.
    QTRY_VERIFY2_WITH_TIMEOUT(allCells(s, SwarmTableModel::State, QStringLiteral("converging")), qPrintable(cells(s, SwarmTableModel::State)), 500);
    for (std::size_t i = 0; i < 4; ++i)
        QVERIFY2(s.truth.referenceError(i) > threshold, qPrintable(trueErrors(s)));
    QVERIFY2(statusLine(s).contains(QStringLiteral("formation · converging")), qPrintable(statusLine(s)));

    // Each drone turns "in formation" once it is truly within the threshold.
    QTRY_VERIFY2_WITH_TIMEOUT(allCells(s, SwarmTableModel::State, QStringLiteral("in formation")), qPrintable(cells(s, SwarmTableModel::State)), 8000);
    // The snapshot the table shows is up to a GUI poll older than the truth read now, and the
    // drones still close in: the truth must be inside (5 mm for the mocap's noise and latency).
    for (std::size_t i = 0; i < 4; ++i)
        QVERIFY2(s.truth.referenceError(i) < threshold + 0.005, qPrintable(trueErrors(s)));
    QTRY_VERIFY2(statusLine(s).contains(QStringLiteral("formation · in formation")), qPrintable(statusLine(s)));
    QVERIFY2(statusLine(s).contains(QStringLiteral("MPC ok")), qPrintable(statusLine(s)));

    // Battery: the charge the cell shows against the simulated cell's (rounded to 1 %, and the
    // cell drains about 0.2 % a second while the snapshot travels).
    static const QRegularExpression battery(QStringLiteral("^(\\d+) % · (\\d+) (min|s)$"));
    for (int row = 0; row < 4; ++row) {
        const QRegularExpressionMatch m = battery.match(s.cell(row, SwarmTableModel::Battery));
        QVERIFY2(m.hasMatch(), qPrintable(s.cell(row, SwarmTableModel::Battery)));
        const double truth = s.truth.charge(static_cast<std::size_t>(row)) * 100.0;
        QVERIFY2(std::abs(m.captured(1).toDouble() - truth) < 2.0, qPrintable(QStringLiteral("%1 against %2 %").arg(m.captured(1)).arg(truth)));
        QVERIFY(s.cell(row, SwarmTableModel::Link).endsWith(QStringLiteral("% lost")));
    }

    // The health columns show their whole text at 1280x800, without a horizontal scroll bar.
    auto *table = s.find<QTableView>("swarmTable");
    QVERIFY(table);
    QTest::qWait(100);
    QVERIFY2(!table->horizontalScrollBar()->isVisible(), qPrintable(QString::number(table->width())));
    for (int column : {int(SwarmTableModel::State), int(SwarmTableModel::Battery), int(SwarmTableModel::Link), int(SwarmTableModel::TargetError)}) {
        for (int row = 0; row < 4; ++row) {
            const QString text = s.cell(row, column);
            QFont font = table->font();
            font.setBold(column == SwarmTableModel::State);
            const int needed = QFontMetrics(font).horizontalAdvance(text);
            QVERIFY2(table->columnWidth(column) >= needed,
                qPrintable(QStringLiteral("column %1: \"%2\" needs %3 px, has %4").arg(column).arg(text).arg(needed).arg(table->columnWidth(column))));
        }
    }
}

QTEST_MAIN(TestSwarmHealth)
#include "tst_swarmhealth.moc"

// The live plots (issue 5): what each graph holds after synthetic snapshots, the sliding window
// (removeBefore), choosing drones and series through the side panel, pause and resume, the
// time axis, export to PNG and PDF. SWARM_SCREENSHOT_DIR=<dir> also saves
// <dir>/live-plots.png.

#include "SyntheticSwarm.h"

#include "plots/LivePlots.h"
#include "plots/PlotControls.h"
#include "scene/DroneStyle.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <qcustomplot.h>

using namespace swarm;
using namespace swarm::ui;

Q_DECLARE_METATYPE(swarm::ui::PlotSeries)

namespace {

constexpr double kRate = 30.0; // the main window's snapshot rate

/// Appends ticks first..last (inclusive) at 30 Hz; returns the last snapshot.
engine::EngineSnapshot feed(LivePlots &plots, int first, int last)
{
    engine::EngineSnapshot s;
    for (int k = first; k <= last; ++k) {
        s = test::syntheticSnapshot(k / kRate, static_cast<std::uint64_t>(k + 1));
        plots.append(s);
    }
    return s;
}

template <typename T>
T *child(QWidget &w, const char *name)
{
    T *c = w.findChild<T *>(QString::fromLatin1(name));
    if (!c)
        qFatal("no child %s", name);
    return c;
}

QCPGraphData lastPoint(const QCPGraph *g) { return *(g->data()->constEnd() - 1); }

/// The graph's axes (a graph always has them; qFatal tells the compiler so).
QCPAxis &keyAxis(const QCPGraph *g)
{
    QCPAxis *a = g ? g->keyAxis() : nullptr;
    if (!a)
        qFatal("graph without a key axis");
    return *a;
}

QCPAxis &valueAxis(const QCPGraph *g)
{
    QCPAxis *a = g ? g->valueAxis() : nullptr;
    if (!a)
        qFatal("graph without a value axis");
    return *a;
}

} // namespace

class TestLivePlots : public QObject
{
    Q_OBJECT

private slots:
    void graphsHoldEveryTick_data();
    void graphsHoldEveryTick();
    void repeatedTickIgnoredNewRunClears();
    void slidingWindowRemovesOldData();
    void timeAxisSlides();
    void deselectingADroneHidesItsGraphs();
    void choosingSeriesLaysOutPanels();
    void pauseStopsUpdates();
    void exportWritesFiles();
    void screenshot();
};

void TestLivePlots::graphsHoldEveryTick_data()
{
    QTest::addColumn<PlotSeries>("series");
    for (PlotSeries s : kAllPlotSeries)
        QTest::newRow(qPrintable(seriesInfo(s).key)) << s;
}

void TestLivePlots::graphsHoldEveryTick()
{
    QFETCH(PlotSeries, series);
    LivePlots plots;
    plots.setDroneNames(test::syntheticNames());
    plots.setSeriesShown(series, true);
    const engine::EngineSnapshot last = feed(plots, 0, 299); // 10 s
    const SeriesInfo &info = seriesInfo(series);
    if (!info.perDrone) {
        const QCPGraph *g = plots.graph(series, -1);
        QVERIFY(g);
        QCOMPARE(g->data()->size(), 300);
        QCOMPARE(lastPoint(g).key, last.timing.t);
        QCOMPARE(lastPoint(g).value, timingValue(series, last.timing));
        QVERIFY(!plots.graph(series, 0));
        return;
    }
    for (int i = 0; i < 4; ++i) {
        const engine::DroneSample &d = last.drones[static_cast<std::size_t>(i)];
        const QCPGraph *g = plots.graph(series, i);
        QVERIFY(g);
        QCOMPARE(g->data()->size(), 300);
        QCOMPARE(lastPoint(g).key, last.timing.t);
        QCOMPARE(lastPoint(g).value, droneValue(series, d));
        QCOMPARE(g->pen().color(), droneColor(i));
        QCOMPARE(g->objectName(), info.key + QLatin1Char('.') + QString::number(i));
        const QCPGraph *ref = plots.graph(series, i, true);
        QCOMPARE(ref != nullptr, info.hasReference);
        if (ref) {
            QCOMPARE(ref->data()->size(), 300);
            QCOMPARE(lastPoint(ref).value, referenceValue(series, d));
            QCOMPARE(ref->pen().style(), Qt::DashLine);
        }
    }
    // Spot checks of the display units against the snapshot itself.
    const engine::DroneSample &d0 = last.drones[0];
    if (series == PlotSeries::PositionZ)
        QCOMPARE(lastPoint(plots.graph(series, 0)).value, d0.estimate.position.z());
    if (series == PlotSeries::Deviation)
        QCOMPARE(lastPoint(plots.graph(series, 0)).value, (d0.estimate.position - d0.referencePosition).norm());
    if (series == PlotSeries::Thrust)
        QCOMPARE(lastPoint(plots.graph(series, 0)).value, 100.0 * d0.setpoint.thrust / 65535.0);
    if (series == PlotSeries::Roll)
        QCOMPARE(lastPoint(plots.graph(series, 0)).value, double(d0.setpoint.roll));
}

void TestLivePlots::repeatedTickIgnoredNewRunClears()
{
    LivePlots plots;
    const engine::EngineSnapshot last = feed(plots, 0, 59);
    plots.append(last); // the main window polls faster than the engine ticks
    QCOMPARE(plots.graph(PlotSeries::PositionX, 0)->data()->size(), 60);
    // An untracked drone leaves a gap, not a stale value.
    engine::EngineSnapshot lost = test::syntheticSnapshot(2.5, 1000);
    lost.drones[2].tracked = false;
    plots.append(lost);
    QVERIFY(std::isnan(lastPoint(plots.graph(PlotSeries::PositionX, 2)).value));
    QVERIFY(!std::isnan(lastPoint(plots.graph(PlotSeries::PositionX, 1)).value));
    plots.append(test::syntheticSnapshot(0.0, 1)); // a new run starts at t = 0
    QCOMPARE(plots.graph(PlotSeries::PositionX, 0)->data()->size(), 1);
    QCOMPARE(plots.graph(PlotSeries::LoopPeriod, -1)->data()->size(), 1);
}

void TestLivePlots::slidingWindowRemovesOldData()
{
    LivePlots plots;
    child<QSpinBox>(plots, "windowSeconds")->setValue(5);
    QCOMPARE(plots.window(), 5.0);
    const engine::EngineSnapshot last = feed(plots, 0, 300); // 0 .. 10 s
    for (PlotSeries s : {PlotSeries::PositionY, PlotSeries::Thrust, PlotSeries::ControllerTime}) {
        const QCPGraph *g = plots.graph(s, seriesInfo(s).perDrone ? 3 : -1);
        QCOMPARE(g->data()->size(), 151); // t = 5.0 .. 10.0
        QVERIFY(g->data()->constBegin()->key >= last.timing.t - 5.0);
        QCOMPARE(lastPoint(g).key, last.timing.t);
    }
    QCOMPARE(plots.graph(PlotSeries::PositionX, 0, true)->data()->size(), 151);
    // Narrowing the window trims at once; widening it cannot bring old data back.
    child<QSpinBox>(plots, "windowSeconds")->setValue(2); // below the spin box's 5 s minimum
    QCOMPARE(plots.window(), 5.0);
    plots.setWindow(2.0);
    QCOMPARE(plots.graph(PlotSeries::PositionY, 0)->data()->size(), 61);
    plots.setWindow(30.0);
    QCOMPARE(child<QSpinBox>(plots, "windowSeconds")->value(), 30);
    QCOMPARE(plots.graph(PlotSeries::PositionY, 0)->data()->size(), 61);
    // A long flight stays bounded: 60 s more at 30 Hz keeps 30 s of it.
    feed(plots, 301, 301 + 60 * 30);
    const int kept = plots.graph(PlotSeries::PositionY, 0)->data()->size();
    QVERIFY2(kept == 900 || kept == 901, qPrintable(QString::number(kept))); // 30 s at 30 Hz, +-1 by rounding
}

void TestLivePlots::timeAxisSlides()
{
    LivePlots plots;
    plots.resize(1000, 700);
    plots.show();
    const engine::EngineSnapshot last = feed(plots, 0, 450); // 15 s
    plots.advance();
    for (PlotSeries s : kAllPlotSeries) {
        const QCPRange r = keyAxis(plots.graph(s, seriesInfo(s).perDrone ? 0 : -1)).range();
        QCOMPARE(r.upper, last.timing.t);
        QCOMPARE(r.lower, last.timing.t - 30.0);
    }
    // The value axes follow the shown data (z at about 1 m).
    const QCPRange z = valueAxis(plots.graph(PlotSeries::PositionZ, 0)).range();
    QVERIFY(z.contains(1.0));
    QVERIFY(z.size() < 2.0);
}

void TestLivePlots::deselectingADroneHidesItsGraphs()
{
    LivePlots plots;
    plots.setDroneNames(test::syntheticNames());
    feed(plots, 0, 30);
    auto *drones = child<QListWidget>(plots, "droneList");
    QCOMPARE(drones->count(), 4);
    QCOMPARE(drones->item(2)->text(), QStringLiteral("cf3"));
    const int legendBefore = plots.plot()->legend->itemCount();
    drones->item(1)->setCheckState(Qt::Unchecked); // as a click on its box does
    QVERIFY(!plots.isDroneShown(1));
    for (PlotSeries s : kAllPlotSeries) {
        if (!seriesInfo(s).perDrone)
            continue;
        QVERIFY(!plots.graph(s, 1)->visible());
        if (seriesInfo(s).hasReference)
            QVERIFY(!plots.graph(s, 1, true)->visible());
        QVERIFY(plots.graph(s, 0)->visible());
        QVERIFY(plots.graph(s, 3)->visible());
    }
    QCOMPARE(plots.plot()->legend->itemCount(), legendBefore - 1);
    // Data keeps arriving for the hidden drone, so showing it again shows its history.
    feed(plots, 31, 60);
    QCOMPARE(plots.graph(PlotSeries::PositionX, 1)->data()->size(), 61);
    drones->item(1)->setCheckState(Qt::Checked);
    QVERIFY(plots.graph(PlotSeries::PositionX, 1)->visible());
    QCOMPARE(plots.plot()->legend->itemCount(), legendBefore);
    // A fifth drone appears with a row of its own, shown.
    engine::EngineSnapshot five = test::syntheticSnapshot(3.0, 500, 5);
    plots.append(five);
    QCOMPARE(drones->count(), 5);
    QCOMPARE(drones->item(4)->text(), QStringLiteral("drone 4"));
    QVERIFY(plots.graph(PlotSeries::PositionX, 4)->visible());
}

void TestLivePlots::choosingSeriesLaysOutPanels()
{
    LivePlots plots;
    feed(plots, 0, 10);
    auto *series = child<QListWidget>(plots, "seriesList");
    QCOMPARE(series->count(), kPlotSeriesCount);
    QCPLayoutGrid *grid = plots.plot()->plotLayout();
    const auto inLayout = [&](PlotSeries s) {
        QCPAxisRect *rect = nullptr;
        for (int i = 0; i < grid->elementCount(); ++i) {
            if (auto *r = qobject_cast<QCPAxisRect *>(grid->elementAt(i)); r && r->objectName() == seriesInfo(s).key)
                rect = r;
        }
        return rect != nullptr && rect->visible();
    };
    // Default: position x, y, z, deviation and controller time; legend in row 0.
    auto *legendRow = qobject_cast<QCPLayoutGrid *>(grid->element(0, 0));
    QVERIFY(legendRow && legendRow->element(0, 0) == plots.plot()->legend);
    QCOMPARE(grid->rowCount(), 6);
    QVERIFY(inLayout(PlotSeries::PositionX));
    QVERIFY(!inLayout(PlotSeries::Thrust));
    QCOMPARE(keyAxis(plots.graph(PlotSeries::ControllerTime, -1)).label(), QStringLiteral("t [s]"));
    QVERIFY(keyAxis(plots.graph(PlotSeries::PositionX, 0)).label().isEmpty());

    series->item(static_cast<int>(PlotSeries::Thrust))->setCheckState(Qt::Checked);
    series->item(static_cast<int>(PlotSeries::ControllerTime))->setCheckState(Qt::Unchecked);
    QVERIFY(plots.isSeriesShown(PlotSeries::Thrust));
    QVERIFY(inLayout(PlotSeries::Thrust));
    QVERIFY(!inLayout(PlotSeries::ControllerTime));
    QCOMPARE(grid->rowCount(), 6);
    // Thrust is now the lowest panel and carries the time axis.
    QCOMPARE(keyAxis(plots.graph(PlotSeries::Thrust, 0)).label(), QStringLiteral("t [s]"));
    QVERIFY(keyAxis(plots.graph(PlotSeries::ControllerTime, -1)).label().isEmpty());
    // Without a position series the legend drops "measured" and "reference".
    plots.setDroneNames(test::syntheticNames());
    const int withPositions = plots.plot()->legend->itemCount();
    for (PlotSeries s : {PlotSeries::PositionX, PlotSeries::PositionY, PlotSeries::PositionZ})
        plots.setSeriesShown(s, false);
    QCOMPARE(plots.plot()->legend->itemCount(), withPositions - 2);
    QCOMPARE(series->item(static_cast<int>(PlotSeries::PositionY))->checkState(), Qt::Unchecked);
}

void TestLivePlots::pauseStopsUpdates()
{
    LivePlots plots;
    plots.resize(1000, 700);
    plots.show();
    const engine::EngineSnapshot before = feed(plots, 0, 89);
    plots.advance();
    auto *pause = child<QPushButton>(plots, "pauseButton");
    pause->click();
    QVERIFY(plots.isPaused());
    QCOMPARE(pause->text(), QStringLiteral("Resume"));
    QVERIFY(plots.plot()->interactions().testFlag(QCP::iRangeDrag));
    QVERIFY(plots.plot()->interactions().testFlag(QCP::iRangeZoom));

    const engine::EngineSnapshot after = feed(plots, 90, 149);
    plots.advance();
    QCPGraph *x0 = plots.graph(PlotSeries::PositionX, 0);
    QCOMPARE(x0->data()->size(), 90);
    QCOMPARE(lastPoint(x0).key, before.timing.t);
    QCOMPARE(keyAxis(x0).range().upper, before.timing.t); // the picture holds still
    QCOMPARE(plots.pendingTicks(), 60);
    // Panning while paused moves every panel's time axis together.
    keyAxis(x0).moveRange(-1.0);
    QCOMPARE(keyAxis(plots.graph(PlotSeries::ControllerTime, -1)).range().upper, before.timing.t - 1.0);

    pause->click();
    QVERIFY(!plots.isPaused());
    QVERIFY(!plots.plot()->interactions().testFlag(QCP::iRangeDrag));
    QCOMPARE(plots.pendingTicks(), 0);
    QCOMPARE(x0->data()->size(), 150);
    QCOMPARE(lastPoint(x0).key, after.timing.t);
    QCOMPARE(keyAxis(x0).range().upper, after.timing.t);
}

void TestLivePlots::exportWritesFiles()
{
    LivePlots plots;
    plots.resize(1200, 800);
    plots.setDroneNames(test::syntheticNames());
    plots.show();
    feed(plots, 0, 300);
    plots.advance();
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("plots.png"));
    const QString pdf = dir.filePath(QStringLiteral("plots.pdf"));
    QVERIFY(plots.exportPlot(png).ok());
    QVERIFY(plots.exportPlot(pdf).ok());
    const QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), plots.plot()->size());
    QFile f(pdf);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.size() > 1000);
    QVERIFY(f.read(5) == "%PDF-");
    const Status bad = plots.exportPlot(dir.filePath(QStringLiteral("plots.svg")));
    QVERIFY(!bad.ok());
    QVERIFY(bad.error().toString().contains(QStringLiteral(".png or .pdf")));
}

void TestLivePlots::screenshot()
{
    const QString dir = qEnvironmentVariable("SWARM_SCREENSHOT_DIR");
    if (dir.isEmpty())
        QSKIP("set SWARM_SCREENSHOT_DIR to save live-plots.png");
    LivePlots plots;
    plots.resize(1280, 860);
    plots.setDroneNames(test::syntheticNames());
    plots.setSeriesShown(PlotSeries::Thrust, true);
    plots.show();
    feed(plots, 0, 40 * 30);
    plots.advance();
    plots.plot()->replot(QCustomPlot::rpImmediateRefresh);
    QVERIFY(plots.grab().save(QDir(dir).filePath(QStringLiteral("live-plots.png"))));
    // The other panels: commands and the controller's timing (log axis for the residual).
    for (PlotSeries s : kAllPlotSeries)
        plots.setSeriesShown(s, !seriesInfo(s).hasReference && s != PlotSeries::Deviation);
    plots.setDroneShown(2, false);
    feed(plots, 40 * 30 + 1, 40 * 30 + 2);
    plots.advance();
    plots.plot()->replot(QCustomPlot::rpImmediateRefresh);
    QVERIFY(plots.grab().save(QDir(dir).filePath(QStringLiteral("live-plots-commands.png"))));
}

QTEST_MAIN(TestLivePlots)
#include "tst_liveplots.moc"

// The live plots (issues 5 and 12): what each graph holds after synthetic snapshots (battery,
// link quality and loop period included, with the gaps where nothing is known), the sliding
// window (removeBefore), choosing drones and series through the side panel, pause and resume,
// the time axis, the nominal loop period, panels that keep their height and labels that fit in
// a small tab, export to PNG and PDF. SWARM_SCREENSHOT_DIR=<dir> also saves
// <dir>/live-plots.png.

#include "SyntheticSwarm.h"

#include "plots/LivePlots.h"
#include "plots/PlotControls.h"
#include "style/DroneStyle.h"

#include "plots/LegendLineItem.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <qcustomplot.h>

#include <cmath>
#include <functional>

using namespace swarm;
using namespace swarm::ui;

Q_DECLARE_METATYPE(swarm::ui::PlotSeries)

namespace {

constexpr double kRate = 30.0; // the main window's snapshot rate

/// Appends ticks first..last (inclusive) at 30 Hz; returns the last snapshot.
engine::EngineSnapshot feed(LivePlots &plots, int first, int last, int droneCount = 4)
{
    engine::EngineSnapshot s;
    for (int k = first; k <= last; ++k) {
        s = test::syntheticSnapshot(k / kRate, static_cast<std::uint64_t>(k + 1), droneCount);
        plots.append(s);
    }
    return s;
}

/// What a per-drone series must plot for drone i of snapshot s, written out from the snapshot's
/// fields and the units docs/gui.md (Live plots) gives, not through ui/plots' droneValue(): the
/// estimate in m, |estimate - reference| in m, the commands as the setpoint carries them (deg,
/// deg/s), thrust as a percentage of the CRTP 16-bit full scale, battery in V, link quality in %.
/// Only for snapshots where every pose is current and every drone connected (the synthetic swarm's).
double plottedDroneValue(PlotSeries series, const engine::EngineSnapshot &s, int i)
{
    const engine::DroneSample &d = s.drones[static_cast<std::size_t>(i)];
    const engine::DroneTelemetry &telemetry = s.telemetry[static_cast<std::size_t>(i)];
    switch (series) {
    case PlotSeries::PositionX: return d.estimate.position.x();
    case PlotSeries::PositionY: return d.estimate.position.y();
    case PlotSeries::PositionZ: return d.estimate.position.z();
    case PlotSeries::Deviation: {
        const Eigen::Vector3d e = d.estimate.position - d.referencePosition;
        return std::sqrt(e.x() * e.x() + e.y() * e.y() + e.z() * e.z());
    }
    case PlotSeries::Roll: return double(d.setpoint.roll);
    case PlotSeries::Pitch: return double(d.setpoint.pitch);
    case PlotSeries::YawRate: return double(d.setpoint.yawRate);
    case PlotSeries::Thrust: return double(d.setpoint.thrust) / 655.35;
    case PlotSeries::BatteryVoltage: return telemetry.batteryVoltage;
    case PlotSeries::LinkQuality: return telemetry.linkQuality;
    default: qFatal("not a per-drone series");
    }
}

/// The reference a position series draws dashed (m).
double plottedReference(PlotSeries series, const engine::EngineSnapshot &s, int i)
{
    const Eigen::Vector3d &r = s.drones[static_cast<std::size_t>(i)].referencePosition;
    return series == PlotSeries::PositionX ? r.x() : series == PlotSeries::PositionY ? r.y() : r.z();
}

/// A swarm-wide series for snapshot s: controller time and loop period in ms, the residual as
/// is (the synthetic swarm's residual is always > 0, so no gap).
double plottedTimingValue(PlotSeries series, const engine::EngineSnapshot &s)
{
    switch (series) {
    case PlotSeries::ControllerTime: return 1000.0 * s.timing.controllerTime;
    case PlotSeries::Residual: return s.timing.residual;
    case PlotSeries::LoopPeriod: return 1000.0 * s.timing.loopPeriod;
    default: qFatal("not a swarm-wide series");
    }
}

/// Every point of g against the snapshot fed at that tick (feed(): tick k at k / kRate s).
void checkEveryPoint(const QCPGraph *g, const std::function<double(const engine::EngineSnapshot &)> &expected)
{
    int k = 0;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it, ++k) {
        const engine::EngineSnapshot s = test::syntheticSnapshot(k / kRate, static_cast<std::uint64_t>(k + 1));
        QCOMPARE(it->key, s.timing.t);
        QCOMPARE(it->value, expected(s));
    }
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

/// The smallest data area of a panel, as docs/gui.md (Live plots) promises it.
constexpr int kMinimumPanelHeight = 120;

/// Lets the plot lay out, grow to its panels (a queued step) and the scroll area follow.
void settle(LivePlots &plots)
{
    for (int i = 0; i < 4; ++i) {
        plots.advance();
        plots.plot()->replot(QCustomPlot::rpImmediateRefresh);
        QCoreApplication::processEvents();
    }
}

/// The points of a graph as (key, value) pairs, NaN included.
QVector<QPointF> points(const QCPGraph *g)
{
    QVector<QPointF> out;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
        out.push_back(QPointF(it->key, it->value));
    return out;
}

/// Where QCPAxisPainterPrivate puts a left axis' parts: tick labels right-aligned at the tick
/// marks' end, the title rotated and centred on the axis, beyond the widest tick label. Checks
/// from the fonts and the laid-out rects that each lies inside the panel's outer rect, that tick
/// labels are a label's height apart, and that the title does not reach the tick labels.
void verifyValueAxisFits(const QCPAxisRect *rect)
{
    const QCPAxis *a = rect->axis(QCPAxis::atLeft);
    const QRect outer = rect->outerRect();
    const QRect inner = rect->rect();
    const QFontMetrics tickMetrics(a->tickLabelFont());
    const QFontMetrics labelMetrics(a->labelFont());
    const QString where = rect->objectName();
    int widest = 0;
    int shown = 0;
    double previous = std::nan("");
    const QVector<double> ticks = a->tickVector();
    const QVector<QString> labels = a->tickVectorLabels();
    for (qsizetype i = 0; i < ticks.size(); ++i) {
        if (!a->range().contains(ticks[i]))
            continue;
        ++shown;
        const double y = a->coordToPixel(ticks[i]);
        const double half = tickMetrics.height() / 2.0;
        QVERIFY2(y - half >= outer.top() && y + half <= outer.bottom() + 1,
                 qPrintable(QStringLiteral("%1: tick label %2 at y %3 outside %4..%5").arg(where, labels[i]).arg(y).arg(outer.top()).arg(outer.bottom())));
        if (!std::isnan(previous))
            QVERIFY2(std::abs(y - previous) >= tickMetrics.height(), qPrintable(where + QStringLiteral(": tick labels overlap")));
        previous = y;
        if (a->scaleType() == QCPAxis::stLinear) // a log axis draws 10 with a superscript instead
            widest = std::max(widest, tickMetrics.horizontalAdvance(labels[i]));
    }
    QVERIFY2(shown >= 2, qPrintable(where + QStringLiteral(": fewer than two value ticks")));
    const int tickLabelsLeft = inner.left() - a->tickLengthOut() - a->tickLabelPadding() - widest;
    QVERIFY2(tickLabelsLeft >= outer.left(), qPrintable(where + QStringLiteral(": tick labels cut on the left")));
    // The title: as tall as its text is long, centred on the axis; its width is a line height.
    const int length = labelMetrics.horizontalAdvance(a->label());
    const double centre = inner.top() + inner.height() / 2.0;
    QVERIFY2(centre - length / 2.0 >= outer.top() && centre + length / 2.0 <= outer.bottom() + 1,
             qPrintable(QStringLiteral("%1: title \"%2\" (%3 px) longer than the panel (%4 px)").arg(where, a->label()).arg(length).arg(outer.height())));
    const int titleRight = tickLabelsLeft - a->labelPadding();
    QVERIFY2(titleRight - labelMetrics.height() >= outer.left(), qPrintable(where + QStringLiteral(": title cut on the left")));
}

/// The time axis of a panel: its tick labels apart and inside the plot and under the panel's
/// data (each panel has them: the stack scrolls), the bottom one's title inside too.
void verifyTimeAxisFits(const QCustomPlot &plot, const QCPAxisRect *rect)
{
    const QCPAxis *a = rect->axis(QCPAxis::atBottom);
    QVERIFY2(a->tickLabels(), qPrintable(rect->objectName()));
    const QFontMetrics metrics(a->tickLabelFont());
    const QVector<double> ticks = a->tickVector();
    const QVector<QString> labels = a->tickVectorLabels();
    double previousRight = -1e9;
    int shown = 0;
    for (qsizetype i = 0; i < ticks.size(); ++i) {
        if (!a->range().contains(ticks[i]))
            continue;
        ++shown;
        const double x = a->coordToPixel(ticks[i]);
        const double half = metrics.horizontalAdvance(labels[i]) / 2.0;
        QVERIFY2(x - half >= 0 && x + half <= plot.width(), qPrintable(QStringLiteral("time label %1 cut").arg(labels[i])));
        QVERIFY2(x - half > previousRight, qPrintable(QStringLiteral("time labels overlap at %1").arg(labels[i])));
        previousRight = x + half;
    }
    QVERIFY(shown >= 3);
    int below = rect->rect().bottom() + a->tickLengthOut() + a->tickLabelPadding() + metrics.height();
    if (!a->label().isEmpty())
        below += a->labelPadding() + QFontMetrics(a->labelFont()).height();
    QVERIFY2(below <= rect->outerRect().bottom() + 1 && below <= plot.height(),
             qPrintable(rect->objectName() + QStringLiteral(": time labels or title cut at the bottom")));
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
    void telemetryAndTimingSeriesHoldWhatWasFed();
    void loopPeriodShowsItsNominal();
    void panelsKeepTheirHeightAndLabelsFit_data();
    void panelsKeepTheirHeightAndLabelsFit();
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
        checkEveryPoint(g, [series](const engine::EngineSnapshot &s) { return plottedTimingValue(series, s); });
        if (QTest::currentTestFailed())
            return;
        QVERIFY(!plots.graph(series, 0));
        return;
    }
    for (int i = 0; i < 4; ++i) {
        const QCPGraph *g = plots.graph(series, i);
        QVERIFY(g);
        QCOMPARE(g->data()->size(), 300);
        QCOMPARE(lastPoint(g).key, last.timing.t);
        checkEveryPoint(g, [series, i](const engine::EngineSnapshot &s) { return plottedDroneValue(series, s, i); });
        if (QTest::currentTestFailed())
            return;
        QCOMPARE(g->pen().color(), droneColor(i));
        QCOMPARE(g->objectName(), info.key + QLatin1Char('.') + QString::number(i));
        const QCPGraph *ref = plots.graph(series, i, true);
        QCOMPARE(ref != nullptr, info.hasReference);
        if (ref) {
            QCOMPARE(ref->data()->size(), 300);
            checkEveryPoint(ref,
                            [series, i](const engine::EngineSnapshot &s) { return plottedReference(series, s, i); });
            if (QTest::currentTestFailed())
                return;
            QCOMPARE(ref->pen().style(), Qt::DashLine);
        }
    }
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
    // Default: position x, y, z, deviation, battery, link quality, controller time and loop
    // period; legend in row 0.
    auto *legendRow = qobject_cast<QCPLayoutGrid *>(grid->element(0, 0));
    QVERIFY(legendRow && legendRow->element(0, 0) == plots.plot()->legend);
    QCOMPARE(grid->rowCount(), 9);
    QVERIFY(inLayout(PlotSeries::PositionX));
    QVERIFY(inLayout(PlotSeries::BatteryVoltage));
    QVERIFY(inLayout(PlotSeries::LinkQuality));
    QVERIFY(!inLayout(PlotSeries::Thrust));
    QCOMPARE(keyAxis(plots.graph(PlotSeries::LoopPeriod, -1)).label(), QStringLiteral("t [s]"));
    QVERIFY(keyAxis(plots.graph(PlotSeries::PositionX, 0)).label().isEmpty());

    series->item(static_cast<int>(PlotSeries::Thrust))->setCheckState(Qt::Checked);
    series->item(static_cast<int>(PlotSeries::ControllerTime))->setCheckState(Qt::Unchecked);
    series->item(static_cast<int>(PlotSeries::LoopPeriod))->setCheckState(Qt::Unchecked);
    QVERIFY(plots.isSeriesShown(PlotSeries::Thrust));
    QVERIFY(inLayout(PlotSeries::Thrust));
    QVERIFY(!inLayout(PlotSeries::ControllerTime));
    QVERIFY(!inLayout(PlotSeries::LoopPeriod));
    QVERIFY(!plots.nominalLine(PlotSeries::LoopPeriod)->visible()); // it would draw over another panel
    QCOMPARE(grid->rowCount(), 8);
    // Link quality is now the lowest panel and carries the time axis.
    QCOMPARE(keyAxis(plots.graph(PlotSeries::LinkQuality, 0)).label(), QStringLiteral("t [s]"));
    QVERIFY(keyAxis(plots.graph(PlotSeries::LoopPeriod, -1)).label().isEmpty());
    QVERIFY(keyAxis(plots.graph(PlotSeries::Thrust, 0)).label().isEmpty());
    series->item(static_cast<int>(PlotSeries::BatteryVoltage))->setCheckState(Qt::Unchecked);
    QVERIFY(!plots.isSeriesShown(PlotSeries::BatteryVoltage));
    QVERIFY(!inLayout(PlotSeries::BatteryVoltage));
    // Without a position series the legend drops "measured" and "reference".
    plots.setDroneNames(test::syntheticNames());
    const int withPositions = plots.plot()->legend->itemCount();
    for (PlotSeries s : {PlotSeries::PositionX, PlotSeries::PositionY, PlotSeries::PositionZ})
        plots.setSeriesShown(s, false);
    QCOMPARE(plots.plot()->legend->itemCount(), withPositions - 2);
    QCOMPARE(series->item(static_cast<int>(PlotSeries::PositionY))->checkState(), Qt::Unchecked);
}

void TestLivePlots::telemetryAndTimingSeriesHoldWhatWasFed()
{
    LivePlots plots;
    QVector<QPointF> battery0, link0, battery1, link1, loop;
    for (int k = 0; k < 60; ++k) {
        engine::EngineSnapshot s = test::syntheticSnapshot(k / kRate, static_cast<std::uint64_t>(k + 1));
        const double t = s.timing.t;
        s.timing.loopPeriod = 0.010 + 0.0005 * (k % 5);
        loop.push_back(QPointF(t, 1e3 * s.timing.loopPeriod));
        // cf1 streams from the start, its voltage sagging and its link varying.
        s.telemetry[0].batteryVoltage = 4.15 - 0.002 * k;
        s.telemetry[0].linkQuality = 100.0 - (k % 7);
        battery0.push_back(QPointF(t, s.telemetry[0].batteryVoltage));
        link0.push_back(QPointF(t, s.telemetry[0].linkQuality));
        // cf2's log block streams from tick 10 (NaN before); it disconnects (idle) over ticks
        // 30..39: a gap in both lines, not its last values held.
        s.telemetry[1].batteryVoltage = k < 10 ? std::nan("") : 3.95;
        s.telemetry[1].linkQuality = 90.0;
        if (k >= 30 && k < 40)
            s.drones[1].state = engine::FlightState::Idle;
        const bool idle = s.drones[1].state == engine::FlightState::Idle;
        if (k >= 10 && !idle)
            battery1.push_back(QPointF(t, 3.95));
        if (!idle)
            link1.push_back(QPointF(t, 90.0));
        if (k == 30) { // one gap point where the line breaks
            battery1.push_back(QPointF(t, std::nan("")));
            link1.push_back(QPointF(t, std::nan("")));
        }
        // cf3 has no telemetry record yet (the snapshot's slot before the first: 0 V, 0 %).
        s.telemetry[2] = engine::DroneTelemetry{};
        // cf4's slot is missing altogether.
        s.telemetry.resize(3);
        plots.append(s);
    }
    const auto same = [](const QVector<QPointF> &got, const QVector<QPointF> &fed) {
        if (got.size() != fed.size())
            return false;
        for (qsizetype i = 0; i < got.size(); ++i) {
            const bool bothGaps = std::isnan(got[i].y()) && std::isnan(fed[i].y());
            if (got[i].x() != fed[i].x() || (!bothGaps && got[i].y() != fed[i].y()))
                return false;
        }
        return true;
    };
    QVERIFY(same(points(plots.graph(PlotSeries::BatteryVoltage, 0)), battery0));
    QVERIFY(same(points(plots.graph(PlotSeries::LinkQuality, 0)), link0));
    QVERIFY2(same(points(plots.graph(PlotSeries::BatteryVoltage, 1)), battery1),
             qPrintable(QString::number(plots.graph(PlotSeries::BatteryVoltage, 1)->data()->size())));
    QVERIFY(same(points(plots.graph(PlotSeries::LinkQuality, 1)), link1));
    QVERIFY(same(points(plots.graph(PlotSeries::LoopPeriod, -1)), loop));
    QCOMPARE(plots.graph(PlotSeries::BatteryVoltage, 2)->data()->size(), 0); // no 0 V line
    QCOMPARE(plots.graph(PlotSeries::BatteryVoltage, 3)->data()->size(), 0);
    QCOMPARE(plots.graph(PlotSeries::LinkQuality, 3)->data()->size(), 0);
    QCOMPARE(plots.graph(PlotSeries::BatteryVoltage, 1)->objectName(), QStringLiteral("battery.1"));
    QCOMPARE(plots.graph(PlotSeries::LinkQuality, 1)->objectName(), QStringLiteral("linkQuality.1"));
    // The side panel drives the new series as the others.
    auto *series = child<QListWidget>(plots, "seriesList");
    QCOMPARE(series->item(static_cast<int>(PlotSeries::BatteryVoltage))->text(), QStringLiteral("Battery voltage"));
    series->item(static_cast<int>(PlotSeries::LinkQuality))->setCheckState(Qt::Unchecked);
    QVERIFY(!plots.isSeriesShown(PlotSeries::LinkQuality));
    child<QListWidget>(plots, "droneList")->item(0)->setCheckState(Qt::Unchecked);
    QVERIFY(!plots.graph(PlotSeries::BatteryVoltage, 0)->visible());
    QVERIFY(plots.graph(PlotSeries::BatteryVoltage, 1)->visible());
}

void TestLivePlots::loopPeriodShowsItsNominal()
{
    LivePlots plots;
    plots.resize(1100, 650);
    for (PlotSeries s : kAllPlotSeries)
        plots.setSeriesShown(s, s == PlotSeries::LoopPeriod);
    plots.show();
    // A loaded machine: every period 12..14 ms, none at the nominal 10 ms.
    for (int k = 0; k < 90; ++k) {
        engine::EngineSnapshot s = test::syntheticSnapshot(k / kRate, static_cast<std::uint64_t>(k + 1));
        s.timing.loopPeriod = 0.012 + 0.002 * (k % 2);
        plots.append(s);
    }
    settle(plots);
    const QCPItemStraightLine *line = plots.nominalLine(PlotSeries::LoopPeriod);
    QVERIFY(line);
    QCOMPARE(line->objectName(), QStringLiteral("loopPeriod.nominal"));
    QVERIFY(line->visible());
    QCOMPARE(line->pen().style(), Qt::DashLine);
    QCOMPARE(line->point1->value(), 10.0);
    QCOMPARE(line->point2->value(), 10.0);
    QCOMPARE(line->clipAxisRect(), plots.panelRect(PlotSeries::LoopPeriod));
    const QCPAxis &values = valueAxis(plots.graph(PlotSeries::LoopPeriod, -1));
    QVERIFY2(values.range().contains(10.0) && values.range().contains(14.0),
             qPrintable(QStringLiteral("%1..%2").arg(values.range().lower).arg(values.range().upper)));
    // Drawn: a dashed row of dark pixels at 10 ms across the panel, under the data.
    const QImage image = plots.plot()->toPixmap().toImage();
    const QRect inner = plots.panelRect(PlotSeries::LoopPeriod)->rect();
    const int y = static_cast<int>(std::lround(values.coordToPixel(10.0)));
    int dark = 0;
    for (int x = inner.left() + 1; x < inner.left() + inner.width() / 2; ++x) {
        bool any = false;
        for (int dy = -1; dy <= 1; ++dy)
            any = any || qGray(image.pixel(x, y + dy)) < 0xa0;
        dark += any ? 1 : 0;
    }
    const int span = inner.width() / 2 - 1;
    QVERIFY2(dark > span / 3 && dark < span, qPrintable(QStringLiteral("%1 of %2").arg(dark).arg(span))); // dashed, not solid
    // Only inside its panel: not across the value axis' labels, not into the right margin.
    const auto blank = [&](int x0, int x1) {
        for (int x = x0; x < x1; ++x) {
            for (int dy = -1; dy <= 1; ++dy) {
                if (qGray(image.pixel(x, y + dy)) < 0xa0)
                    return false;
            }
        }
        return true;
    };
    // Left: between the tick labels and the axis line, where nothing else draws.
    QVERIFY2(blank(inner.left() - values.tickLabelPadding() + 1, inner.left() - 1), "nominal line left of the panel");
    QVERIFY2(blank(inner.right() + 2, image.width()), "nominal line right of the panel");
    // Hidden with its series, so it never draws over another panel.
    plots.setSeriesShown(PlotSeries::LoopPeriod, false);
    QVERIFY(!line->visible());
}

void TestLivePlots::panelsKeepTheirHeightAndLabelsFit_data()
{
    QTest::addColumn<QSize>("size");
    QTest::addColumn<bool>("everySeries");
    QTest::addColumn<int>("drones");
    // The workspace tab at 1280x800 (about 700 x 450) and at 1920x1080.
    QTest::newRow("680x420") << QSize(680, 420) << false << 4;
    QTest::newRow("1100x650") << QSize(1100, 650) << false << 4;
    QTest::newRow("680x420, every series") << QSize(680, 420) << true << 4;
    QTest::newRow("680x420, 8 drones: the legend wraps") << QSize(680, 420) << false << 8;
}

void TestLivePlots::panelsKeepTheirHeightAndLabelsFit()
{
    QFETCH(QSize, size);
    QFETCH(bool, everySeries);
    QFETCH(int, drones);
    LivePlots plots;
    plots.setDroneNames(test::syntheticNames());
    if (everySeries) {
        for (PlotSeries s : kAllPlotSeries)
            plots.setSeriesShown(s, true);
    }
    plots.resize(size);
    plots.show();
    feed(plots, 0, 20 * 30, drones);
    settle(plots);

    // The tab's scroll area never has to scroll the view itself.
    QVERIFY2(plots.minimumSizeHint().width() <= size.width() && plots.minimumSizeHint().height() <= size.height(),
             qPrintable(QStringLiteral("%1x%2").arg(plots.minimumSizeHint().width()).arg(plots.minimumSizeHint().height())));
    QCOMPARE(plots.size(), size);
    auto *scroll = child<QScrollArea>(plots, "plotScroll");
    auto *controlsScroll = child<QScrollArea>(plots, "plotControlsScroll");
    QVERIFY(!scroll->horizontalScrollBar()->isVisible());
    QVERIFY(!controlsScroll->horizontalScrollBar()->isVisible());
    QCustomPlot *plot = plots.plot();
    QVERIFY(plot->width() <= scroll->viewport()->width()); // nothing cut on the right
    // The side panel's buttons whole, inside the view.
    for (const char *name : {"pauseButton", "exportButton", "windowSeconds"}) {
        auto *w = child<QWidget>(plots, name);
        const QRect r(w->mapTo(&plots, QPoint(0, 0)), w->size());
        QVERIFY2(QRect(QPoint(0, 0), size).contains(r) && w->width() >= w->minimumSizeHint().width(), name);
        QVERIFY2(r.right() < scroll->mapTo(&plots, QPoint(0, 0)).x(), name);
    }

    int panels = 0;
    const QCPAxisRect *bottom = nullptr;
    int needed = 0;
    for (PlotSeries s : kAllPlotSeries) {
        QCPAxisRect *rect = plots.panelRect(s);
        if (!plots.isSeriesShown(s)) {
            QVERIFY(!rect->visible());
            continue;
        }
        ++panels;
        needed += rect->outerRect().height();
        QVERIFY2(rect->rect().height() >= kMinimumPanelHeight,
                 qPrintable(QStringLiteral("%1: %2 px").arg(rect->objectName()).arg(rect->rect().height())));
        QVERIFY2(plot->rect().contains(rect->outerRect()), qPrintable(rect->objectName()));
        verifyValueAxisFits(rect);
        verifyTimeAxisFits(*plot, rect);
        if (QTest::currentTestFailed())
            return;
        if (!bottom || rect->outerRect().top() > bottom->outerRect().top())
            bottom = rect;
    }
    QCOMPARE(panels, everySeries ? kPlotSeriesCount : 8);
    QVERIFY(bottom);
    QCOMPARE(bottom->axis(QCPAxis::atBottom)->label(), QStringLiteral("t [s]"));
    // More panels than the view holds: the plot scrolls rather than squashes them.
    if (needed > scroll->viewport()->height()) {
        QVERIFY(scroll->verticalScrollBar()->isVisible());
        QVERIFY(plot->height() >= needed);
    }

    // Every legend entry whole: its line and text inside the plot.
    const QCPLegend *legend = plot->legend;
    int entries = 0;
    for (int i = 0; i < legend->itemCount(); ++i) { // cells: a wrapped last row has empty ones
        if (!legend->item(i))
            continue;
        ++entries;
        auto *item = qobject_cast<LegendLineItem *>(legend->item(i));
        QVERIFY(item);
        const int width = legend->iconSize().width() + legend->iconTextPadding() + QFontMetrics(item->font()).horizontalAdvance(item->text());
        QVERIFY2(item->rect().width() >= width && plot->rect().contains(item->outerRect()), qPrintable(item->text()));
    }
    QCOMPARE(entries, drones + 2); // the drones, "measured", "reference"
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
    // The tab as it opens at 1920x1080 (about 1100 x 650), with the default series.
    LivePlots plots;
    plots.resize(1100, 650);
    plots.setDroneNames(test::syntheticNames());
    plots.show();
    // Batteries sagging under load, one link losing packets now and then.
    const auto healthFeed = [&](int first, int last) {
        for (int k = first; k <= last; ++k) {
            engine::EngineSnapshot s = test::syntheticSnapshot(k / kRate, static_cast<std::uint64_t>(k + 1));
            for (std::size_t i = 0; i < s.telemetry.size(); ++i) {
                s.telemetry[i].batteryVoltage = 4.1 - 0.004 * s.timing.t - 0.03 * static_cast<double>(i);
                s.telemetry[i].linkQuality = i == 2 && (k / 30) % 7 == 3 ? 82.0 : 100.0;
            }
            plots.append(s);
        }
    };
    healthFeed(0, 40 * 30);
    settle(plots);
    QVERIFY(plots.grab().save(QDir(dir).filePath(QStringLiteral("live-plots.png"))));
    // At 1280x800 (about 680 x 420) the health panels: battery, link, controller time and the
    // loop period against its nominal.
    for (PlotSeries s : kAllPlotSeries)
        plots.setSeriesShown(s, s == PlotSeries::BatteryVoltage || s == PlotSeries::LinkQuality
                                    || s == PlotSeries::ControllerTime || s == PlotSeries::LoopPeriod);
    plots.resize(680, 420);
    healthFeed(40 * 30 + 1, 40 * 30 + 2);
    settle(plots);
    QVERIFY(plots.grab().save(QDir(dir).filePath(QStringLiteral("live-plots-health.png"))));
    // The commands and the residual (log axis), the whole plot.
    for (PlotSeries s : kAllPlotSeries)
        plots.setSeriesShown(s, !seriesInfo(s).hasReference && s != PlotSeries::Deviation && s != PlotSeries::BatteryVoltage
                                    && s != PlotSeries::LinkQuality);
    plots.setDroneShown(2, false);
    plots.resize(1100, 650);
    healthFeed(40 * 30 + 3, 40 * 30 + 4);
    settle(plots);
    QVERIFY(plots.plot()->grab().save(QDir(dir).filePath(QStringLiteral("live-plots-commands.png"))));
}

QTEST_MAIN(TestLivePlots)
#include "tst_liveplots.moc"

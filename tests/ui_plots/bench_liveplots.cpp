// swarmstation-plotbench: frames per second of the live plots with a full window of data
// (docs/benchmarks.md, "Live plots"). Fills `--seconds` of synthetic `--rate` Hz ticks for
// `--drones` drones with six per-drone series shown, then times `--frames` frames of what the
// GUI does at 30 Hz: append the ticks since the last frame, advance() (slide, trim, throttled
// rescale) and an immediate replot of the 1600 x 900 plot (the side panel comes on top).
// Prints one JSON object.

#include "SyntheticSwarm.h"

#include "plots/LivePlots.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <qcustomplot.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <vector>

using namespace swarm;
using namespace swarm::ui;

namespace {

/// The six per-drone series of the goal "4 drones x 6 series x 60 s" (positions also draw
/// their references, so the load is heavier than six lines per drone).
constexpr PlotSeries kBenchSeries[] = {PlotSeries::PositionX, PlotSeries::PositionY, PlotSeries::PositionZ,
                                       PlotSeries::Deviation, PlotSeries::Roll,      PlotSeries::Thrust};

/// CPU time of this thread: on a shared machine, what the frame cost without the waits for a
/// core that other processes hold.
double threadCpuMilliseconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double quantile(std::vector<double> v, double q)
{
    std::sort(v.begin(), v.end());
    const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
    return v[std::min(i, v.size() - 1)];
}

} // namespace

int main(int argc, char **argv)
{
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Times the live plots' replot with a full window of data."));
    parser.addHelpOption();
    const QCommandLineOption drones(QStringLiteral("drones"), QStringLiteral("Drones (default 4)."), QStringLiteral("n"), QStringLiteral("4"));
    const QCommandLineOption seconds(QStringLiteral("seconds"), QStringLiteral("Seconds of data, the window (default 60)."), QStringLiteral("s"), QStringLiteral("60"));
    const QCommandLineOption rate(QStringLiteral("rate"), QStringLiteral("Tick rate of the data in Hz (default 100)."), QStringLiteral("hz"), QStringLiteral("100"));
    const QCommandLineOption frames(QStringLiteral("frames"), QStringLiteral("Frames timed (default 300)."), QStringLiteral("n"), QStringLiteral("300"));
    const QCommandLineOption width(QStringLiteral("width"), QStringLiteral("Widget width (default 1600)."), QStringLiteral("px"), QStringLiteral("1600"));
    const QCommandLineOption height(QStringLiteral("height"), QStringLiteral("Widget height (default 900)."), QStringLiteral("px"), QStringLiteral("900"));
    parser.addOptions({drones, seconds, rate, frames, width, height});
    parser.process(app);
    const int droneCount = parser.value(drones).toInt();
    const double span = parser.value(seconds).toDouble();
    const double hz = parser.value(rate).toDouble();
    const int frameCount = parser.value(frames).toInt();
    if (droneCount < 1 || droneCount > 64 || span <= 0.0 || hz <= 0.0 || frameCount < 1) {
        std::fprintf(stderr, "swarmstation-plotbench: --drones 1..64, --seconds, --rate and --frames must be positive\n");
        return 2;
    }

    LivePlots plots;
    plots.setWindow(span);
    for (PlotSeries s : kAllPlotSeries)
        plots.setSeriesShown(s, false);
    for (PlotSeries s : kBenchSeries)
        plots.setSeriesShown(s, true);
    // The plot itself gets the asked size; the side panel comes on top.
    const QSize plotSize(parser.value(width).toInt(), parser.value(height).toInt());
    plots.resize(plotSize);
    plots.show();
    plots.resize(plotSize + (plots.size() - plots.plot()->size()));
    QCoreApplication::processEvents();

    std::uint64_t tick = 0;
    const auto next = [&] {
        ++tick;
        plots.append(test::syntheticSnapshot(static_cast<double>(tick) / hz, tick, droneCount));
    };
    while (static_cast<double>(tick) / hz < span)
        next();
    const int perFrame = std::max(1, static_cast<int>(hz / 30.0 + 0.5)); // ticks between 30 Hz frames

    std::vector<double> ms, cpu;
    ms.reserve(static_cast<std::size_t>(frameCount));
    cpu.reserve(static_cast<std::size_t>(frameCount));
    QElapsedTimer clock;
    for (int f = -10; f < frameCount; ++f) { // 10 warm-up frames fill the label cache
        clock.start();
        const double cpu0 = threadCpuMilliseconds();
        for (int k = 0; k < perFrame; ++k)
            next();
        plots.advance();
        plots.plot()->replot(QCustomPlot::rpImmediateRefresh);
        const double elapsed = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
        if (f >= 0) {
            ms.push_back(elapsed);
            cpu.push_back(threadCpuMilliseconds() - cpu0);
        }
    }

    const double median = quantile(ms, 0.5);
    int points = 0;
    int graphs = 0;
    for (int i = 0; i < plots.plot()->graphCount(); ++i) {
        const QCPGraph *g = plots.plot()->graph(i);
        if (g->realVisibility()) {
            ++graphs;
            points += g->data()->size();
        }
    }
    QJsonObject out{{QStringLiteral("fps_median"), 1000.0 / median},
                    {QStringLiteral("frame_ms_median"), median},
                    {QStringLiteral("frame_ms_p99"), quantile(ms, 0.99)},
                    {QStringLiteral("frame_cpu_ms_median"), quantile(cpu, 0.5)},
                    {QStringLiteral("frames"), frameCount},
                    {QStringLiteral("drones"), droneCount},
                    {QStringLiteral("series_per_drone"), static_cast<int>(std::size(kBenchSeries))},
                    {QStringLiteral("graphs_drawn"), graphs},
                    {QStringLiteral("points_drawn"), points},
                    {QStringLiteral("width"), plots.plot()->width()},
                    {QStringLiteral("height"), plots.plot()->height()}};
    std::printf("%s\n", QJsonDocument(out).toJson(QJsonDocument::Compact).constData());
    return 0;
}

// Sections 2 and 3: radio delay (§6.3) and motion capture characterisation (§6.4).

#include "report/Figures.h"
#include "report/Html.h"
#include "report/RadioDelay.h"
#include "report/RestNoise.h"
#include "report/RunSections.h"
#include "report/Statistics.h"
#include "style/DroneStyle.h"

namespace swarm::report {

namespace {

constexpr double kMm = 1000.0;

std::vector<double> milliseconds(const std::vector<double> &seconds)
{
    std::vector<double> out;
    out.reserve(seconds.size());
    for (double s : seconds)
        out.push_back(s * kMs);
    return out;
}

} // namespace

ReportSection radioDelaySection(const RunData &run)
{
    ReportSection s{QStringLiteral("radio-delay"), QStringLiteral("2. Radio delay estimation (§6.3)"), {}};
    if (run.radioPackets.empty()) {
        s.addHtml(html::unavailable(QStringLiteral("the radio_packets table has no rows for this run (packet "
                                                   "recording was off, or the link recorded none)")));
        return s;
    }
    const std::vector<DroneRadioDelay> delays = radioDelays(run.radioPackets);
    html::Table table({QStringLiteral("drone"), QStringLiteral("up"), QStringLiteral("down"), QStringLiteral("answered"),
                       QStringLiteral("unanswered"), QStringLiteral("median [ms]"), QStringLiteral("p99 [ms]"),
                       QStringLiteral("max [ms]")});
    HistogramSpec spec;
    spec.xLabel = QStringLiteral("delay up → next down [ms]");
    for (const DroneRadioDelay &d : delays) {
        int colour = 0;
        const QString name = droneName(run, d.drone, &colour);
        const SampleStatistics st = summarize(d.delays);
        const bool any = st.count > 0;
        table.addRow({html::escaped(name), QString::number(d.up), QString::number(d.down), QString::number(st.count),
                      QString::number(d.unanswered), any ? html::number(st.median * kMs, 2) : QStringLiteral("–"),
                      any ? html::number(st.p99 * kMs, 2) : QStringLiteral("–"),
                      any ? html::number(st.max * kMs, 2) : QStringLiteral("–")});
        spec.series.push_back({name, ui::droneColor(colour), milliseconds(d.delays)});
    }
    s.addHtml(table.toHtml());
    const auto figure = histogramFigure(spec, QStringLiteral(
        "Per drone, the delay from each 'up' packet (PC to drone) to the next 'down' packet (drone to PC, the "
        "acknowledgement) of the same drone in radio_packets. Both are time-stamped on the ground station's "
        "run clock where the link sends and receives them, so the delay is the round trip through the "
        "Crazyradio, the air and the drone's radio, plus USB and scheduling. Several 'up' packets before one "
        "'down' all pair with it, so a lost acknowledgement shows as a long delay. Values beyond the right "
        "edge (99.9th percentile) are counted in the last bin."));
    if (figure)
        s.addFigure(*figure);
    else
        s.addHtml(html::unavailable(QStringLiteral("no 'down' packet follows any 'up' packet, so no delay can be measured")));
    return s;
}

ReportSection mocapSection(const RunData &run)
{
    ReportSection s{QStringLiteral("mocap"), QStringLiteral("3. Motion capture characterisation (§6.4)"), {}};
    // The frame-age figure first: right under the section's page break it fits with its heading.
    std::vector<double> latency;
    for (const log::TimingRecord &r : run.timing)
        latency.push_back(r.latencyS * kMs);
    std::optional<Figure> figure;
    if (!latency.empty()) {
        const SampleStatistics st = summarize(latency);
        HistogramSpec spec;
        spec.xLabel = QStringLiteral("mocap frame age at setpoint send [ms]");
        spec.series.push_back({QStringLiteral("frame age"), ui::droneColor(0), latency});
        figure = histogramFigure(spec, QStringLiteral(
            "Age of the newest motion-capture frame when the tick's setpoints left (timing.latency_s), one value "
            "per control tick: median %1 ms, 99th percentile %2 ms, maximum %3 ms over %4 ticks. It adds to the "
            "radio delay of section 2 in the loop's total delay.")
                                           .arg(st.median, 0, 'f', 2)
                                           .arg(st.p99, 0, 'f', 2)
                                           .arg(st.max, 0, 'f', 2)
                                           .arg(st.count));
    }
    if (figure) {
        figure->heading = QStringLiteral("Frame age at setpoint send");
        s.addFigure(*figure);
    } else {
        s.addHtml(QStringLiteral("<h3>Frame age at setpoint send</h3>\n"));
        s.addHtml(html::unavailable(QStringLiteral("the timing table has no rows for this run")));
    }

    s.addHtml(QStringLiteral("<h3>Position noise at rest</h3>\n"));
    const std::vector<DroneRestNoise> noise = restNoise(run);
    if (noise.empty()) {
        s.addHtml(html::unavailable(QStringLiteral("no drone has %1 or more samples idle, ready or landed before its "
                                                   "first take-off").arg(kMinRestSamples)));
        return s;
    }
    html::Table table({QStringLiteral("drone"), QStringLiteral("samples"), QStringLiteral("over [s]"),
                       QStringLiteral("σ<sub>x</sub> [mm]"), QStringLiteral("σ<sub>y</sub> [mm]"),
                       QStringLiteral("σ<sub>z</sub> [mm]")});
    for (const DroneRestNoise &n : noise) {
        table.addRow({html::escaped(n.name), QString::number(n.samples), html::number(n.duration, 2),
                      html::number(n.stddev[0] * kMm, 3), html::number(n.stddev[1] * kMm, 3),
                      html::number(n.stddev[2] * kMm, 3)});
    }
    s.addHtml(table.toHtml());
    s.addHtml(html::paragraph(QStringLiteral(
        "Sample standard deviation of each position coordinate while the drone sits on the ground before its "
        "first take-off (flight state idle, ready or landed). The samples table holds the engine's position "
        "estimate from the motion-capture frames, so this is the noise that reaches the controller.")));
    return s;
}

} // namespace swarm::report

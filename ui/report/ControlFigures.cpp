// Figures of the control sections: yaw (§6.5), position per axis (§6.6), trajectory (§6.7).

#include "report/Figures.h"
#include "report/Html.h"
#include "report/ReportPlot.h"
#include "style/DroneStyle.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace swarm::report {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char *const kAxisNames[] = {"x", "y", "z"};

bool hasSamples(const RunData &run)
{
    for (const DroneSeries &d : run.drones) {
        if (!d.samples.empty())
            return true;
    }
    return false;
}

} // namespace

std::optional<Figure> yawFigure(const RunData &run)
{
    if (!hasSamples(run))
        return std::nullopt;
    ReportPlot plot(style::kStacked2);
    QCPAxisRect *yaw = plot.addRect(QString(), QStringLiteral("yaw [deg]"));
    QCPAxisRect *rate = plot.addRect(QStringLiteral("t [s]"), QStringLiteral("cmd. yaw rate [deg/s]"));
    int colour = 0;
    for (const DroneSeries &d : run.drones) {
        const QColor c = ui::droneColor(colour++);
        std::vector<double> t, deg, rateT, rateV;
        double previous = kNaN;
        for (const log::SampleRecord &s : d.samples) {
            const double wrapped = std::atan2(std::sin(s.yaw), std::cos(s.yaw)) * kDegPerRad;
            if (std::isfinite(previous) && std::abs(wrapped - previous) > 180.0) {
                t.push_back(s.t); // a gap instead of a vertical line across the plot at the wrap
                deg.push_back(kNaN);
            }
            previous = wrapped;
            t.push_back(s.t);
            deg.push_back(wrapped);
            rateT.push_back(s.t);
            rateV.push_back(s.yawRateDegPerS);
        }
        plot.addLine(yaw, d.info.name, solidPen(c), t, deg);
        plot.addLine(rate, QString(), solidPen(c), rateT, rateV);
    }
    plot.fitToData(yaw);
    plot.fitToData(rate, true);
    plot.shareKeyRange();
    return plot.render(QStringLiteral(
        "Top: yaw of each drone (samples.yaw, from the motion-capture orientation, wrapped to ±180°; the "
        "line breaks at the wrap). Bottom: the yaw rate the controller commanded (samples.cmd_yaw_rate_dps, "
        "exactly as sent in the CRTP setpoint). Time since the run start, every flight state."));
}

std::optional<Figure> positionFigure(const RunData &run, int axis)
{
    Q_ASSERT(axis >= 0 && axis < 3);
    if (!hasSamples(run))
        return std::nullopt;
    const auto k = static_cast<std::size_t>(axis);
    const QString name = QLatin1String(kAxisNames[k]);
    ReportPlot plot(style::kWide);
    QCPAxisRect *rect = plot.addRect(QStringLiteral("t [s]"), QStringLiteral("%1 [m]").arg(name));
    int colour = 0;
    for (const DroneSeries &d : run.drones) {
        const QColor c = ui::droneColor(colour++);
        std::vector<double> t, actual, reference;
        for (const log::SampleRecord &s : d.samples) {
            t.push_back(s.t);
            actual.push_back(s.position[k]);
            reference.push_back(s.referencePosition[k]);
        }
        plot.addLine(rect, QString(), dashedPen(c, 1.2), t, reference);
        plot.addLine(rect, d.info.name, solidPen(c), t, actual);
    }
    plot.addLegendLine(QStringLiteral("reference"), dashedPen(Qt::black, 1.2));
    plot.fitToData(rect);
    return plot.render(QStringLiteral(
        "%1 position of each drone (solid: samples.%2, the engine's estimate from motion capture) against its "
        "reference (dashed: samples.ref_%2, the formation slot or take-off/landing target the controller "
        "tracked) vs time since the run start, every flight state.").arg(name.toUpper(), name));
}

std::optional<Figure> trajectoryFigure(const RunData &run, TrajectoryView view)
{
    const std::size_t vertical = view == TrajectoryView::Top ? 1 : 2;
    const QString verticalName = QLatin1String(kAxisNames[vertical]);
    // The side view spans the room's width but only the flight height: a flatter figure.
    ReportPlot plot(view == TrajectoryView::Top ? style::kSquare : style::kSide);
    QCPAxisRect *rect = plot.addRect(QStringLiteral("x [m]"), QStringLiteral("%1 [m]").arg(verticalName));
    constexpr std::size_t kMaxPoints = 20000;
    bool any = false, downsampled = false;
    int colour = 0;
    for (const DroneSeries &d : run.drones) {
        const QColor c = ui::droneColor(colour++);
        // Airborne samples with the number of the airborne stretch they belong to: a drone that
        // lands and takes off again gets a gap, not a line along the ground between the two.
        std::vector<const log::SampleRecord *> airborne;
        std::vector<int> stretch;
        int current = -1;
        bool wasAirborne = false;
        for (const log::SampleRecord &s : d.samples) {
            const bool now = isAirborne(s.flightState);
            if (now) {
                current += wasAirborne ? 0 : 1;
                airborne.push_back(&s);
                stretch.push_back(current);
            }
            wasAirborne = now;
        }
        if (airborne.empty())
            continue;
        any = true;
        downsampled = downsampled || airborne.size() > kMaxPoints;
        std::vector<double> x, y, refX, refY, startX, startY;
        int previous = -1;
        for (std::size_t i : strideIndices(airborne.size(), kMaxPoints)) {
            if (stretch[i] != previous) {
                if (previous >= 0) {
                    for (std::vector<double> *v : {&x, &y, &refX, &refY})
                        v->push_back(kNaN);
                }
                startX.push_back(airborne[i]->position[0]);
                startY.push_back(airborne[i]->position[vertical]);
                previous = stretch[i];
            }
            x.push_back(airborne[i]->position[0]);
            y.push_back(airborne[i]->position[vertical]);
            refX.push_back(airborne[i]->referencePosition[0]);
            refY.push_back(airborne[i]->referencePosition[vertical]);
        }
        plot.addCurve(rect, QString(), dashedPen(c, 1.2), refX, refY);
        plot.addCurve(rect, d.info.name, solidPen(c), x, y);
        plot.addMarkers(rect, QString(), c, QCPScatterStyle::ssCircle, startX, startY);
    }
    if (!any)
        return std::nullopt;
    plot.addLegendLine(QStringLiteral("reference"), dashedPen(Qt::black, 1.2));
    plot.fitToData(rect);
    // Margins on x too: the curves' keys are positions, not time.
    QCPAxis *xAxis = rect->axis(QCPAxis::atBottom);
    xAxis->setRange(xAxis->range().center(), std::max(xAxis->range().size() * 1.1, 0.1), Qt::AlignCenter);
    QCPAxis *yAxis = rect->axis(QCPAxis::atLeft);
    yAxis->setRange(yAxis->range().center(), std::max(yAxis->range().size(), 0.1), Qt::AlignCenter);
    plot.setEqualAspect(rect);
    const QString what = view == TrajectoryView::Top ? QStringLiteral("Top view (x–y)") : QStringLiteral("Side view (x–z)");
    QString caption = QStringLiteral(
        "%1 of the airborne part of the flight (taking off to landing): estimated position solid, reference "
        "dashed, one colour per drone, a circle where each drone took off (a drone that landed and took off "
        "again has a gap between the two flights). Both axes have the same "
        "scale.").arg(what);
    if (downsampled)
        caption += QStringLiteral(" Drawn from every k-th sample so that no curve has more than %1 points.").arg(kMaxPoints);
    return plot.render(caption);
}

} // namespace swarm::report

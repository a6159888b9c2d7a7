// Sections 4-6: yaw control (§6.5), position control (§6.6), controlled trajectory (§6.7).

#include "report/Figures.h"
#include "report/Html.h"
#include "report/RunSections.h"

namespace swarm::report {

namespace {

const QString kNoSamples = QStringLiteral("the samples table has no rows for this run");

bool anyAirborne(const RunData &run)
{
    for (const DroneSeries &d : run.drones) {
        for (const log::SampleRecord &s : d.samples) {
            if (isAirborne(s.flightState))
                return true;
        }
    }
    return false;
}

} // namespace

ReportSection yawSection(const RunData &run)
{
    ReportSection s{QStringLiteral("yaw"), QStringLiteral("4. Yaw control (§6.5)"), {}};
    if (auto figure = yawFigure(run))
        s.addFigure(*figure);
    else
        s.addHtml(html::unavailable(kNoSamples));
    return s;
}

ReportSection positionSection(const RunData &run)
{
    ReportSection s{QStringLiteral("position"), QStringLiteral("5. Position control (§6.6)"), {}};
    for (int axis = 0; axis < 3; ++axis) {
        auto figure = positionFigure(run, axis);
        if (!figure) {
            s.addHtml(html::unavailable(kNoSamples));
            return s;
        }
        s.addFigure(*figure);
    }
    return s;
}

ReportSection trajectorySection(const RunData &run)
{
    ReportSection s{QStringLiteral("trajectory"), QStringLiteral("6. Controlled trajectory (§6.7)"), {}};
    if (!anyAirborne(run)) {
        s.addHtml(html::unavailable(run.sampleCount() == 0 ? kNoSamples
                                                           : QStringLiteral("no drone was airborne (taking off to landing)")));
        return s;
    }
    for (TrajectoryView view : {TrajectoryView::Top, TrajectoryView::Side}) {
        if (auto figure = trajectoryFigure(run, view))
            s.addFigure(*figure);
    }
    return s;
}

} // namespace swarm::report
